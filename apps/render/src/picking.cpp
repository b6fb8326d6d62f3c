// Ray casts against spheres, capsules, boxes (slabs) and triangle meshes (Möller–Trumbore).
#include "stuntman/render/picking.hpp"

#include <cmath>
#include <limits>

namespace stuntman::render {

namespace {

// Smallest t >= 0 with |o + t d - c| = r, for unit d.
std::optional<double> raySphere(const Vec3& o, const Vec3& d, const Vec3& c, double r) {
  const Vec3 m = o - c;
  const double b = m.dot(d), cc = m.squaredNorm() - r * r;
  if (cc > 0 && b > 0) return std::nullopt;
  const double disc = b * b - cc;
  if (disc < 0) return std::nullopt;
  return std::max(0.0, -b - std::sqrt(disc));
}

// Capsule of radius r around the segment from -h to +h on y (local frame).
std::optional<double> rayCapsule(const Vec3& o, const Vec3& d, double r, double h) {
  std::optional<double> best;
  auto keep = [&](std::optional<double> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  // The infinite cylinder about y, kept where |y| <= h.
  const double a = d.x() * d.x() + d.z() * d.z();
  if (a > 1e-12) {
    const double b = o.x() * d.x() + o.z() * d.z(), c = o.x() * o.x() + o.z() * o.z() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double y = o.y() + t * d.y();
      if (t >= 0 && std::abs(y) <= h) keep(t);
      else if (c <= 0 && std::abs(o.y()) <= h) keep(0.0);
    }
  }
  keep(raySphere(o, d, Vec3(0, h, 0), r));
  keep(raySphere(o, d, Vec3(0, -h, 0), r));
  return best;
}

// Axis-aligned box of half extents e (local frame), by slabs.
std::optional<double> rayBox(const Vec3& o, const Vec3& d, const Vec3& e) {
  double tmin = 0, tmax = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > e[k]) return std::nullopt;
      continue;
    }
    double t1 = (-e[k] - o[k]) / d[k], t2 = (e[k] - o[k]) / d[k];
    if (t1 > t2) std::swap(t1, t2);
    tmin = std::max(tmin, t1);
    tmax = std::min(tmax, t2);
    if (tmin > tmax) return std::nullopt;
  }
  return tmin;
}

std::optional<double> rayMesh(const Vec3& o, const Vec3& d, const TriMesh& m) {
  std::optional<double> best;
  auto vertex = [&](uint32_t i) {
    return Vec3(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
  };
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 a = vertex(m.indices[t]), e1 = vertex(m.indices[t + 1]) - a, e2 = vertex(m.indices[t + 2]) - a;
    const Vec3 p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) continue;
    const Vec3 s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = e2.dot(q) / det;
    if (dist >= 0 && (!best || dist < *best)) best = dist;
  }
  return best;
}

}  // namespace

std::optional<double> rayShape(const Ray& ray, const ShapeDescription& shape, const Eigen::Isometry3d& X_world_body,
                               MeshCache& meshes, const std::string& modelFile) {
  // Cast in the shape's own frame: rigid transforms keep distances along the ray.
  Eigen::Isometry3d X_body_shape = Eigen::Isometry3d::Identity();
  X_body_shape.linear() = shape.rotation.normalized().toRotationMatrix();
  X_body_shape.translation() = shape.position;
  const Eigen::Isometry3d X_shape_world = (X_world_body * X_body_shape).inverse();
  const Vec3 o = X_shape_world * ray.origin, d = X_shape_world.linear() * ray.direction;
  switch (shape.type) {
    case ShapeType::Sphere: return raySphere(o, d, Vec3::Zero(), shape.radius);
    case ShapeType::Capsule: return rayCapsule(o, d, shape.radius, shape.length / 2);
    case ShapeType::Box: return rayBox(o, d, shape.size / 2);
    case ShapeType::Mesh: {
      // The cached file mesh is in the file's frame, which is the shape frame.
      return rayMesh(o, d, meshes.file(resolvePath(shape.mesh, modelFile)));
    }
  }
  return std::nullopt;
}

std::optional<PickHit> pickBody(const World& world, const Ray& ray, MeshCache& meshes) {
  std::optional<PickHit> best;
  for (const auto& sys : world.systems()) {
    const ModelDescription* model = sys->model();
    if (!model || sys->bodies.size() != model->bodies.size()) continue;
    for (size_t b = 0; b < model->bodies.size(); ++b) {
      const BodyDescription& body = model->bodies[b];
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = sys->bodies[b].R;
      X.translation() = sys->bodies[b].p;
      const auto& shapes = body.collision.empty() ? body.visual : body.collision;
      for (const ShapeDescription& s : shapes) {
        std::optional<double> t;
        try {
          t = rayShape(ray, s, X, meshes, model->sourceFile);
        } catch (const std::exception&) {
          continue;  // an unreadable mesh is not pickable
        }
        if (t && (!best || *t < best->distance)) {
          PickHit h;
          h.system = sys.get();
          h.body = static_cast<int>(b);
          h.distance = *t;
          h.point = ray.origin + *t * ray.direction;
          h.pointInBody = X.inverse() * h.point;
          best = h;
        }
      }
    }
  }
  return best;
}

}  // namespace stuntman::render
