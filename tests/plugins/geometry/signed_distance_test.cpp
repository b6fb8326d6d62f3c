// Signed distances of the terrain geometries against hand-computed values, and their meshes
// against their distances (every vertex on the surface, every triangle facing out).
#include "signed_distance.hpp"

#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

using namespace stuntman;
using namespace stuntman::geometry;

namespace {

const Registry& registry() {
  static Registry r = [] {
    Registry reg;
    reg.loadFolders({STUNTMAN_PLUGIN_BUILD_DIR});
    return reg;
  }();
  return r;
}

// A world holding one geometry built from its scene entry.
std::unique_ptr<World> worldWith(const std::string& entry) {
  return loadSceneText("world: {duration: 1}\ngeometries:\n  - " + entry + "\n", "geometry.yaml", registry());
}

const Geometry& only(const World& w) { return *w.geometries().at(0); }

void checkSample(const Geometry& g, const Vec3& p, double distance, const Vec3& normal) {
  INFO("point (" << p.transpose() << ")");
  const SurfaceSample s = g.sample(p);
  CHECK(s.distance == Approx(distance).margin(1e-12));
  CHECK((s.normal - normal.normalized()).norm() < 1e-9);
  // The closest point is |distance| away along the normal.
  CHECK((s.point + s.distance * s.normal - p).norm() < 1e-9);
}

// Every mesh vertex lies on the surface, and each triangle's winding faces along the surface
// normal at its centroid (so the viewer culls and lights it right).
void checkMesh(const Geometry& g) {
  std::vector<Vec3> v;
  std::vector<int> idx;
  g.triangulate(v, idx);
  REQUIRE(!idx.empty());
  REQUIRE(idx.size() % 3 == 0);
  for (const Vec3& p : v) CHECK(std::abs(g.sample(p).distance) < 1e-9);
  for (size_t t = 0; t < idx.size(); t += 3) {
    const Vec3 &a = v[static_cast<size_t>(idx[t])], &b = v[static_cast<size_t>(idx[t + 1])],
               &c = v[static_cast<size_t>(idx[t + 2])];
    const Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    const Vec3 centroid = (a + b + c) / 3.0;
    // Probe just outside the triangle: it must be outside the solid.
    CHECK(g.sample(centroid + 1e-4 * n.normalized()).distance > 0.0);
  }
}

}  // namespace

TEST_CASE("plane: distance along its normal", "[geometry]") {
  auto w = worldWith("{name: floor, type: plane}");
  checkSample(only(*w), Vec3(1, 2, 3), 2.0, Vec3::UnitY());
  checkSample(only(*w), Vec3(1, -0.25, 3), -0.25, Vec3::UnitY());
  auto tilted = worldWith("{name: tilted, type: plane, point: [0, 1, 0], normal: [1, 1, 0]}");
  // (1, 2, 0) - (0, 1, 0) = (1, 1, 0), along the normal: sqrt(2).
  checkSample(only(*tilted), Vec3(1, 2, 0), std::sqrt(2.0), Vec3(1, 1, 0));
  checkMesh(only(*w));
}

