// Protective step (§4.2.9): pushes of 30 to 90 N*s on the thorax or pelvis of the balancing robot
// at 1 s, forward and backward, are beyond the ankle strategy; the protective step wins the bid, steps in
// the direction of the push, stops the body, leans the trunk forward and reaches its
// post-conditions within its 6 s limit, without failing or the fall controller taking over on the
// way. The hand-over is the paper's (§5.1): after a backward step double-stance-to-crouch gathers
// the feet; a forward step closes its own stance (the trailing foot beside the leading one, a
// crouch with the legs together), so crouch-to-stand takes over directly.
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

namespace {

// assets/scenes/robot_protective_step.yaml with another push, run for 8 s instead of 6 (the forward
// step with its closing step takes ~5 s, and the next controller's start is checked).
std::string sceneWithPush(const std::string& push) {
  std::string s = sceneText("robot_protective_step.yaml");
  replaceOnce(s, "push thorax 250 0 0 0.2", push);
  return replaceOnce(s, "duration: 6,", "duration: 8,");
}

std::unique_ptr<World> runWithPush(const std::string& push) {
  auto world = loadSceneText(sceneWithPush(push), STUNTMAN_SOURCE_DIR "/assets/scenes/robot_protective_step.yaml",
                             controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  return world;
}

void checkStep(World& world, bool forward) {
  const double start = activated(world, "protective_step");
  REQUIRE(start > 1.0);
  CHECK(start < 1.5);
  const double done = succeeded(world, "protective_step");
  REQUIRE(done > start);
  CHECK(done - start < 6.0);
  // No failure and no fall on the way (what follows the success is the other controllers' business).
  const double failed = firstLog(world, "transition", "protective_step failed");
  CHECK((failed < 0 || failed > done));
  const double fall = activated(world, "fall");
  CHECK((fall < 0 || fall > done));
  // A real step in the direction of the push: the landing line reports its length.
  CHECK(firstLog(world, "trace", forward ? "landed: step 0." : "landed: step -0.") > start);
  // The next controller (§5.1): forward, crouch-to-stand (the step ends crouched, legs together);
  // backward, double-stance-to-crouch (the feet apart).
  std::string next;
  for (const Transition& t : transitions(world))
    if (t.from == "protective_step" && t.time >= done) {
      next = t.to;
      break;
    }
  CHECK(next == (forward ? "crouch_to_stand" : "double_stance_to_crouch"));
}

}  // namespace

TEST_CASE("protective_step recovers a forward push with a step", "[controllers][protective_step]") {
  auto world = runWithPush("push thorax 250 0 0 0.2");
  INFO(describe(*world));
  checkStep(*world, true);
}

TEST_CASE("protective_step recovers pushes forward and backward", "[controllers][protective_step]") {
  const auto push = GENERATE(as<std::string>{}, "push thorax 200 0 0 0.2", "push thorax 300 0 0 0.2",
                             "push thorax 400 0 0 0.2", "push pelvis 450 0 0 0.2", "push thorax -150 0 0 0.2",
                             "push thorax -250 0 0 0.2", "push thorax -400 0 0 0.2", "push pelvis -250 0 0 0.2",
                             "push pelvis -450 0 0 0.2");
  auto world = runWithPush(push);
  INFO(push << "\n" << describe(*world));
  checkStep(*world, push.find(" -") == std::string::npos);
}
