// glTF 2.0 binary export of recorded motion (spec: https://registry.khronos.org/glTF/specs/2.0/).
//
// Layout: scene 0 → one node per system → one child node per body. A body node holds its mesh
// (one primitive per shape, in the body frame) and is animated by two LINEAR channels, translation
// and rotation, sampled at the clip's times (starting at 0 s). Rules of the spec kept here: the
// sampler input accessor and every POSITION accessor carry min and max; rotations are unit
// quaternions (x, y, z, w), each in the hemisphere of the previous one so LINEAR interpolation
// takes the short way; all data sits in the GLB's one binary buffer, 4-byte aligned.
#include "stuntman/capture/atomic_file.hpp"
#include "stuntman/capture/exporters.hpp"

#include "stuntman/error.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <map>

namespace stuntman::capture {

namespace {

class GltfBuilder {
 public:
  tinygltf::Model model;

  GltfBuilder() {
    model.asset.version = "2.0";
    model.asset.generator = "Stuntman apps/capture";
    model.buffers.emplace_back();
  }

  // Appends `values` to the buffer as a new view and accessor; returns the accessor index.
  int accessor(const std::vector<float>& values, int type, int components, int target, bool minMax) {
    auto& data = model.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(float);
    if (target) view.target = target;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model.bufferViews.push_back(view);

    tinygltf::Accessor a;
    a.bufferView = int(model.bufferViews.size()) - 1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / size_t(components);
    if (minMax && a.count > 0) {
      a.minValues.assign(size_t(components), 1e300);
      a.maxValues.assign(size_t(components), -1e300);
      for (size_t i = 0; i < a.count; ++i)
        for (size_t c = 0; c < size_t(components); ++c) {
          a.minValues[c] = std::min(a.minValues[c], double(values[i * size_t(components) + c]));
          a.maxValues[c] = std::max(a.maxValues[c], double(values[i * size_t(components) + c]));
        }
    }
    model.accessors.push_back(a);
    return int(model.accessors.size()) - 1;
  }

  int indexAccessor(const std::vector<uint32_t>& indices) {
    auto& data = model.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = indices.size() * sizeof(uint32_t);
    view.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, indices.data(), view.byteLength);
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = int(model.bufferViews.size()) - 1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = indices.size();
    model.accessors.push_back(a);
    return int(model.accessors.size()) - 1;
  }

  int material(const std::array<float, 4>& c) {
    auto it = materials_.find(c);
    if (it != materials_.end()) return it->second;
    tinygltf::Material m;
    m.name = "material_" + std::to_string(model.materials.size());
    m.pbrMetallicRoughness.baseColorFactor = {c[0], c[1], c[2], c[3]};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.8;
    model.materials.push_back(m);
    return materials_[c] = int(model.materials.size()) - 1;
  }

