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

// The whole of Fig. 15: sit, lean, rise, walk five steps to the top of the stairs, gather the
// feet, dive down the stairs, roll over the head onto the back (§4.3.2), come to rest, rise to a
// kneel, a crouch and a stance; a ball at the head from the front (a backward protective step,
// then the feet gathered), one from behind (a forward step that closes the stance), and one with
// excessive force (a fall). The robot then gets up again on its own; the paper's order ends at
// the fall.
TEST_CASE("the robot sequence runs its thirteen controllers in the paper's order", "[controllers][sequence]") {
  auto world = runScene("robot_sequence.yaml");
  INFO(describe(*world));
  const std::vector<std::string> got = order(*world);
  INFO("order: " << joined(got));
  const std::vector<std::string> expected{
      "balance",         "stand_to_sit",    "sit_to_crouch",           "crouch_to_stand", "balance",
      "walk",            "double_stance_to_crouch", "crouch_to_stand", "balance",         "plunge",
      "default",         "supine_to_kneel", "kneel_to_crouch",         "crouch_to_stand", "balance",
      "protective_step", "double_stance_to_crouch", "crouch_to_stand", "balance",         "protective_step",
      "crouch_to_stand", "balance",         "fall"};
  REQUIRE(got.size() >= expected.size());
  CHECK(std::vector<std::string>(got.begin(), got.begin() + static_cast<long>(expected.size())) == expected);
  // Each hand-over was earned: the controller before it reached its O, except where the user's
  // goal changed (balance and stand_to_sit hand over on `sit`, `lean`, `walk 5`, `dive`) and where
  // a ball broke the balance (balance fails its E, as the paper's does).
  for (const char* c : {"sit_to_crouch", "crouch_to_stand", "walk", "double_stance_to_crouch", "plunge",
                        "supine_to_kneel", "kneel_to_crouch", "protective_step", "fall"})
    CHECK(succeeded(*world, c) > 0.0);
  CHECK(firstLog(*world, "trace", "step 5 of 5") > 0.0);
  // The two protective steps: the first backward (the ball from the front), the second forward.
  const std::vector<Transition> all = transitions(*world);
  std::vector<double> steps;
  for (const Transition& t : all)
    if (t.to == "protective_step") steps.push_back(t.time);
  REQUIRE(steps.size() >= 2);
  CHECK(firstLog(*world, "trace", "landed: step -") > steps[0]);  // the ankle behind the other
  // The excessive ball is beyond the protective step's P: the fall follows the balance directly.
  for (size_t i = 1; i < all.size(); ++i)
    if (all[i].to == "fall" && all[i].time > steps[1]) {
      CHECK(all[i - 1].to == "default");
      CHECK(all[i].time - all[i - 1].time < 0.5);
      break;
    }
}
