// The support polygon S of the paper's §3: the convex hull, on the ground plane, of the contact
// points of the feet that touch the ground, with a signed distance for "projection(c) ∈ S", and
// the shrunken polygon S_s of §4.2.3 ("a subset of S, shorter along the front-to-back axis").
//
// Ground coordinates: a point (x, y, z) of the y-up world projects to g = (x, z) (metres). A
// planar character moves in the x–y plane only; its feet sit at different z (left and right hip),
// which would make a one-foot stance a segment off the character's own plane. For such a
// character use GroundProjection::SagittalLine: g = (x, 0), so every support is a point or a
// segment along x and "inside" means the x-projection lies within it.
//
// Degenerate supports (all of which are handled by the same calls):
//   one point        inside within `tolerance` of it; signedDistance = tolerance − |g − p|
//   a segment        a strip of half-width `tolerance` across the segment; inside a point's
//                    distance is its distance to the nearer END (along the segment), not capped
//                    by the tolerance, so a planar character's margin is the x-distance to the
//                    heel or toe
//   a polygon        ordinary signed distance to the boundary (positive inside)
//   empty            never inside; signedDistance = −∞
//
// Building never allocates once the point buffers have grown to the largest contact count.
#pragma once

#include <Eigen/Core>

#include <span>
#include <vector>

namespace stuntman {

using Vec2 = Eigen::Vector2d;

enum class GroundProjection {
  Plane,         // g = (x, z): 3D characters
  SagittalLine,  // g = (x, 0): planar characters moving in the x–y plane
};

// The ground coordinates of a world point (y up), m.
inline Vec2 projectToGround(const Eigen::Vector3d& p, GroundProjection projection) {
  return projection == GroundProjection::Plane ? Vec2(p.x(), p.z()) : Vec2(p.x(), 0.0);
}

struct SupportPolygonSettings {
  // Half-width of a segment support and radius of a point support, m.
  double tolerance = 0.02;
};

class SupportPolygon {
 public:
  enum class Shape { Empty, Point, Segment, Polygon };

  SupportPolygon() { reserve(16); }
  // Grows the buffers for `points` contact points, so that later builds do not allocate.
  void reserve(size_t points);

  // Convex hull of `points` (ground coordinates, m), Andrew's monotone chain. Any number of
  // points, in any order, with duplicates.
  void build(std::span<const Vec2> points, const SupportPolygonSettings& settings = {});
  // S_s: this polygon cut to the central `factor` of its extent along `facing` (a ground
  // direction, need not be unit; a zero vector leaves the polygon unchanged). The cut keeps the
  // full width where the polygon is that wide, so S_s ⊆ S always. factor in [0, 1].
  void buildShrunk(const SupportPolygon& support, const Vec2& facing, double factor);
  void clear();

  Shape shape() const { return shape_; }
  bool empty() const { return shape_ == Shape::Empty; }
  // Hull vertices, counter-clockwise in the (g0, g1) = (x, z) plane (cross(b − a, c − b) > 0):
  // 1 vertex for a point, 2 for a segment (its ends), ≥ 3 for a polygon. Collinear points of the
  // hull are dropped.
  std::span<const Vec2> vertices() const { return {vertices_.data(), count_}; }
  double tolerance() const { return tolerance_; }
  // Area of a polygon, 0 for the degenerate shapes, m².
  double area() const;
  // The vertex average (the middle of a segment), m. Zero when empty.
  Vec2 centre() const;
  // Extent along a ground direction (unit or not): max − min of the vertices' projections, m.
  double extent(const Vec2& direction) const;

  // Signed distance of ground point g to the boundary: positive inside, negative outside, m.
  double signedDistance(const Vec2& g) const;
  bool contains(const Vec2& g) const { return signedDistance(g) >= 0.0; }

 private:
  std::vector<Vec2> vertices_;  // hull, first count_ entries
  std::vector<Vec2> scratch_;   // sorted input points
  std::vector<Vec2> clip_;      // buildShrunk's clipped points
  size_t count_ = 0;
  Shape shape_ = Shape::Empty;
  double tolerance_ = 0.02;
};

}  // namespace stuntman
