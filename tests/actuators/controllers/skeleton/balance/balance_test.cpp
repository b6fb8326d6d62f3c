// Balance on the skeleton (§4.2.1): the ankle strategy holds pushes at the pelvis from every
// direction, and the hip strategy (assets/controllers/skeleton/balance.yaml) holds a push from the
// front that the ankles alone cannot: without it the COM leaves the support over the heels.
#include "controller_scenario.hpp"

#include "stuntman/sensors.hpp"
#include "stuntman/world.hpp"

#include <cmath>
#include <cstdio>

using namespace stuntman;
using namespace stuntman::test;

namespace {

constexpr const char* kPushes =
    "  - {at: 1.0, do: \"push pelvis -4500 0 0 0.005\"}   # from the front: backward, 22.5 N*s\n"
    "  - {at: 4.0, do: \"push pelvis 4000 0 0 0.005\"}    # from behind, 20 N*s\n"
    "  - {at: 7.0, do: \"push pelvis 0 0 3000 0.005\"}    # from the left, 15 N*s\n"
    "  - {at: 10.0, do: \"push pelvis 0 0 -3000 0.005\"}  # from the right\n";

// skeleton_balance.yaml with one push of `impulse` N*s at 1 s toward `angle` (rad, from +x toward
// +z), run for 4 s.
std::unique_ptr<World> pushed(double angle, double impulse, const std::string& balanceParams = "{}") {
  std::string scene = sceneText("skeleton_balance.yaml");
  char push[120];
  std::snprintf(push, sizeof push, "  - {at: 1.0, do: \"push pelvis %.1f 0 %.1f 0.005\"}\n",
                impulse / 0.005 * std::cos(angle), impulse / 0.005 * std::sin(angle));
  replaceOnce(scene, kPushes, push);
  replaceOnce(scene, "duration: 13", "duration: 4");
  replaceOnce(scene, "conditions: ../controllers/skeleton/balance.yaml, params: {}",
              "conditions: ../controllers/skeleton/balance.yaml, params: " + balanceParams);
  auto world = loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_balance.yaml", controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  return world;
}

// |ċ| of the skeleton over the last control step, m/s.
double comSpeed(World& world) {
  const System& s = *world.systems()[0];
  const Vec3 before = centreOfMass(*s.model(), s.bodies);
  const double t = world.time();
  REQUIRE(world.runUntil(t + 0.005) == StepStatus::Ok);
  return (centreOfMass(*s.model(), s.bodies) - before).norm() / (world.time() - t);
}

}  // namespace

TEST_CASE("skeleton balance holds 15 N*s from 8 directions and settles again", "[controllers][balance]") {
  const int k = GENERATE(range(0, 8));
  auto world = pushed(k * 3.14159265358979323846 / 4.0, 15.0);
  INFO("push toward " << k * 45 << " degrees\n" << describe(*world));
  CHECK(activated(*world, "balance") >= 0);
  CHECK(firstLog(*world, "transition", "balance failed") < 0);
  CHECK(comSpeed(*world) < 0.05);  // O's |ċ| < 0.05 m/s again, 3 s after the push
}

TEST_CASE("skeleton balance: the hip strategy holds 22.5 N*s from the front, the ankles alone do not",
          "[controllers][balance]") {
  auto with = pushed(3.14159265358979323846, 22.5);
  INFO(describe(*with));
  CHECK(firstLog(*with, "transition", "balance failed") < 0);
  CHECK(comSpeed(*with) < 0.05);
  auto without = pushed(3.14159265358979323846, 22.5, "{hip_gain: 0}");
  INFO(describe(*without));
  CHECK(firstLog(*without, "transition", "balance failed (E: com.in_support") > 1.0);
}

TEST_CASE("the skeleton balance demo keeps its balance through all four pushes", "[controllers][balance]") {
  auto world = runScene("skeleton_balance.yaml");
  INFO(describe(*world));
  CHECK(firstLog(*world, "transition", "balance failed") < 0);
  CHECK(comSpeed(*world) < 0.05);
}
