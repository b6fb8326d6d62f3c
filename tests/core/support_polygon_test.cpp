// Support polygon S and S_s on hand-made point sets, and against brute force on random ones.
#include "stuntman/support_polygon.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace stuntman;

namespace {

// Independent signed distance: inside by the sign of every edge's cross product, distance by
// sampling each edge densely (slow, but shares no code with the implementation).
double bruteSignedDistance(std::span<const Vec2> ccw, const Vec2& g) {
  bool inside = true;
  double best = 1e9;
  for (size_t i = 0; i < ccw.size(); ++i) {
    const Vec2 a = ccw[i], b = ccw[(i + 1) % ccw.size()];
    const Vec2 e = b - a, d = g - a;
    if (e.x() * d.y() - e.y() * d.x() < 0.0) inside = false;
    for (int k = 0; k <= 20000; ++k) best = std::min(best, (a + e * (k / 20000.0) - g).norm());
  }
  return inside ? best : -best;
}

}  // namespace

TEST_CASE("square: hull drops interior and repeated points, CCW, signed distance", "[support_polygon]") {
  const std::vector<Vec2> pts{{1, 1}, {0, 0}, {0.5, 0.5}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0}};
  SupportPolygon s;
  s.build(pts);
  REQUIRE(s.shape() == SupportPolygon::Shape::Polygon);
  REQUIRE(s.vertices().size() == 4);
  CHECK(s.area() == Approx(1.0));  // positive area = counter-clockwise
  CHECK(s.centre().isApprox(Vec2(0.5, 0.5)));
  CHECK(s.signedDistance({0.5, 0.5}) == Approx(0.5));
  CHECK(s.signedDistance({0.25, 0.5}) == Approx(0.25));
  CHECK(s.signedDistance({1.0, 0.5}) == Approx(0.0).margin(1e-15));
  CHECK(s.signedDistance({2.0, 0.5}) == Approx(-1.0));
  CHECK(s.signedDistance({2.0, 2.0}) == Approx(-std::sqrt(2.0)));
  CHECK(s.contains({0.99, 0.01}));
  CHECK_FALSE(s.contains({1.01, 0.5}));
  CHECK(s.extent({1, 0}) == Approx(1.0));
  CHECK(s.extent({1, 1}) == Approx(std::sqrt(2.0)));
}

TEST_CASE("triangle: inradius at the incentre, corner distance outside", "[support_polygon]") {
  SupportPolygon s;
  const std::vector<Vec2> pts{{0, 0}, {4, 0}, {0, 3}};
  s.build(pts);
  REQUIRE(s.vertices().size() == 3);
  CHECK(s.area() == Approx(6.0));
  // 3-4-5 triangle: inradius = area / semi-perimeter = 6 / 6 = 1, incentre (1, 1).
  CHECK(s.signedDistance({1, 1}) == Approx(1.0));
  CHECK(s.signedDistance({-1, -1}) == Approx(-std::sqrt(2.0)));
  // Beyond the hypotenuse 3x + 4y = 12 by 1: along its normal (3/5, 4/5) from the point (2.4, 1.2).
  CHECK(s.signedDistance({2.4 + 0.6, 1.2 + 0.8}) == Approx(-1.0));
}

TEST_CASE("collinear points make a segment: inside along it, a strip of tolerance across", "[support_polygon]") {
  SupportPolygon s;
  const std::vector<Vec2> pts{{0.5, 0}, {2, 0}, {0, 0}, {1, 0}, {2, 0}};
  s.build(pts, {0.02});
  REQUIRE(s.shape() == SupportPolygon::Shape::Segment);
  REQUIRE(s.vertices().size() == 2);
  CHECK(s.area() == 0.0);
  CHECK(s.signedDistance({0.5, 0.0}) == Approx(0.5));   // nearer end, not capped by the tolerance
  CHECK(s.signedDistance({1.5, 0.01}) == Approx(0.5));  // within the strip
  CHECK(s.signedDistance({1.0, 0.05}) == Approx(-0.03));
  CHECK(s.signedDistance({-0.1, 0.0}) == Approx(-0.1));
  CHECK(s.signedDistance({-0.3, 0.06}) == Approx(-std::hypot(0.3, 0.04)));
  // A slanted segment behaves the same in its own axes.
  const std::vector<Vec2> diag{{0, 0}, {1, 1}, {0.3, 0.3}};
  s.build(diag, {0.02});
  REQUIRE(s.shape() == SupportPolygon::Shape::Segment);
  CHECK(s.signedDistance({0.5, 0.5}) == Approx(std::sqrt(0.5)));
  CHECK(s.signedDistance({0.5 - 0.1, 0.5 + 0.1}) == Approx(0.02 - std::sqrt(0.02)));
}

TEST_CASE("single point and empty support", "[support_polygon]") {
  SupportPolygon s;
  const std::vector<Vec2> pts{{1, 1}, {1, 1}, {1, 1}};
  s.build(pts, {0.02});
  REQUIRE(s.shape() == SupportPolygon::Shape::Point);
  CHECK(s.signedDistance({1, 1.01}) == Approx(0.01));
  CHECK(s.signedDistance({1, 1.05}) == Approx(-0.03));
  s.build({});
  CHECK(s.empty());
  CHECK(s.signedDistance({0, 0}) == -std::numeric_limits<double>::infinity());
  CHECK_FALSE(s.contains({0, 0}));
}

