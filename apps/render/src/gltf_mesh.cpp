// Reading triangle meshes from glTF 2.0 with tinygltf (Debian's shared libtinygltf).
#include "stuntman/render/mesh.hpp"

#include "stuntman/error.hpp"

#include <tiny_gltf.h>

#include <Eigen/Geometry>

namespace stuntman::render {

namespace {

// Reads accessor `index` as floats (VEC3) or indices (SCALAR of u8/u16/u32).
template <class Out>
void readAccessor(const tinygltf::Model& model, int index, int components, std::vector<Out>& out,
                  const std::string& path) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(index));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<size_t>(a.bufferView));
  const tinygltf::Buffer& buffer = model.buffers.at(static_cast<size_t>(view.buffer));
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  const size_t stride = view.byteStride ? view.byteStride : static_cast<size_t>(componentSize * components);
  const unsigned char* base = buffer.data.data() + view.byteOffset + a.byteOffset;
  if (view.byteOffset + a.byteOffset + stride * (a.count ? a.count - 1 : 0) + size_t(componentSize * components) >
      buffer.data.size())
    throw Error(path + ": accessor " + std::to_string(index) + " runs past its buffer");
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* e = base + i * stride;
    for (int c = 0; c < components; ++c) {
      const unsigned char* v = e + c * componentSize;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: out.push_back(static_cast<Out>(*reinterpret_cast<const float*>(v))); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(static_cast<Out>(*v)); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
          out.push_back(static_cast<Out>(*reinterpret_cast<const uint16_t*>(v)));
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
          out.push_back(static_cast<Out>(*reinterpret_cast<const uint32_t*>(v)));
          break;
        default: throw Error(path + ": accessor " + std::to_string(index) + " has an unsupported component type");
      }
    }
  }
}

Eigen::Isometry3d nodeTransform(const tinygltf::Node& n) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (n.matrix.size() == 16) {
    Eigen::Matrix4d M;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) M(r, c) = n.matrix[static_cast<size_t>(4 * c + r)];
    X.matrix() = M;
    return X;
  }
  if (n.translation.size() == 3) X.translation() = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4)
    X.linear() = Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized().toRotationMatrix();
  if (n.scale.size() == 3) X.linear() = X.linear() * Vec3(n.scale[0], n.scale[1], n.scale[2]).asDiagonal();
  return X;
}

void addNode(const tinygltf::Model& model, int index, const Eigen::Isometry3d& parent, TriMesh& out, bool& colored,
             const std::string& path) {
  const tinygltf::Node& node = model.nodes.at(static_cast<size_t>(index));
  const Eigen::Isometry3d X = parent * nodeTransform(node);
  if (node.mesh >= 0) {
    for (const tinygltf::Primitive& prim : model.meshes.at(static_cast<size_t>(node.mesh)).primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) continue;
      TriMesh m;
      readAccessor(model, pos->second, 3, m.positions, path);
      if (auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end())
        readAccessor(model, nrm->second, 3, m.normals, path);
      if (prim.indices >= 0) readAccessor(model, prim.indices, 1, m.indices, path);
      else
        for (uint32_t i = 0; i < m.vertexCount(); ++i) m.indices.push_back(i);
      if (m.normals.size() != m.positions.size()) {
        // No normals: flat shading, one vertex per corner.
        TriMesh flat;
        for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
          Vec3 p[3];
          for (int k = 0; k < 3; ++k) {
            const size_t v = m.indices[t + static_cast<size_t>(k)];
            p[k] = Vec3(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
          }
          const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
          for (int k = 0; k < 3; ++k) {
            flat.positions.insert(flat.positions.end(), {float(p[k].x()), float(p[k].y()), float(p[k].z())});
            flat.normals.insert(flat.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
            flat.indices.push_back(static_cast<uint32_t>(flat.indices.size()));
          }
        }
        m = std::move(flat);
      }
      m.transform(X);
      if (!colored && prim.material >= 0) {
        const auto& f = model.materials.at(static_cast<size_t>(prim.material)).pbrMetallicRoughness.baseColorFactor;
        if (f.size() == 4) out.color = {float(f[0]), float(f[1]), float(f[2]), float(f[3])};
        colored = true;
      }
      out.append(m);
    }
  }
  for (int child : node.children) addNode(model, child, X, out, colored, path);
}

}  // namespace

TriMesh loadGltfMesh(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) throw Error(path + ": cannot read glTF: " + (err.empty() ? "unknown error" : err));
  TriMesh out;
  bool colored = false;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (!model.scenes.empty()) {
    for (int n : model.scenes.at(static_cast<size_t>(scene)).nodes)
      addNode(model, n, Eigen::Isometry3d::Identity(), out, colored, path);
  } else {
    for (size_t n = 0; n < model.nodes.size(); ++n)
      addNode(model, static_cast<int>(n), Eigen::Isometry3d::Identity(), out, colored, path);
  }
  if (out.indices.empty()) throw Error(path + ": no triangles in the glTF file");
  return out;
}

}  // namespace stuntman::render
