// Support polygon S and shrunken polygon S_s (Faloutsos et al. 2001, §3 and §4.2.3).
//
// Hull: Andrew's monotone chain (A. M. Andrew, "Another efficient algorithm for convex hulls in
// two dimensions", IPL 9(5), 1979): sort the points by (g0, g1), build the lower and the upper
// chain keeping only left turns, O(n log n). cross(o, a, b) = (a − o) × (b − o) is the z of the
// 2D cross product; > 0 is a left (counter-clockwise) turn.
//
// Signed distance to a convex CCW polygon: with the outward edge normals n_k, a point is inside
// iff n_k · (g − a_k) ≤ 0 for every edge; inside, its distance to the boundary is the smallest
// −n_k · (g − a_k) (for a convex polygon the nearest boundary point lies on the nearest edge
// line); outside it is the distance to the nearest edge segment.
//
// S_s: Sutherland–Hodgman clipping of S against the slab |(g − m) · f| ≤ factor · extent / 2 about
// the middle m of S's extent along the facing direction f, then a hull of what is left.
#include "stuntman/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stuntman {

namespace {

// Areas (m²) under which three points count as collinear, and distances (m) under which two
// points count as one: far below any foot dimension, far above rounding of metre-sized values.
constexpr double kCollinearArea = 1e-12;
constexpr double kSamePoint = 1e-9;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segmentDistance(const Vec2& g, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((g - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (g - (a + t * e)).norm();
}

}  // namespace

void SupportPolygon::reserve(size_t points) {
  if (scratch_.capacity() < 2 * points + 4) scratch_.reserve(2 * points + 4);
  if (vertices_.capacity() < 2 * points + 2) vertices_.reserve(2 * points + 2);
  if (clip_.capacity() < 2 * points + 4) clip_.reserve(2 * points + 4);
}

void SupportPolygon::clear() {
  count_ = 0;
  shape_ = Shape::Empty;
}

void SupportPolygon::build(std::span<const Vec2> points, const SupportPolygonSettings& settings) {
  tolerance_ = settings.tolerance;
  clear();
  if (points.empty()) return;
  reserve(points.size());

  // Sort lexicographically and drop repeated points. The x keys are snapped to a kSamePoint grid:
  // points on an edge that is vertical up to round-off (the corners of a turned foot) then sort by
  // y, along the edge, as the chain's collinear test assumes; sorted by their noise instead, an
  // outer corner could be popped as "collinear" between two points of its own edge.
  scratch_.assign(points.begin(), points.end());
  std::sort(scratch_.begin(), scratch_.end(), [](const Vec2& a, const Vec2& b) {
    const double ax = std::round(a.x() / kSamePoint), bx = std::round(b.x() / kSamePoint);
    return ax < bx || (ax == bx && a.y() < b.y());
  });
  size_t n = 1;
  for (size_t i = 1; i < scratch_.size(); ++i) {
    if ((scratch_[i] - scratch_[n - 1]).norm() > kSamePoint) scratch_[n++] = scratch_[i];
  }
  vertices_.resize(std::max(vertices_.size(), 2 * n + 2));
  if (n == 1) {
    vertices_[0] = scratch_[0];
    count_ = 1;
    shape_ = Shape::Point;
    return;
  }

  // Lower chain left to right, then upper chain right to left; collinear points are popped.
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(vertices_[k - 2], vertices_[k - 1], scratch_[i]) <= kCollinearArea) --k;
    vertices_[k++] = scratch_[i];
  }
  for (size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(vertices_[k - 2], vertices_[k - 1], scratch_[i]) <= kCollinearArea) --k;
    vertices_[k++] = scratch_[i];
  }
  count_ = k - 1;  // the last point repeats the first
  if (count_ >= 3) {
    shape_ = Shape::Polygon;
    return;
  }
  // Collinear input: the hull is the segment between the two extreme points, which the sort put
  // first and last.
  vertices_[0] = scratch_[0];
  vertices_[1] = scratch_[n - 1];
  count_ = 2;
  shape_ = Shape::Segment;
}

