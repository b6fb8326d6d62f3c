// Fall (§4.2.2): the balancing robot is pushed at the pelvis, forward or backward, by 100 to
// 150 N*s within one control step — faster than the protective step's P (|ċ| < 1 m/s) allows. The
// balance controller fails, the fall controller (not the protective step) wins the bid, falls in
// the direction of the push with the arms toward the ground, the hands touch the ground before
// the head does, and O (|ċ| < 0.3 m/s or the head on the ground) is reached within its 3 s.
#include "controller_scenario.hpp"

#include "stuntman/world.hpp"

using namespace stuntman;
using namespace stuntman::test;

namespace {

std::string sceneWithPush(const std::string& push) {
  std::string s = sceneText("robot_fall.yaml");
  return replaceOnce(s, "push pelvis 24000 0 0 0.005", push);
}

}  // namespace

TEST_CASE("fall takes a large push forward or backward on the hands", "[controllers][fall]") {
  const auto push = GENERATE(as<std::string>{}, "push pelvis 24000 0 0 0.005", "push pelvis 20000 0 0 0.005",
                             "push pelvis 30000 0 0 0.005", "push pelvis -24000 0 0 0.005",
                             "push pelvis -20000 0 0 0.005", "push pelvis -30000 0 0 0.005");
  const bool forward = push.find(" -") == std::string::npos;
  auto world = loadSceneText(sceneWithPush(push), STUNTMAN_SOURCE_DIR "/assets/scenes/robot_fall.yaml", controllerRegistry());
  const FirstTouch touch = runWatchingTouches(*world, "forearm");
  INFO(push << "\n" << describe(*world));

  // The fall controller wins, the protective step never does.
  const double start = activated(*world, "fall");
  REQUIRE(start > 1.0);
  CHECK(start < 1.2);
  CHECK(activated(*world, "protective_step") < 0);
  CHECK(firstLog(*world, "trace", forward ? "falling forward" : "falling backward") == Approx(start));
  // O within the 3 s of E, without a failure on the way.
  const double done = succeeded(*world, "fall");
  REQUIRE(done > start);
  CHECK(done - start < 3.0);
  CHECK(firstLog(*world, "transition", "fall failed") < 0);
  // The hands take the impact: they touch the ground before the head (if the head touches at all).
  INFO("hands " << touch.hands << " s, head " << touch.head << " s");
  REQUIRE(touch.hands > start);
  CHECK((touch.head < 0 || touch.hands < touch.head));
}
