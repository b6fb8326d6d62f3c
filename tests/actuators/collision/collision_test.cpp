// The collision actuator: contact normals and momentum, a chain folding onto itself, a chain
// falling on a second body, and collisions across two simulators (layered).
#include "../contact/scene_helpers.hpp"
#include "signed_distance.hpp"

#include <algorithm>
#include <cmath>

using namespace stuntman;
using namespace stuntman::test;

namespace {

constexpr double kRadius = 0.04;  // the chain's capsules

// The axis segment of link i's capsule (world), from chain.yaml: y in [-0.34, -0.04].
std::pair<Vec3, Vec3> axis(const System& chain, int i) {
  const BodyState& b = chain.bodies[static_cast<size_t>(i)];
  return {b.toWorld(Vec3(0, -0.04, 0)), b.toWorld(Vec3(0, -0.34, 0))};
}

// Distance between segments [p0, p1] and [q0, q1], by dense sampling of one and the exact point
// distance to the other (independent of FCL; 1 mm resolution is ample here).
double segmentDistance(const std::pair<Vec3, Vec3>& a, const std::pair<Vec3, Vec3>& b) {
  double best = 1e9;
  const Vec3 e = b.second - b.first;
  for (int k = 0; k <= 300; ++k) {
    const Vec3 p = a.first + (a.second - a.first) * (k / 300.0);
    const double t = std::clamp((p - b.first).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (b.first + t * e)).norm());
  }
  return best;
}

// Smallest surface distance between non-adjacent links during `seconds`.
double foldChain(bool collide, double seconds) {
  // An accordion (links alternately down and up-right) in zero gravity, squeezed from both ends.
  auto w = sceneWorld(std::string(
      "world: {duration: 2, gravity: [0, 0, 0]}\n"
      "systems:\n"
      "  - {name: chain, type: articulated, model: ../../tests/actuators/collision/chain.yaml, position: [0, 1, 0],\n"
      "     pose: {j1: 2.6, j2: -2.6, j3: 2.6}}\n"
      "simulators:\n"
      "  - {name: sim, type: featherstone, systems: [chain]}\n"
      "actuators:\n"
      "  - {name: push, type: push}\n") +
      (collide ? "  - {name: collision, type: collision, systems: [chain]}\n" : ""));
  const System& chain = *w->findSystem("chain");
  w->execute("push link0 12 0 0 0.25");
  w->execute("push link3 -12 0 0 0.25");
  double closest = 1e9;
  while (w->time() < seconds) {
    w->step();
    for (auto [i, j] : {std::pair{0, 2}, std::pair{1, 3}, std::pair{0, 3}})
      closest = std::min(closest, segmentDistance(axis(chain, i), axis(chain, j)) - 2 * kRadius);
  }
  return closest;
}

}  // namespace

TEST_CASE("two overlapping balls are pushed apart with equal and opposite forces", "[collision][scene]") {
  auto w = sceneWorld(
      "world: {duration: 1, gravity: [0, 0, 0]}\n"
      "systems:\n"
      "  - {name: a, type: articulated, model: ../models/ball.yaml, position: [0, 1, 0]}\n"
      "  - {name: b, type: articulated, model: ../models/ball.yaml, position: [0.195, 1.01, 0]}\n"
      "simulators:\n"
      "  - {name: sim, type: featherstone, systems: [a, b]}\n"
      "actuators:\n"
      "  - {name: collision, type: collision, systems: [a, b]}\n");
  System& a = *w->findSystem("a");
  System& b = *w->findSystem("b");
  w->runUntil(0.2);
  // Apart along the line of centres, momentum still zero.
  const Vec3 line = Vec3(0.195, 0.01, 0).normalized();
  CHECK(comVelocity(b).dot(line) > 0.01);
  CHECK(comVelocity(a).dot(line) < -0.01);
  CHECK((linearMomentum(a) + linearMomentum(b)).norm() < 1e-9);
  CHECK((comPosition(b) - comPosition(a)).norm() > 0.2);
}

TEST_CASE("a folding chain's links do not pass through each other", "[collision][scene]") {
  const double with = foldChain(true, 1.0);
  const double without = foldChain(false, 1.0);
  INFO("closest approach of non-adjacent capsules: " << with << " m with collisions, " << without << " m without");
  CHECK(with > -0.01);     // at most 1 cm of penetration
  CHECK(without < -0.04);  // the same squeeze without the actuator drives them through
}

TEST_CASE("a chain falling on a box prop rests on it", "[collision][scene]") {
  auto run = [](bool collide) {
    auto w = sceneWorld(std::string(
        "world: {duration: 3}\n"
        "systems:\n"
        "  - {name: crate, type: articulated, model: ../models/box.yaml, position: [0, 0.1498, 0]}\n"
        "  - {name: chain, type: articulated, model: ../../tests/actuators/collision/chain.yaml,\n"
        "     position: [-0.76, 0.45, 0.05], rotation: [0, 0, 1.5707963267948966]}\n"
        "geometries:\n"
        "  - {name: floor, type: plane}\n"
        "simulators:\n"
        "  - {name: sim, type: featherstone, systems: [crate, chain]}\n"
        "actuators:\n"
        "  - {name: contact, type: ground_contact}\n") +
        (collide ? "  - {name: collision, type: collision}\n" : ""));
    const System& chain = *w->findSystem("chain");
    const System& crate = *w->findSystem("crate");
    double deepest = 0;
    while (w->time() < 2.0) {
      w->step();
      // The crate's box in its body frame; the capsules' axes sampled against it.
      geometry::PrismFrame f;
      f.origin = crate.bodies[0].p;
      f.u = crate.bodies[0].R.col(0), f.up = crate.bodies[0].R.col(1), f.w = crate.bodies[0].R.col(2);
      for (int i = 0; i < 4; ++i) {
        const auto [p, q] = axis(chain, i);
        for (int k = 0; k <= 40; ++k) {
          const double d = geometry::boxSample(f, Vec3(0.2, 0.15, 0.15), p + (q - p) * (k / 40.0)).distance - kRadius;
          deepest = std::min(deepest, d);
        }
      }
    }
    return std::pair{deepest, comPosition(chain).y()};
  };
  const auto [deepest, height] = run(true);
  INFO("deepest capsule penetration into the crate " << deepest << " m, chain COM height " << height << " m");
  CHECK(deepest > -0.01);
  CHECK(height > 0.2);  // draped over the 0.3 m crate, not on the floor
  const auto [deepestWithout, heightWithout] = run(false);
  CHECK(deepestWithout < -0.05);
  CHECK(heightWithout < 0.1);
}
