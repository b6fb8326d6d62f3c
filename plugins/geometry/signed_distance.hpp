// Exact signed distances to the solids the terrain geometries are made of: an oriented box and a
// prism (a simple polygon extruded along a horizontal axis). See signed_distance.cpp for the maths.
//
// Frames: a PrismFrame is a right-handed orthonormal frame (u, up, w) at `origin`, world
// coordinates. Local coordinates (a, b, c) of a world point p are its components along u, up and
// w: p = origin + a u + b up + c w. Boxes are centred on the origin with half extents along
// (u, up, w); prisms have their polygon in the (a, b) plane and span |c| <= halfWidth.
// Units: metres. Distances are negative inside the solid; normals point out of it.
#pragma once

#include "stuntman/object.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace stuntman::geometry {

using Vec2 = Eigen::Vector2d;

struct PrismFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 u = Vec3::UnitX(), up = Vec3::UnitY(), w = Vec3::UnitZ();

  // A frame with `up` = world y and u = the horizontal part of `direction` (w = u × up), or u
  // rotated by `yaw` about y from world x when direction is null. Throws Error when direction
  // has no horizontal part.
  static PrismFrame horizontal(const Vec3& origin, const Vec3& direction);
  static PrismFrame yawed(const Vec3& origin, double yaw);

  Vec3 toLocal(const Vec3& p) const {
    const Vec3 d = p - origin;
    return {d.dot(u), d.dot(up), d.dot(w)};
  }
  Vec3 toWorld(const Vec3& local) const { return origin + local.x() * u + local.y() * up + local.z() * w; }
  Vec3 directionToWorld(const Vec3& local) const { return local.x() * u + local.y() * up + local.z() * w; }
};

// Signed distance from p to the box of half extents `half` (m, along u, up, w) centred on the
// frame's origin.
SurfaceSample boxSample(const PrismFrame& frame, const Vec3& half, const Vec3& p);

// Signed distance from p to the prism whose cross-section is `polygon` (counter-clockwise in the
// (a, b) plane, simple, at least 3 vertices) and which spans |c| <= halfWidth.
SurfaceSample prismSample(const PrismFrame& frame, std::span<const Vec2> polygon, double halfWidth, const Vec3& p);

// The 2D part of prismSample: signed distance from q to the polygon's boundary, the outward normal
// of the nearest feature and the closest boundary point.
struct PolygonSample {
  double distance = 0.0;
  Vec2 normal = Vec2::UnitY();
  Vec2 point = Vec2::Zero();
};
PolygonSample polygonSample(std::span<const Vec2> polygon, const Vec2& q);

// Appends the closed surface of a prism to a triangle mesh (world frame): the side quads of the
// profile's edges, and the two caps drawn as fans over `capPieces`, convex counter-clockwise
// polygons that tile the profile (the profile itself when it is convex; one column per step for
// stairs). No internal faces are drawn.
void appendPrism(const PrismFrame& frame, std::span<const Vec2> profile, std::span<const std::vector<Vec2>> capPieces,
                 double halfWidth, std::vector<Vec3>& vertices, std::vector<int>& indices);
// The same for a convex profile.
void appendConvexPrism(const PrismFrame& frame, std::span<const Vec2> convexPolygon, double halfWidth,
                       std::vector<Vec3>& vertices, std::vector<int>& indices);

// The axis-aligned bounds (world) of a prism, from its corner vertices.
void prismBounds(const PrismFrame& frame, std::span<const Vec2> polygon, double halfWidth, Vec3& lo, Vec3& hi);

}  // namespace stuntman::geometry