void SupportPolygon::buildShrunk(const SupportPolygon& support, const Vec2& facing, double factor) {
  const std::span<const Vec2> v = support.vertices();
  const double len = facing.norm();
  reserve(v.size());
  if (v.empty() || len <= 0.0 || factor >= 1.0) {
    build(v, {support.tolerance_});
    return;
  }
  const Vec2 f = facing / len;

  // The slab [lo, hi] of projections on f kept by S_s.
  double sMin = std::numeric_limits<double>::infinity(), sMax = -sMin;
  for (const Vec2& p : v) {
    sMin = std::min(sMin, p.dot(f));
    sMax = std::max(sMax, p.dot(f));
  }
  const double mid = 0.5 * (sMin + sMax), half = 0.5 * std::max(factor, 0.0) * (sMax - sMin);
  const double lo = mid - half, hi = mid + half;

  // Clip the closed vertex loop against s ≥ lo, then s ≤ hi (a segment is a two-vertex loop, whose
  // clipped ends come out twice; the hull below merges them).
  clip_.assign(v.begin(), v.end());
  auto clipAgainst = [&](double bound, double sign) {
    const size_t m = clip_.size();
    if (m == 0) return;
    scratch_.clear();
    for (size_t i = 0; i < m; ++i) {
      const Vec2& a = clip_[i];
      const Vec2& b = clip_[(i + 1) % m];
      const double da = sign * (a.dot(f) - bound), db = sign * (b.dot(f) - bound);  // ≥ 0 kept
      if (da >= 0.0) scratch_.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) scratch_.push_back(a + (b - a) * (da / (da - db)));
    }
    clip_.swap(scratch_);
  };
  clipAgainst(lo, 1.0);
  clipAgainst(hi, -1.0);
  // build() sorts into scratch_, so hand it the clipped points from clip_.
  build(clip_, {support.tolerance_});
}

double SupportPolygon::area() const {
  if (shape_ != Shape::Polygon) return 0.0;
  double twice = 0.0;
  for (size_t i = 0; i < count_; ++i) twice += cross(Vec2::Zero(), vertices_[i], vertices_[(i + 1) % count_]);
  return 0.5 * twice;
}

Vec2 SupportPolygon::centre() const {
  Vec2 c = Vec2::Zero();
  for (size_t i = 0; i < count_; ++i) c += vertices_[i];
  return count_ ? Vec2(c / static_cast<double>(count_)) : c;
}

double SupportPolygon::extent(const Vec2& direction) const {
  const double len = direction.norm();
  if (count_ == 0 || len <= 0.0) return 0.0;
  double sMin = std::numeric_limits<double>::infinity(), sMax = -sMin;
  for (size_t i = 0; i < count_; ++i) {
    const double s = vertices_[i].dot(direction) / len;
    sMin = std::min(sMin, s);
    sMax = std::max(sMax, s);
  }
  return sMax - sMin;
}

double SupportPolygon::signedDistance(const Vec2& g) const {
  switch (shape_) {
    case Shape::Empty:
      return -std::numeric_limits<double>::infinity();
    case Shape::Point:
      return tolerance_ - (g - vertices_[0]).norm();
    case Shape::Segment: {
      // u along the segment from its first end, w across it.
      const Vec2 a = vertices_[0];
      const Vec2 e = vertices_[1] - a;
      const double length = e.norm();
      const Vec2 t = e / length;
      const double u = (g - a).dot(t), w = t.x() * (g - a).y() - t.y() * (g - a).x();
      const double along = std::min(u, length - u), across = tolerance_ - std::abs(w);
      if (across >= 0.0) return along;
      if (along >= 0.0) return across;
      return -std::hypot(along, across);
    }
    case Shape::Polygon: {
      double inside = std::numeric_limits<double>::infinity();
      bool isInside = true;
      for (size_t i = 0; i < count_; ++i) {
        const Vec2& a = vertices_[i];
        const Vec2 e = vertices_[(i + 1) % count_] - a;
        const Vec2 nOut = Vec2(e.y(), -e.x()) / e.norm();
        const double d = nOut.dot(g - a);
        if (d > 0.0) isInside = false;
        inside = std::min(inside, -d);
      }
      if (isInside) return inside;
      double outside = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < count_; ++i)
        outside = std::min(outside, segmentDistance(g, vertices_[i], vertices_[(i + 1) % count_]));
      return -outside;
    }
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace stuntman