TEST_CASE("box: faces, edges, corners and the inside", "[geometry]") {
  auto w = worldWith("{name: seat, type: box, center: [0, 0.2, 0], size: [0.4, 0.4, 0.4]}");
  const Geometry& g = only(*w);
  checkSample(g, Vec3(0, 0.5, 0), 0.1, Vec3::UnitY());                         // above the top
  checkSample(g, Vec3(0.3, 0.5, 0), std::sqrt(0.02), Vec3(1, 1, 0));           // off an edge
  checkSample(g, Vec3(0.3, 0.5, -0.3), std::sqrt(0.03), Vec3(1, 1, -1));       // off a corner
  checkSample(g, Vec3(0.15, 0.2, 0), -0.05, Vec3::UnitX());                    // inside, near +x
  checkSample(g, Vec3(0.0, 0.39, 0.1), -0.01, Vec3::UnitY());                  // just under the seat
  checkMesh(g);
  // Turned a quarter turn about y: its long local x lies along world -z.
  auto yawed = worldWith("{name: bench, type: box, center: [0, 0.2, 0], size: [1, 0.4, 0.2], yaw: 1.5707963267948966}");
  checkSample(only(*yawed), Vec3(0, 0.2, -0.6), 0.1, -Vec3::UnitZ());
  checkSample(only(*yawed), Vec3(0.2, 0.2, 0), 0.1, Vec3::UnitX());
  checkMesh(only(*yawed));
  Vec3 lo, hi;
  only(*yawed).bounds(lo, hi);
  CHECK((lo - Vec3(-0.1, 0, -0.5)).norm() < 1e-9);
  CHECK((hi - Vec3(0.1, 0.4, 0.5)).norm() < 1e-9);
}

TEST_CASE("stairs: treads, risers, the top, the sides and the inner corners", "[geometry]") {
  // Three steps of 0.2 m rise and 0.3 m run going up +x: treads at y = 0.2, 0.4, 0.6.
  auto w = worldWith("{name: stairs, type: stairs, rise: 0.2, run: 0.3, count: 3, width: 1}");
  const Geometry& g = only(*w);
  checkSample(g, Vec3(0.15, 0.25, 0), 0.05, Vec3::UnitY());           // above tread 1
  checkSample(g, Vec3(0.45, 0.5, 0), 0.1, Vec3::UnitY());             // above tread 2
  checkSample(g, Vec3(-0.1, 0.1, 0), 0.1, -Vec3::UnitX());            // in front of riser 1
  checkSample(g, Vec3(0.25, 0.3, 0), 0.05, -Vec3::UnitX());           // in front of riser 2
  checkSample(g, Vec3(1.0, 0.7, 0), std::sqrt(0.02), Vec3(1, 1, 0));  // past the top back edge
  checkSample(g, Vec3(0.15, 0.1, 0.7), 0.2, Vec3::UnitZ());           // beside the flight
  checkSample(g, Vec3(0.15, 0.3, 0.6), std::sqrt(0.02), Vec3(0, 1, 1));  // off a tread's side edge
  // Under tread 1, 1 mm from the plane of riser 2 and 10 mm below the tread: the nearest surface
  // is the tread (a union of per-step boxes would answer the shared face at 1 mm, normal +x).
  checkSample(g, Vec3(0.299, 0.19, 0), -0.01, Vec3::UnitY());
  // Inside step 2 just below the level of tread 1: the nearest surface point is the inner corner
  // (0.3, 0.2), 5 mm away up and back (a 3-4-5 triangle).
  checkSample(g, Vec3(0.303, 0.196, 0), -0.005, Vec3(-0.6, 0.8, 0));
  checkMesh(g);
  // Turned to climb along -z, from (1, 0, 2).
  auto turned = worldWith("{name: s, type: stairs, position: [1, 0, 2], direction: [0, 0, -1], rise: 0.2, run: 0.3, count: 3}");
  checkSample(only(*turned), Vec3(1, 0.3, 2 - 0.45), -0.1, Vec3::UnitY());
  checkSample(only(*turned), Vec3(1, 0.1, 2.1), 0.1, Vec3::UnitZ());
}

