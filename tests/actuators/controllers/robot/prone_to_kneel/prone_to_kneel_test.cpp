// Prone-to-kneel (§4.2.6, 2D, Fig. 9): lying still face down, the robot comes onto its knees
// (v^f_y > 0, v^u_y > 0, knees down, hip up, kneeling posture, still) within the 10 s of its E;
// the kneel is one kneel_to_crouch accepts, and it takes over (§5.1). The robot draws its knees
// under the hips, sits back onto its heels with the hands pushing (a child's pose) and raises the
// trunk (see assets/controllers/robot/prone_to_kneel.yaml).
#include "controller_scenario.hpp"

#include "stuntman/world.hpp"

using namespace stuntman;
using namespace stuntman::test;

namespace {

constexpr const char* kScene = STUNTMAN_SOURCE_DIR "/assets/scenes/robot_prone_to_kneel.yaml";

// The scene with another ground friction and, if `relaxed`, the default controller's relaxed lying
// pose (assets/controllers/default.yaml: knees 0.3, thighs −0.3, elbows 0.4) as the start, the
// state a fall leaves the robot in.
std::string sceneWith(double friction, bool relaxed) {
  std::string s = sceneText("robot_prone_to_kneel.yaml");
  replaceOnce(s, "friction: 0.6,", "friction: " + std::to_string(friction) + ",");
  if (relaxed)
    replaceOnce(s, "pose: {ankle_l.flex: -0.5, ankle_r.flex: -0.5}",
                "pose: {ankle_l.flex: -0.5, ankle_r.flex: -0.5, knee_l.flex: 0.3, knee_r.flex: 0.3,"
                " hip_l.flex: -0.3, hip_r.flex: -0.3, elbow_l.flex: 0.4, elbow_r.flex: 0.4}");
  return s;
}

}  // namespace

TEST_CASE("prone_to_kneel brings the robot from lying face down to a kneel", "[controllers][prone_to_kneel]") {
  auto world = runScene("robot_prone_to_kneel.yaml");
  INFO(describe(*world));
  const double start = activated(*world, "prone_to_kneel");
  REQUIRE(start >= 0.0);
  const double done = firstLog(*world, "transition", "prone_to_kneel succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 10.0);
  // The kneel is one kneel_to_crouch accepts: it wins the next bid.
  CHECK(firstLog(*world, "transition", "prone_to_kneel -> kneel_to_crouch") == done);
}

TEST_CASE("prone_to_kneel kneels at ground friction 0.4 to 1.0 from a straight or a relaxed start",
          "[controllers][prone_to_kneel]") {
  const double friction = GENERATE(0.4, 0.6, 1.0);
  const bool relaxed = GENERATE(false, true);
  SceneOptions options;
  options.overrideDuration = true;
  options.duration = 12.0;
  auto world = loadSceneText(sceneWith(friction, relaxed), kScene, controllerRegistry(), options);
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO("friction " << friction << (relaxed ? ", relaxed lying pose" : ", lying straight") << "\n"
                    << describe(*world));
  const double start = activated(*world, "prone_to_kneel");
  REQUIRE(start >= 0.0);
  // On the first attempt, within E's 10 s, and kneel_to_crouch takes over.
  const double done = firstLog(*world, "transition", "prone_to_kneel succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 10.0);
  CHECK(firstLog(*world, "transition", "prone_to_kneel failed") < 0);
  CHECK(firstLog(*world, "transition", "prone_to_kneel -> kneel_to_crouch") == done);
}