  // A mesh of the body's shapes; -1 if it has none.
  int bodyMesh(const BodyDescription& body, const std::string& modelFile, render::MeshCache& meshes) {
    const auto& shapes = body.visual.empty() ? body.collision : body.visual;
    tinygltf::Mesh mesh;
    mesh.name = body.name;
    for (const ShapeDescription& s : shapes) {
      render::TriMesh m;
      try {
        m = meshes.shape(s, modelFile);
      } catch (const std::exception&) {
        continue;  // an unreadable mesh file: the body keeps its other shapes
      }
      if (s.type != ShapeType::Mesh) m.color = {0.82f, 0.42f, 0.18f, 1.0f};
      if (m.indices.empty()) continue;
      tinygltf::Primitive p;
      p.mode = TINYGLTF_MODE_TRIANGLES;
      p.attributes["POSITION"] = accessor(m.positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
      // The spec wants unit normals: renormalize what transforms and files give.
      std::vector<float> n = m.normals;
      for (size_t i = 0; i + 2 < n.size(); i += 3) {
        const Eigen::Vector3f v = Eigen::Vector3f(n[i], n[i + 1], n[i + 2]).normalized();
        n[i] = v.x();
        n[i + 1] = v.y();
        n[i + 2] = v.z();
      }
      p.attributes["NORMAL"] = accessor(n, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      p.indices = indexAccessor(m.indices);
      p.material = material(m.color);
      mesh.primitives.push_back(p);
    }
    if (mesh.primitives.empty()) return -1;
    model.meshes.push_back(mesh);
    return int(model.meshes.size()) - 1;
  }

 private:
  std::map<std::array<float, 4>, int> materials_;
};

}  // namespace

void writeGltfAnimation(const std::string& path, std::span<const MotionClip> clips, render::MeshCache& meshes) {
  GltfBuilder g;
  tinygltf::Scene scene;
  scene.name = "stuntman";
  tinygltf::Animation animation;
  animation.name = "motion";
  for (const MotionClip& clip : clips) {
    if (!clip.model || clip.size() == 0) continue;
    const ModelDescription& m = *clip.model;
    tinygltf::Node root;
    root.name = clip.systemName;
    const int rootIndex = int(g.model.nodes.size());
    g.model.nodes.push_back(root);
    scene.nodes.push_back(rootIndex);

    // Sample times from 0, shared by every channel of this system.
    std::vector<float> times;
    for (double t : clip.times) times.push_back(float(t - clip.times.front()));
    const int input = g.accessor(times, TINYGLTF_TYPE_SCALAR, 1, 0, true);

    for (size_t b = 0; b < m.bodies.size(); ++b) {
      tinygltf::Node node;
      node.name = clips.size() > 1 ? clip.systemName + "." + m.bodies[b].name : m.bodies[b].name;
      node.mesh = g.bodyMesh(m.bodies[b], m.sourceFile, meshes);
      const BodyPose& first = clip.poses.front()[b];
      node.translation = {first.position.x(), first.position.y(), first.position.z()};
      node.rotation = {first.rotation.x(), first.rotation.y(), first.rotation.z(), first.rotation.w()};
      const int nodeIndex = int(g.model.nodes.size());
      g.model.nodes.push_back(node);
      g.model.nodes[size_t(rootIndex)].children.push_back(nodeIndex);

      std::vector<float> translation, rotation;
      Quat previous = first.rotation;
      for (const auto& frame : clip.poses) {
        const BodyPose& p = frame[b];
        translation.insert(translation.end(), {float(p.position.x()), float(p.position.y()), float(p.position.z())});
        Quat q = p.rotation.normalized();
        if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
        previous = q;
        rotation.insert(rotation.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
      }
      for (const auto& [path_, values, type, n] :
           {std::tuple{"translation", &translation, TINYGLTF_TYPE_VEC3, 3}, std::tuple{"rotation", &rotation, TINYGLTF_TYPE_VEC4, 4}}) {
        tinygltf::AnimationSampler s;
        s.input = input;
        s.output = g.accessor(*values, type, n, 0, false);
        s.interpolation = "LINEAR";
        animation.samplers.push_back(s);
        tinygltf::AnimationChannel c;
        c.sampler = int(animation.samplers.size()) - 1;
        c.target_node = nodeIndex;
        c.target_path = path_;
        animation.channels.push_back(c);
      }
    }
  }
  if (scene.nodes.empty()) throw Error(path + ": nothing to export (no character was recorded)");
  g.model.scenes.push_back(scene);
  g.model.defaultScene = 0;
  if (!animation.channels.empty()) g.model.animations.push_back(animation);
  // GLB chunks are 4-byte aligned; the buffer length is its data's.
  g.model.buffers[0].data.resize((g.model.buffers[0].data.size() + 3) & ~size_t(3), 0);

  tinygltf::TinyGLTF writer;
  const std::string tmp = temporaryPath(path);
  if (!writer.WriteGltfSceneToFile(&g.model, tmp, true, true, false, true))
    throw Error(path + ": cannot write the glTF file (is the folder there and writable?)");
  commitFile(tmp, path);
}

}  // namespace stuntman::capture
