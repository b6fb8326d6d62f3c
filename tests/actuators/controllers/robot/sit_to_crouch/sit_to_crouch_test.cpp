// Sit-to-crouch (§4.2.3) in its sequence (§5.1), assets/scenes/robot_sit_to_crouch.yaml: from the
// seat stand_to_sit leaves the robot on, `lean` makes sit_to_crouch win the bid; it succeeds —
// projection(c) ∈ S_s, upright, off the seat, still enough — within its 4 s, and crouch_to_stand
// takes over and hands the robot to the balance controller standing.
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("sit_to_crouch leans the seated robot into a crouch that crouch_to_stand raises", "[controllers][sit_to_crouch]") {
  auto world = runScene("robot_sit_to_crouch.yaml");
  INFO(describe(*world));
  // The transitions after the first balance: sit, lean, rise, balance — in that order, no other.
  std::vector<std::string> order;
  for (const Transition& t : transitions(*world))
    if (t.to != "default" && (order.empty() || order.back() != t.to)) order.push_back(t.to);
  const std::vector<std::string> expected{"balance", "stand_to_sit", "sit_to_crouch", "crouch_to_stand", "balance"};
  CHECK(order == expected);
  const double start = activated(*world, "sit_to_crouch");
  REQUIRE(start >= 0.0);
  const double done = firstLog(*world, "transition", "sit_to_crouch succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 4.0);
  // crouch_to_stand reaches its own post-conditions from that crouch, and balance holds the robot.
  const double risen = firstLog(*world, "transition", "crouch_to_stand succeeded (O:");
  CHECK(risen > done);
  bool balanced = false;
  for (const LogEntry& e : world->logEntries())
    balanced = balanced || (e.time > risen && e.category == "status" && e.text.find("balance reached its post-conditions") != std::string::npos);
  CHECK(balanced);
}

// The hand-over sit_to_crouch -> crouch_to_stand (issue: crouch_to_stand failed its E com.in_support
// 5 ms after taking over, in the robot sequence at world seeds 2 and 4, and here at seed 1): for
// world seeds 1-10 crouch_to_stand takes over sit_to_crouch's crouch, succeeds, and balance follows.
namespace {
void checkHandOver(const std::string& scene, uint64_t seed, double duration) {
  SceneOptions options;
  options.overrideSeed = true;
  options.seed = seed;
  options.overrideDuration = true;
  options.duration = duration;
  auto world = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/" + scene, controllerRegistry(), options);
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO(scene << " seed " << seed << "\n" << describe(*world));
  const double done = firstLog(*world, "transition", "sit_to_crouch -> crouch_to_stand: sit_to_crouch succeeded");
  REQUIRE(done > 0.0);
  CHECK(firstLog(*world, "transition", "crouch_to_stand failed") < 0.0);
  const double risen = firstLog(*world, "transition", "crouch_to_stand -> balance: crouch_to_stand succeeded");
  CHECK(risen > done);
}
}  // namespace

TEST_CASE("sit_to_crouch hands a settled crouch to crouch_to_stand at world seeds 1-10", "[controllers][sit_to_crouch]") {
  for (uint64_t seed = 1; seed <= 10; ++seed) checkHandOver("robot_sit_to_crouch.yaml", seed, 9.0);
}
