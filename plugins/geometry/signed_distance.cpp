// Exact signed distance, outward normal and closest surface point for boxes and extruded polygons.
//
// The penalty contact of actuators/contact reads the penetration depth and the normal from these
// functions at every integrator stage, so they must be exact (a distance that is only a bound, as
// a min over overlapping pieces is inside a union, pushes feet out of the wrong face) and cheap.
//
// Box (half extents h, local point x). Let q = |x| - h componentwise.
//   outside (some q_i > 0): the closest point is x clamped to [-h, h]; the distance is the length
//     of x - clamp(x) and the normal its direction (a face, an edge or a corner, all the same).
//   inside (every q_i <= 0): the nearest face is the one of the largest q_i; the distance is that
//     q_i (negative) and the normal the face's axis, signed like x_i.
//
// Polygon (2D, counter-clockwise, simple):
//   |d| = min over edges of the distance to the segment; the closest point is on that edge.
//   The sign comes from a crossing-number inside test (a ray along +a, edges counted half-open
//   in b so that vertices on the ray are not counted twice).
//   The normal is (p - c)/|d| outside and (c - p)/|d| inside, which is the gradient of the
//   distance, so it is right at convex and reflex corners alike (the inner corner of a stair: a
//   point just under the tread at the riser is pushed up, not into the next step). On the boundary
//   itself (|d| ~ 0) it falls back to the nearest edge's outward normal (e_b, -e_a)/|e|.
//
// Prism = polygon × [-w, w] along c: with d2 the polygon distance of (a, b) and dz = |c| - w,
//   both > 0       d = sqrt(d2² + dz²) (an edge of the prism; normal along p - closest)
//   one > 0        d = that one (a side face or a cap)
//   both <= 0      d = max(d2, dz) (inside: the nearer of side and cap)
// which is the exact distance of an extrusion (the Minkowski structure of a product of sets).
#include "signed_distance.hpp"

#include "stuntman/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stuntman::geometry {

namespace {
constexpr double kOnSurface = 1e-12;  // m: below this a point counts as on the boundary
}

PrismFrame PrismFrame::horizontal(const Vec3& origin, const Vec3& direction) {
  Vec3 u(direction.x(), 0.0, direction.z());
  if (u.norm() < 1e-9)
    throw Error("direction [" + std::to_string(direction.x()) + ", " + std::to_string(direction.y()) + ", " +
                std::to_string(direction.z()) + "] has no horizontal part; expected e.g. [1, 0, 0]");
  PrismFrame f;
  f.origin = origin;
  f.u = u.normalized();
  f.up = Vec3::UnitY();
  f.w = f.u.cross(f.up);
  return f;
}

PrismFrame PrismFrame::yawed(const Vec3& origin, double yaw) {
  // Rotation about +y by yaw: x -> (cos, 0, -sin), z -> (sin, 0, cos).
  PrismFrame f;
  f.origin = origin;
  f.u = Vec3(std::cos(yaw), 0.0, -std::sin(yaw));
  f.up = Vec3::UnitY();
  f.w = Vec3(std::sin(yaw), 0.0, std::cos(yaw));
  return f;
}

SurfaceSample boxSample(const PrismFrame& frame, const Vec3& half, const Vec3& p) {
  const Vec3 x = frame.toLocal(p);
  const Vec3 q = x.cwiseAbs() - half;
  SurfaceSample s;
  if ((q.array() > 0.0).any()) {
    // Outside: clamp onto the box.
    const Vec3 c = x.cwiseMax(-half).cwiseMin(half);
    const Vec3 d = x - c;
    s.distance = d.norm();
    s.normal = frame.directionToWorld(d / s.distance);
    s.point = frame.toWorld(c);
    return s;
  }
  // Inside: the nearest face.
  int i = 0;
  q.maxCoeff(&i);
  const double sign = x[i] >= 0.0 ? 1.0 : -1.0;
  Vec3 n = Vec3::Zero();
  n[i] = sign;
  Vec3 c = x;
  c[i] = sign * half[i];
  s.distance = q[i];
  s.normal = frame.directionToWorld(n);
  s.point = frame.toWorld(c);
  return s;
}

