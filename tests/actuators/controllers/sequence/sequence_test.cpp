// The robot sequence of §5.1 (Fig. 15), assets/scenes/robot_sequence.yaml: the supervisor's
// transitions must come in the paper's order. Hand-overs through the default controller that last
// less than 0.5 s (no specialist bids for a few control steps while contacts settle) are not
// counted; the one long default stint, after the dive, is.
#include "controller_scenario.hpp"
#include "stuntman/sensors.hpp"

#include <sstream>

using namespace stuntman;
using namespace stuntman::test;

namespace {

// The supervisor's transitions as the paper lists them: short default stints and repeats dropped.
std::vector<std::string> order(const World& world) {
  const std::vector<Transition> all = transitions(world);
  std::vector<std::string> out;
  for (size_t i = 0; i < all.size(); ++i) {
    const double until = i + 1 < all.size() ? all[i + 1].time : world.time();
    if (all[i].to == "default" && until - all[i].time < 0.5) continue;
    if (out.empty() && all[i].to == "default") continue;  // the start, before any contact
    if (!out.empty() && out.back() == all[i].to) continue;
    out.push_back(all[i].to);
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::ostringstream s;
  for (const auto& n : names) s << n << " ";
  return s.str();
}

}  // namespace

// The first half of Fig. 15 — sit, lean, rise, walk five steps to the top of the stairs, gather
// the feet, dive down the stairs, roll over the head onto the back (§4.3.2), come to rest (the
// supervisor checks supine-to-kneel's P: face up, v^f_y > 0.97, |ċ| < 0.005 m/s, hip on the
// ground) and rise to a kneel, which kneel-to-crouch takes over.
TEST_CASE("the robot sequence sits, walks, dives, rolls onto its back and kneels in the paper's order",
          "[controllers][sequence]") {
  auto world = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/robot_sequence.yaml", controllerRegistry());
  REQUIRE(world->runUntil(44.0) == StepStatus::Ok);
  INFO(describe(*world));
  const std::vector<std::string> got = order(*world);
  INFO("order: " << joined(got));
  const std::vector<std::string> expected{"balance", "stand_to_sit", "sit_to_crouch", "crouch_to_stand", "balance",
                                          "walk", "double_stance_to_crouch", "crouch_to_stand", "balance",
                                          "plunge", "default", "supine_to_kneel", "kneel_to_crouch"};
  REQUIRE(got.size() >= expected.size());
  CHECK(std::vector<std::string>(got.begin(), got.begin() + static_cast<long>(expected.size())) == expected);
  // Each hand-over was earned: the controller before it reached its O, except where the user's
  // goal changed (balance and stand_to_sit hand over on `sit`, `lean`, `walk 5`, `dive`).
  for (const char* c : {"sit_to_crouch", "crouch_to_stand", "walk", "double_stance_to_crouch", "plunge", "supine_to_kneel"})
    CHECK(succeeded(*world, c) > 0.0);
  CHECK(firstLog(*world, "trace", "step 5 of 5") > 0.0);
  // The dive went down the stairs: the robot lies on the floor beyond them (x > 2.8 m, y = -0.85).
  const System& robot = *world->findSystem("robot");
  SensorState sensors(SensorConfig::fromModel(*robot.model()));
  sensors.update(*world, robot, world->time());
  CHECK(sensors.sensors().com.x() > 2.8);
  CHECK(sensors.sensors().com.y() < -0.2);
}