TEST_CASE("slope: inclined plane and finite ramp", "[geometry]") {
  const double angle = std::atan(0.5);  // rises 0.5 m per metre
  char angleText[32];
  std::snprintf(angleText, sizeof angleText, "%.17g", angle);
  auto plane = worldWith("{name: hill, type: slope, angle: " + std::string(angleText) + "}");
  // Above x = 2 the surface is at y = 1; 1 m vertically is cos(angle) along the normal.
  checkSample(only(*plane), Vec3(2, 2, 0), std::cos(angle), Vec3(-0.5, 1, 0));
  checkSample(only(*plane), Vec3(0, -1, 5), -std::cos(angle), Vec3(-0.5, 1, 0));
  auto ramp = worldWith("{name: ramp, type: slope, angle: " + std::string(angleText) + ", length: 2, width: 1}");
  checkSample(only(*ramp), Vec3(1, 1, 0), 0.5 * std::cos(angle), Vec3(-0.5, 1, 0));  // above the incline
  checkSample(only(*ramp), Vec3(3, 0.5, 0), 1.0, Vec3::UnitX());                       // behind its back face
  checkSample(only(*ramp), Vec3(1, -0.5, 0), 0.5, -Vec3::UnitY());                     // under it
  checkMesh(only(*ramp));
  checkMesh(only(*plane));
}

TEST_CASE("geometry parameters are checked", "[geometry]") {
  CHECK_THROWS_WITH(worldWith("{name: b, type: box, size: [0.4, 0, 0.4]}"), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(worldWith("{name: s, type: stairs, direction: [0, 1, 0]}"), Catch::Contains("no horizontal part"));
  CHECK_THROWS_WITH(worldWith("{name: p, type: plane, normal: [0, 0, 0]}"), Catch::Contains("must not be zero"));
}

TEST_CASE("polygon distance on a square, direct", "[geometry]") {
  const std::vector<Vec2> square = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  const PolygonSample s = polygonSample(square, Vec2(0.5, 0.9));
  CHECK(s.distance == Approx(-0.1));
  CHECK((s.normal - Vec2(0, 1)).norm() < 1e-12);
  const PolygonSample corner = polygonSample(square, Vec2(2, 2));
  CHECK(corner.distance == Approx(std::sqrt(2.0)));
  const PolygonSample edge = polygonSample(square, Vec2(1, 0.5));  // on the boundary
  CHECK(edge.distance == Approx(0.0).margin(1e-15));
  CHECK((edge.normal - Vec2(1, 0)).norm() < 1e-12);
}

// ground_contact skips a contact source while it provably cannot reach any surface: it relies on
// each distance changing no faster than the point moves (|d(x) - d(y)| <= |x - y|) and on the
// distance to a geometry's bounds, outside them, never exceeding the distance to the geometry.
TEST_CASE("distances are 1-Lipschitz and bounded below by the bounds", "[geometry]") {
  const char* entries[] = {
      "{name: floor, type: plane, point: [0, -0.85, 0], normal: [0.1, 1, 0.2]}",
      "{name: seat, type: box, center: [-0.3, 0.2, 0.1], size: [0.4, 0.3, 0.6], yaw: 0.4}",
      "{name: stairs, type: stairs, position: [2.8, -0.85, 0], direction: [-1, 0, 0.3], rise: 0.2, run: 0.25, "
      "count: 4}",
      "{name: ramp, type: slope, angle: 0.4, length: 2, width: 1}",
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-3.0, 3.0), step(-0.05, 0.05);
  for (const char* entry : entries) {
    INFO(entry);
    auto w = worldWith(entry);
    const Geometry& g = only(*w);
    Vec3 lo, hi;
    g.bounds(lo, hi);
    for (int k = 0; k < 2000; ++k) {
      const Vec3 x(coord(rng), coord(rng), coord(rng));
      // Near pairs (where corners and the inside/outside switch matter) and far ones.
      const Vec3 y = k % 2 ? Vec3(x + Vec3(step(rng), step(rng), step(rng))) : Vec3(coord(rng), coord(rng), coord(rng));
      const double dx = g.sample(x).distance, dy = g.sample(y).distance;
      CHECK(std::abs(dx - dy) <= (x - y).norm() + 1e-12);
      // Outside the bounds (where ground_contact uses them) the geometry is at least as far.
      const double toBounds = (x - x.cwiseMax(lo).cwiseMin(hi)).norm();
      if (toBounds > 0.0) CHECK(toBounds <= dx + 1e-12);
    }
  }
}
