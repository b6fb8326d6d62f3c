// The skeleton's Fig. 1 sequence (assets/scenes/skeleton_sequence.yaml), three times: balance;
// pushed backwards, the balance fails its E (the one failure allowed per push: the push); then
// fall, default, roll-over, default, prone-to-crouch, crouch-to-stand and balance, each reaching
// its O, in this order, with no other failure, no restart and nothing else in between. Pushed
// from the side and from behind it lands face down and rises without the roll. Every transition is counted (no stint is dropped). (At rest after the
// roll: the roll-over test; here prone-to-crouch takes the body as soon as its COM is still.)
#include "controller_scenario.hpp"

#include <algorithm>
#include <sstream>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("skeleton sequence: pushed backwards, sideways and from behind, it falls, rises and balances each time",
          "[controllers][skeleton_sequence]") {
  auto world = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_sequence.yaml", controllerRegistry());
  const System& s = *world->systems()[0];
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO(describe(*world));
  std::ostringstream order;
  for (const Transition& t : transitions(*world)) order << t.to << " ";
  const std::string rise = "prone_to_crouch crouch_to_stand balance ";
  CHECK(order.str() == "default balance default skeleton_fall default roll_over default " + rise +  // backwards
                           "default skeleton_fall default " + rise +                                 // the side
                           "default skeleton_fall default " + rise);                                 // behind
  // The hand-overs and why: each push ends the balance (its E) within a control step of it; every
  // other stint ends by its O.
  const std::vector<Transition> all = transitions(*world);
  REQUIRE(all.size() == 22);
  const double pushes[] = {1.0, 23.0, 48.0};
  int p = 0;
  for (size_t i = 1; i < all.size(); ++i) {
    INFO("transition " << i << ": " << all[i].reason);
    if (all[i].reason.find("balance failed") != std::string::npos) {
      CHECK(all[i].reason.find("balance failed (E: com.speed < 0.3") != std::string::npos);
      REQUIRE(p < 3);
      CHECK(all[i].time == Approx(pushes[p++] + 0.005).margin(0.01));
    } else {
      CHECK(all[i].reason.find("failed") == std::string::npos);
    }
  }
  CHECK(p == 3);
  // Standing at the end: the pelvis up and upright.
  CHECK(s.bodies[0].p.y() > 0.85);
  CHECK((s.bodies[0].R * Vec3::UnitY()).y() > 0.95);
}
