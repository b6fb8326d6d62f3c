// Supine-to-kneel (§4.2.4, 2D): lying still on its back, the robot is taken up to a kneel — v^u_y > 0.7,
// hip off the ground, kneeling posture within 0.8 rad, knees down, still — within the 12 s of its E;
// the kneel is one kneel_to_crouch accepts, and it takes over (§5.1). The robot rocks up (see
// assets/controllers/robot/supine_to_kneel.yaml) and kneels ≈ 2.4 s after the controller starts.
#include "controller_scenario.hpp"

#include "stuntman/world.hpp"

using namespace stuntman;
using namespace stuntman::test;

namespace {

constexpr const char* kScene = STUNTMAN_SOURCE_DIR "/assets/scenes/robot_supine_to_kneel.yaml";

// The scene with another ground friction and, if `relaxed`, the default controller's relaxed lying
// pose (assets/controllers/default.yaml: knees 0.3, thighs −0.3, elbows 0.4) as the start, the
// state a dive-and-roll leaves the robot in.
std::string sceneWith(double friction, bool relaxed) {
  std::string s = sceneText("robot_supine_to_kneel.yaml");
  replaceOnce(s, "friction: 0.6,", "friction: " + std::to_string(friction) + ",");
  if (relaxed) {
    // A pose line after the rotation's (which ends in a comment).
    const size_t line = s.find("    rotation: [0, 0, 1.5708]");
    REQUIRE(line != std::string::npos);
    s.insert(s.find('\n', line) + 1,
             "    pose: {knee_l.flex: 0.3, knee_r.flex: 0.3, hip_l.flex: -0.3, hip_r.flex: -0.3,"
             " elbow_l.flex: 0.4, elbow_r.flex: 0.4}\n");
  }
  return s;
}

}  // namespace

TEST_CASE("supine_to_kneel brings the robot from lying on its back to a kneel", "[controllers][supine_to_kneel]") {
  auto world = runScene("robot_supine_to_kneel.yaml");
  INFO(describe(*world));
  const double start = activated(*world, "supine_to_kneel");
  REQUIRE(start >= 0.0);
  const double done = firstLog(*world, "transition", "supine_to_kneel succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 12.0);
  // The kneel is one kneel_to_crouch accepts: it wins the next bid.
  CHECK(firstLog(*world, "transition", "supine_to_kneel -> kneel_to_crouch") == done);
}

TEST_CASE("supine_to_kneel rocks up at ground friction 0.6 to 1.0 from a straight or a relaxed start",
          "[controllers][supine_to_kneel]") {
  const double friction = GENERATE(0.6, 0.8, 1.0);
  const bool relaxed = GENERATE(false, true);
  SceneOptions options;
  options.overrideDuration = true;
  options.duration = 5.0;
  auto world = loadSceneText(sceneWith(friction, relaxed), kScene, controllerRegistry(), options);
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO("friction " << friction << (relaxed ? ", relaxed lying pose" : ", lying straight") << "\n"
                    << describe(*world));
  const double start = activated(*world, "supine_to_kneel");
  REQUIRE(start >= 0.0);
  // On the first rock, without a failed attempt.
  const double done = firstLog(*world, "transition", "supine_to_kneel succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 4.0);
  CHECK(firstLog(*world, "transition", "supine_to_kneel failed") < 0);
  CHECK(firstLog(*world, "transition", "supine_to_kneel -> kneel_to_crouch") == done);
}