PolygonSample polygonSample(std::span<const Vec2> polygon, const Vec2& q) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 closest = polygon[0];
  size_t bestEdge = 0;
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2& a = polygon[k];
    const Vec2& b = polygon[(k + 1) % n];
    // Closest point of the segment ab.
    const Vec2 e = b - a;
    const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec2 c = a + t * e;
    const double d2 = (q - c).squaredNorm();
    if (d2 < best) {
      best = d2;
      closest = c;
      bestEdge = k;
    }
    // Crossing number along +a, half-open in b.
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double aCross = a.x() + (q.y() - a.y()) / (b.y() - a.y()) * e.x();
      if (q.x() < aCross) inside = !inside;
    }
  }
  PolygonSample s;
  const double d = std::sqrt(best);
  s.point = closest;
  s.distance = inside ? -d : d;
  if (d > kOnSurface) {
    s.normal = inside ? Vec2((closest - q) / d) : Vec2((q - closest) / d);
  } else {
    const Vec2 e = polygon[(bestEdge + 1) % n] - polygon[bestEdge];
    s.normal = Vec2(e.y(), -e.x()).normalized();
  }
  return s;
}

SurfaceSample prismSample(const PrismFrame& frame, std::span<const Vec2> polygon, double halfWidth, const Vec3& p) {
  const Vec3 x = frame.toLocal(p);
  const PolygonSample ps = polygonSample(polygon, Vec2(x.x(), x.y()));
  const double side = x.z() >= 0.0 ? 1.0 : -1.0;
  const double dz = std::abs(x.z()) - halfWidth;
  const double d2 = ps.distance;
  SurfaceSample s;
  Vec3 c, n;
  if (d2 > 0.0 && dz > 0.0) {
    // Near an edge between a side face and a cap.
    c = Vec3(ps.point.x(), ps.point.y(), side * halfWidth);
    s.distance = std::hypot(d2, dz);
    n = (x - c) / s.distance;
  } else if (d2 > dz) {
    // A side face is the nearest (outside: the only positive one; inside: the larger).
    c = Vec3(ps.point.x(), ps.point.y(), x.z());
    s.distance = d2;
    n = Vec3(ps.normal.x(), ps.normal.y(), 0.0);
  } else {
    // A cap is the nearest.
    c = Vec3(x.x(), x.y(), side * halfWidth);
    s.distance = dz;
    n = Vec3(0.0, 0.0, side);
  }
  s.point = frame.toWorld(c);
  s.normal = frame.directionToWorld(n);
  return s;
}

void appendPrism(const PrismFrame& frame, std::span<const Vec2> profile, std::span<const std::vector<Vec2>> capPieces,
                 double halfWidth, std::vector<Vec3>& vertices, std::vector<int>& indices) {
  // Caps: each convex piece as a fan. With (u, up, w) right-handed a counter-clockwise polygon in
  // (a, b) is counter-clockwise seen from +w, so the front cap (c = +w) keeps the winding and the
  // back cap reverses it.
  for (const auto& piece : capPieces) {
    const int n = static_cast<int>(piece.size());
    const int base = static_cast<int>(vertices.size());
    for (double c : {halfWidth, -halfWidth})
      for (const Vec2& v : piece) vertices.push_back(frame.toWorld(Vec3(v.x(), v.y(), c)));
    for (int k = 1; k + 1 < n; ++k) {
      indices.insert(indices.end(), {base, base + k, base + k + 1});
      indices.insert(indices.end(), {base + n, base + n + k + 1, base + n + k});
    }
  }
  // Sides: each profile edge k -> k+1 becomes a quad facing along its outward normal.
  const int n = static_cast<int>(profile.size());
  const int base = static_cast<int>(vertices.size());
  for (double c : {halfWidth, -halfWidth})
    for (const Vec2& v : profile) vertices.push_back(frame.toWorld(Vec3(v.x(), v.y(), c)));
  for (int k = 0; k < n; ++k) {
    const int a = base + k, b = base + (k + 1) % n;
    const int a2 = a + n, b2 = b + n;
    indices.insert(indices.end(), {a, a2, b2, a, b2, b});
  }
}

void appendConvexPrism(const PrismFrame& frame, std::span<const Vec2> convexPolygon, double halfWidth,
                       std::vector<Vec3>& vertices, std::vector<int>& indices) {
  const std::vector<Vec2> piece(convexPolygon.begin(), convexPolygon.end());
  appendPrism(frame, convexPolygon, std::span<const std::vector<Vec2>>(&piece, 1), halfWidth, vertices, indices);
}

void prismBounds(const PrismFrame& frame, std::span<const Vec2> polygon, double halfWidth, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (double c : {halfWidth, -halfWidth})
    for (const Vec2& v : polygon) {
      const Vec3 p = frame.toWorld(Vec3(v.x(), v.y(), c));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
}

}  // namespace stuntman::geometry