TEST_CASE("S_s keeps the central fraction along the facing direction and stays inside S", "[support_polygon]") {
  SupportPolygon s, ss;
  // Two feet side by side: x (front-back) in [0, 0.3], z in [-0.15, 0.15].
  const std::vector<Vec2> feet{{0, -0.15}, {0.3, -0.15}, {0.3, 0.15}, {0, 0.15}};
  s.build(feet);
  ss.buildShrunk(s, {1, 0}, 0.5);
  REQUIRE(ss.shape() == SupportPolygon::Shape::Polygon);
  CHECK(ss.extent({1, 0}) == Approx(0.15));
  CHECK(ss.extent({0, 1}) == Approx(0.3));
  CHECK(ss.area() == Approx(0.045));
  CHECK(ss.centre().isApprox(s.centre()));
  CHECK(ss.contains({0.15, 0.1}));
  CHECK_FALSE(ss.contains({0.06, 0.0}));  // inside S, cut off at the heel
  CHECK(s.contains({0.06, 0.0}));
  // Facing sideways shortens the other axis; factor 1 keeps S.
  ss.buildShrunk(s, {0, -2}, 0.5);
  CHECK(ss.extent({0, 1}) == Approx(0.15));
  CHECK(ss.extent({1, 0}) == Approx(0.3));
  ss.buildShrunk(s, {1, 0}, 1.0);
  CHECK(ss.area() == Approx(s.area()));

  // A triangle, facing diagonally: scaling about the centre would leave S; the cut does not.
  const std::vector<Vec2> tri{{0, 0}, {2, 0}, {0, 1}};
  s.build(tri);
  for (const Vec2& f : {Vec2(1, 0), Vec2(1, 1), Vec2(-0.3, 1)}) {
    ss.buildShrunk(s, f, 0.5);
    CHECK(ss.extent(f) == Approx(0.5 * s.extent(f)));
    for (const Vec2& v : ss.vertices()) CHECK(s.signedDistance(v) >= -1e-12);
  }

  // Segment along the facing direction (planar character): shortened; point: unchanged.
  const std::vector<Vec2> seg{{-0.05, 0}, {0.25, 0}};
  s.build(seg);
  ss.buildShrunk(s, {1, 0}, 0.5);
  REQUIRE(ss.shape() == SupportPolygon::Shape::Segment);
  CHECK(ss.vertices()[0].x() == Approx(0.025));
  CHECK(ss.vertices()[1].x() == Approx(0.175));
  const std::vector<Vec2> one{{0.1, 0.2}};
  s.build(one);
  ss.buildShrunk(s, {1, 0}, 0.5);
  REQUIRE(ss.shape() == SupportPolygon::Shape::Point);
  CHECK(ss.vertices()[0].isApprox(Vec2(0.1, 0.2)));
}

TEST_CASE("random point sets: hull contains every point, signed distance matches brute force", "[support_polygon]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  SupportPolygon s;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> pts(3 + trial);
    for (Vec2& p : pts) p = Vec2(u(rng), u(rng));
    s.build(pts);
    REQUIRE(s.shape() == SupportPolygon::Shape::Polygon);
    for (const Vec2& p : pts) CHECK(s.signedDistance(p) >= -1e-12);
    for (const Vec2& v : s.vertices()) CHECK(std::find(pts.begin(), pts.end(), v) != pts.end());
    for (int k = 0; k < 5; ++k) {
      const Vec2 g(2 * u(rng), 2 * u(rng));
      CHECK(s.signedDistance(g) == Approx(bruteSignedDistance(s.vertices(), g)).margin(1e-4));
    }
  }
}

TEST_CASE("rebuilding with as many points reuses the buffers", "[support_polygon]") {
  SupportPolygon s;
  std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.2, 0.3}, {0.4, 0.1}, {2, 0.5}, {-1, 0.5}};
  s.build(pts);
  const Vec2* data = s.vertices().data();
  for (Vec2& p : pts) p *= 1.5;
  s.build(pts);
  CHECK(s.vertices().data() == data);
}

TEST_CASE("the corners of turned feet: round-off on a vertical edge pops no corner", "[support_polygon]") {
  // Two soles side by side (0.2736 × 0.099 m, 0.18 m apart), turned by 0.7 rad and read back in
  // the heading frame: their heel and toe corners share an x only up to round-off. Sorted by that
  // noise, the toe corner at z = +0.1395 was popped as collinear between the toe points at
  // z = ±0.0405 (the hull lost a 0.0135 m² triangle).
  const Vec2 points[] = {{-0.054719999999999983931, -0.13950000000000001288},
                         {-0.054719999999999997808, -0.040499999999999987399},
                         {0.21887999999999999123, -0.13950000000000001288},
                         {0.21888000000000001899, -0.040499999999999994338},
                         {-0.054719999999999997808, 0.040499999999999994338},
                         {-0.054720000000000011686, 0.13950000000000001288},
                         {0.21887999999999996348, 0.04049999999999998046},
                         {0.21887999999999999123, 0.13949999999999998512}};
  SupportPolygon s;
  s.build(points);
  CHECK(s.vertices().size() == 4);
  CHECK(s.area() == Approx(0.2736 * 0.279));
  CHECK(s.contains(Vec2(0.2, 0.13)));
}
