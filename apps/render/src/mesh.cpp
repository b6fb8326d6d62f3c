// Primitive meshes and the shape → mesh mapping.
#include "stuntman/render/mesh.hpp"

#include <cmath>
#include <filesystem>

namespace stuntman::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

void addVertex(TriMesh& m, const Vec3& p, const Vec3& n) {
  m.positions.insert(m.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
  m.normals.insert(m.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
}

// A surface of revolution about y given as a profile of (radius, y, normal-in-profile) rings.
struct Ring {
  double r, y, nr, ny;
};
TriMesh revolve(const std::vector<Ring>& rings, int slices) {
  TriMesh m;
  for (const Ring& ring : rings) {
    for (int s = 0; s <= slices; ++s) {
      const double a = 2 * kPi * s / slices;
      const double c = std::cos(a), sn = std::sin(a);
      addVertex(m, Vec3(ring.r * c, ring.y, -ring.r * sn), Vec3(ring.nr * c, ring.ny, -ring.nr * sn).normalized());
    }
  }
  const uint32_t row = static_cast<uint32_t>(slices + 1);
  for (uint32_t k = 0; k + 1 < rings.size(); ++k) {
    for (uint32_t s = 0; s < static_cast<uint32_t>(slices); ++s) {
      // Rings go from bottom to top; with x→-z as s grows, this winding faces outward.
      const uint32_t a = k * row + s, b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

}  // namespace

void TriMesh::append(const TriMesh& other) {
  const uint32_t base = static_cast<uint32_t>(vertexCount());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (uint32_t i : other.indices) indices.push_back(base + i);
}

void TriMesh::transform(const Eigen::Isometry3d& X) {
  for (size_t i = 0; i < vertexCount(); ++i) {
    const Vec3 p = X * Vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    const Vec3 n = X.linear() * Vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
    for (int k = 0; k < 3; ++k) {
      positions[3 * i + k] = float(p[k]);
      normals[3 * i + k] = float(n[k]);
    }
  }
}

TriMesh makeSphere(double radius, int slices, int stacks) {
  std::vector<Ring> rings;
  for (int k = 0; k <= stacks; ++k) {
    const double phi = -kPi / 2 + kPi * k / stacks;
    rings.push_back({radius * std::cos(phi), radius * std::sin(phi), std::cos(phi), std::sin(phi)});
  }
  return revolve(rings, slices);
}

TriMesh makeCapsule(double radius, double length, int slices, int stacks) {
  // Bottom hemisphere, then top hemisphere shifted by the length: the cylinder is the band between.
  std::vector<Ring> rings;
  for (int k = 0; k <= stacks; ++k) {
    const double phi = -kPi / 2 + (kPi / 2) * k / stacks;
    rings.push_back({radius * std::cos(phi), -length / 2 + radius * std::sin(phi), std::cos(phi), std::sin(phi)});
  }
  for (int k = 0; k <= stacks; ++k) {
    const double phi = (kPi / 2) * k / stacks;
    rings.push_back({radius * std::cos(phi), length / 2 + radius * std::sin(phi), std::cos(phi), std::sin(phi)});
  }
  return revolve(rings, slices);
}

TriMesh makeCylinder(double radius, double length, int slices) {
  TriMesh m = revolve({{radius, 0, 1, 0}, {radius, length, 1, 0}}, slices);
  TriMesh caps = revolve({{0, 0, 0, -1}, {radius, 0, 0, -1}}, slices);
  caps.append(revolve({{radius, length, 0, 1}, {0, length, 0, 1}}, slices));
  m.append(caps);
  return m;
}

TriMesh makeCone(double radius, double length, int slices) {
  const double slant = std::hypot(radius, length);
  TriMesh m = revolve({{radius, 0, length / slant, radius / slant}, {0, length, length / slant, radius / slant}}, slices);
  m.append(revolve({{0, 0, 0, -1}, {radius, 0, 0, -1}}, slices));
  return m;
}

TriMesh makeBox(const Vec3& size) {
  TriMesh m;
  const Vec3 h = size / 2;
  // Each face: its normal axis, sign, and the two in-plane axes in counter-clockwise order.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      const uint32_t base = static_cast<uint32_t>(m.vertexCount());
      const double cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int c = 0; c < 4; ++c) {
        Vec3 p;
        p[axis] = sign * h[axis];
        p[u] = cu[c] * h[u];
        p[v] = cv[c] * h[v];
        addVertex(m, p, n);
      }
      if (sign > 0) m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  }
  return m;
}

const TriMesh& MeshCache::file(const std::string& path) {
  auto it = files_.find(path);
  if (it == files_.end()) it = files_.emplace(path, std::make_unique<TriMesh>(loadGltfMesh(path))).first;
  return *it->second;
}

TriMesh MeshCache::shape(const ShapeDescription& s, const std::string& modelFile) {
  TriMesh m;
  switch (s.type) {
    case ShapeType::Sphere: m = makeSphere(s.radius); break;
    case ShapeType::Capsule: m = makeCapsule(s.radius, s.length); break;
    case ShapeType::Box: m = makeBox(s.size); break;
    case ShapeType::Mesh: m = file(resolvePath(s.mesh, modelFile)); break;
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = s.rotation.normalized().toRotationMatrix();
  X.translation() = s.position;
  m.transform(X);
  return m;
}

std::string folderOf(const std::string& file) { return std::filesystem::path(file).parent_path().string(); }

std::string resolvePath(const std::string& relative, const std::string& baseFile) {
  const std::filesystem::path p(relative);
  if (p.is_absolute() || baseFile.empty()) return relative;
  return (std::filesystem::path(baseFile).parent_path() / p).lexically_normal().string();
}

}  // namespace stuntman::render
