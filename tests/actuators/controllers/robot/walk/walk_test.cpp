// Walk (§4.2.12): the balancing robot is told `walk N` at 1 s; the voluntary walk controller wins
// the bid (goal boost), takes exactly N slow, statically balanced steps forward and reaches O in
// double stance (still, COM in S, both feet down). After `walk 4` the other controllers gather the
// feet and stand the robot up again (§5.1: double-stance-to-crouch, crouch-to-stand, balance).
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

namespace {

std::string sceneWithGoal(const std::string& goal) {
  std::string s = sceneText("robot_walk.yaml");
  return replaceOnce(s, "do: \"walk 4\"", "do: \"" + goal + "\"");
}

// Checks a walk of `n` steps and returns the time O was reached.
double checkWalk(const World& world, int n) {
  const double start = activated(world, "walk");
  REQUIRE(start == Approx(1.0).margin(0.01));
  // Exactly n steps, in order, each forward.
  double last = start;
  for (int k = 1; k <= n; ++k) {
    const std::string step = "step " + std::to_string(k) + " of " + std::to_string(n) + ": +0.";
    const double t = firstLog(world, "trace", step);
    INFO(step);
    REQUIRE(t > last);
    last = t;
  }
  CHECK(firstLog(world, "trace", "step " + std::to_string(n + 1) + " of") < 0);
  const double done = succeeded(world, "walk");
  REQUIRE(done > last);
  CHECK(firstLog(world, "transition", "walk failed") < 0);
  return done;
}

}  // namespace

TEST_CASE("walk takes N statically balanced steps and ends in double stance", "[controllers][walk]") {
  const int n = GENERATE(1, 3);
  auto world = loadSceneText(sceneWithGoal("walk " + std::to_string(n)), STUNTMAN_SOURCE_DIR "/assets/scenes/robot_walk.yaml",
                             controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO("walk " << n << "\n" << describe(*world));
  checkWalk(*world, n);
}

TEST_CASE("after walk 4 the robot gathers its feet and stands", "[controllers][walk]") {
  auto world = runScene("robot_walk.yaml");
  INFO(describe(*world));
  const double done = checkWalk(*world, 4);
  CHECK(activated(*world, "double_stance_to_crouch") == Approx(done));
  CHECK(succeeded(*world, "double_stance_to_crouch") > done);
  CHECK(transitions(*world).back().to == "balance");
}
