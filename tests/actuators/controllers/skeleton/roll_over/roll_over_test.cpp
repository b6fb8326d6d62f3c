// Roll-over (§4.2.5): the skeleton lying on its back, still, from starts across P (the scene's pose
// and joints perturbed by ±0.2 rad, friction 0.4, 0.6, 1.0): roll_over bids once the COM is still,
// turns the body face down and reaches O (v^f_y < −0.5, |ċ| < 0.1 m/s) within E, with no failure
// or restart; at the end it lies "extended and fairly straight; i.e., no crossing of legs or arms":
// each hand and each foot on its own side of the pelvis. 3 s after O, the body is at rest.
#include "controller_scenario.hpp"

#include "stuntman/world.hpp"

#include <cstdio>
#include <random>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("roll-over from supine starts across P, at three frictions", "[controllers][roll_over]") {
  const int k = GENERATE(range(0, 6));
  const double friction = k % 3 == 0 ? 0.4 : k % 3 == 1 ? 0.6 : 1.0;
  std::mt19937 rng(static_cast<unsigned>(100 + k));
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  char pose[400];
  std::snprintf(pose, sizeof pose,
                "    rotation: [0, 0, 1.5708]    # face up, head towards -x\n"
                "    pose: {shoulder_l.flex: %.3f, shoulder_r.flex: %.3f, shoulder_l.abd: %.3f, shoulder_r.abd: %.3f, "
                "hip_l.flex: %.3f, hip_r.flex: %.3f, knee_l.flex: %.3f, knee_r.flex: %.3f, waist.flex: %.3f}\n",
                u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), std::abs(u(rng)), std::abs(u(rng)), u(rng));
  std::string scene = sceneText("skeleton_roll_over.yaml");
  replaceOnce(scene, "    rotation: [0, 0, 1.5708]    # face up, head towards -x\n", pose);
  replaceOnce(scene, "friction: 0.6", "friction: " + std::to_string(friction));
  auto world = loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_roll_over.yaml", controllerRegistry());
  // Until the roll succeeds, then 3 s on: at rest under the default (issue 16 §1, after the roll's
  // limbs), every contact point slower than 2 cm/s and none deeper than 1 cm over 0.5 s.
  const double end = world->settings().duration;
  while (succeeded(*world, "roll_over") < 0 && world->time() < end)
    REQUIRE(world->runUntil(world->time() + 0.1) == StepStatus::Ok);
  INFO("friction " << friction << ", start " << k << "\n" << describe(*world));
  const double start = activated(*world, "roll_over");
  REQUIRE(start >= 0);
  const double done = succeeded(*world, "roll_over");
  REQUIRE(done > start);
  const System& s = *world->systems()[0];
  const ModelDescription& m = *s.model();
  REQUIRE(done + 3.5 < end);
  REQUIRE(world->runUntil(done + 3.0) == StepStatus::Ok);
  ContactPointExtremes rest;
  while (world->time() < done + 3.5) {
    REQUIRE(world->step() == StepStatus::Ok);
    rest.sample(*world);
  }
  CHECK(rest.fastest < 0.02);
  CHECK(rest.lowest > -0.01);
  REQUIRE(world->runUntil(end) == StepStatus::Ok);
  CHECK(firstLog(*world, "transition", "roll_over failed") < 0);
  // One activity: no restart after the success.
  int activations = 0;
  for (const Transition& t : transitions(*world)) activations += t.to == "roll_over";
  CHECK(activations == 1);
  // Face down, and no limb crossed: left hand and foot on the left of the pelvis, right on the right.
  const BodyState& pelvis = s.bodies[static_cast<size_t>(m.bodyIndex("pelvis"))];
  CHECK((pelvis.R * Vec3::UnitX()).y() < -0.5);
  auto side = [&](const char* body) {
    return (pelvis.R.transpose() * (s.bodies[static_cast<size_t>(m.bodyIndex(body))].p - pelvis.p)).z();
  };
  CHECK(side("hand_l") < 0);
  CHECK(side("foot_l") < 0);
  CHECK(side("hand_r") > 0);
  CHECK(side("foot_r") > 0);
}
