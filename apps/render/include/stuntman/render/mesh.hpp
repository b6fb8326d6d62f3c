// Triangle meshes on the CPU: the primitives of model shapes, glTF files, and a cache of both.
//
// Everything here is OpenGL-free: the renderer uploads these meshes, the glTF exporter embeds them,
// picking tests rays against the shapes they came from. Frames: a mesh is expressed in the frame it
// is drawn in (a body frame for body shapes, the world for terrain). Units: m.
#pragma once

#include "stuntman/model_description.hpp"

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace stuntman::render {

struct TriMesh {
  std::vector<float> positions;  // x, y, z per vertex
  std::vector<float> normals;    // unit, one per vertex
  std::vector<uint32_t> indices; // three per triangle, counter-clockwise seen from outside
  std::array<float, 4> color{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA (glTF baseColorFactor)

  size_t vertexCount() const { return positions.size() / 3; }
  void append(const TriMesh& other);  // keeps this mesh's colour
  void transform(const Eigen::Isometry3d& X);
};

// Unit-free primitives, centred at the origin.
TriMesh makeSphere(double radius, int slices = 24, int stacks = 12);
TriMesh makeCapsule(double radius, double length, int slices = 20, int stacks = 8);  // axis along y
TriMesh makeBox(const Vec3& size);                                                     // full extents
TriMesh makeCylinder(double radius, double length, int slices = 12);  // from y = 0 to y = length
TriMesh makeCone(double radius, double length, int slices = 12);      // base at y = 0, apex at y = length

// Reads every triangle primitive of a glTF 2.0 file (.gltf or .glb) in its default scene, with node
// transforms applied; normals are computed per face when the file has none. The colour is the
// first material's baseColorFactor. Throws stuntman::Error naming the file on failure.
TriMesh loadGltfMesh(const std::string& path);

// The mesh of one shape in its body frame (the shape's pose applied). Mesh files are found relative
// to `modelFile`'s folder and read once per process through `cache`.
class MeshCache {
 public:
  const TriMesh& file(const std::string& path);
  TriMesh shape(const ShapeDescription& shape, const std::string& modelFile);

 private:
  std::map<std::string, std::unique_ptr<TriMesh>> files_;
};

// The folder of `file` ("" if it has none), and `relative` resolved against it.
std::string folderOf(const std::string& file);
std::string resolvePath(const std::string& relative, const std::string& baseFile);

}  // namespace stuntman::render
