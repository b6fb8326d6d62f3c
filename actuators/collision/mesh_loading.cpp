// glTF triangle meshes into FCL BVHs (tinygltf reads the file; images are not loaded).
//
// Each node of the default scene (or scene 0) is visited with its world transform in the file
// (matrix, or T·R·S), and every TRIANGLES primitive of its mesh contributes its POSITION
// accessor (float vec3) and its indices (unsigned byte, short or int; none = sequential).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include "mesh_loading.hpp"

#include "stuntman/error.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>

namespace stuntman::contact {

namespace {

bool noImages(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

Eigen::Matrix4d nodeMatrix(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = n.matrix[static_cast<size_t>(i)];  // column-major
    return m;
  }
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3) a.translate(Vec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) a.rotate(Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) a.scale(Vec3(n.scale[0], n.scale[1], n.scale[2]));
  return a.matrix();
}

// Element `i` of an accessor as a double (component `c`).
double read(const tinygltf::Model& m, const tinygltf::Accessor& acc, size_t i, int c) {
  const tinygltf::BufferView& view = m.bufferViews[static_cast<size_t>(acc.bufferView)];
  const unsigned char* base = m.buffers[static_cast<size_t>(view.buffer)].data.data() + view.byteOffset + acc.byteOffset;
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  const size_t stride = view.byteStride ? view.byteStride : static_cast<size_t>(components * size);
  const unsigned char* p = base + i * stride + static_cast<size_t>(c * size);
  switch (acc.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); return u; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); return u; }
    default: return 0.0;
  }
}

void addNode(const tinygltf::Model& m, int index, const Eigen::Matrix4d& parent, std::vector<fcl::Vector3d>& points,
             std::vector<fcl::Triangle>& triangles) {
  const tinygltf::Node& node = m.nodes[static_cast<size_t>(index)];
  const Eigen::Matrix4d X = parent * nodeMatrix(node);
  if (node.mesh >= 0) {
    for (const tinygltf::Primitive& prim : m.meshes[static_cast<size_t>(node.mesh)].primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) continue;
      const tinygltf::Accessor& pa = m.accessors[static_cast<size_t>(pos->second)];
      const size_t first = points.size();
      for (size_t i = 0; i < pa.count; ++i) {
        const Eigen::Vector4d v(read(m, pa, i, 0), read(m, pa, i, 1), read(m, pa, i, 2), 1.0);
        points.push_back((X * v).head<3>());
      }
      const auto vertex = [&](size_t k) -> size_t {
        if (prim.indices < 0) return first + k;
        return first + static_cast<size_t>(read(m, m.accessors[static_cast<size_t>(prim.indices)], k, 0));
      };
      const size_t count = prim.indices < 0 ? pa.count : m.accessors[static_cast<size_t>(prim.indices)].count;
      for (size_t k = 0; k + 2 < count; k += 3)
        triangles.emplace_back(vertex(k), vertex(k + 1), vertex(k + 2));
    }
  }
  for (int child : node.children) addNode(m, child, X, points, triangles);
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> loadMeshGeometry(const ModelDescription& model, const ShapeDescription& shape) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(model.sourceFile).parent_path() / shape.mesh;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&noImages, nullptr);
  tinygltf::Model gltf;
  std::string err, warn;
  const bool binary = file.extension() == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&gltf, &err, &warn, file.string())
                         : loader.LoadASCIIFromFile(&gltf, &err, &warn, file.string());
  if (!ok) throw ModelError(Location{model.sourceFile, 0, 0, "collision"}, "cannot read mesh '" + file.string() + "': " + err);
  std::vector<fcl::Vector3d> points;
  std::vector<fcl::Triangle> triangles;
  const int scene = gltf.defaultScene >= 0 ? gltf.defaultScene : 0;
  if (!gltf.scenes.empty())
    for (int n : gltf.scenes[static_cast<size_t>(scene)].nodes) addNode(gltf, n, Eigen::Matrix4d::Identity(), points, triangles);
  if (triangles.empty())
    throw ModelError(Location{model.sourceFile, 0, 0, "collision"}, "mesh '" + file.string() + "' has no triangles");
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  return bvh;
}

}  // namespace stuntman::contact
