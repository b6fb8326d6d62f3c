// Picking: the body under the cursor, by casting a ray against every body's collision shapes
// (visual shapes for a body without collision shapes). World frame, m.
#pragma once

#include "stuntman/render/camera.hpp"
#include "stuntman/render/mesh.hpp"
#include "stuntman/world.hpp"

#include <optional>

namespace stuntman::render {

struct PickHit {
  const System* system = nullptr;
  int body = -1;
  double distance = 0.0;             // along the ray, m
  Vec3 point = Vec3::Zero();         // world
  Vec3 pointInBody = Vec3::Zero();   // the same point in the body frame
};

// Distance along `ray` to the first hit of one shape given in a body frame at X_world_body, or
// nullopt when it misses. `meshes` reads mesh shapes (relative to `modelFile`).
std::optional<double> rayShape(const Ray& ray, const ShapeDescription& shape, const Eigen::Isometry3d& X_world_body,
                               MeshCache& meshes, const std::string& modelFile);

std::optional<PickHit> pickBody(const World& world, const Ray& ray, MeshCache& meshes);

}  // namespace stuntman::render
