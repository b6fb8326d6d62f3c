// The skeleton's Fig. 1 sequence as far as its controllers go (assets/scenes/skeleton_sequence.yaml):
// balance; pushed backwards, the balance fails its E (the one failure allowed: the push); then
// fall, default and roll-over, each reaching its O, in this order, with no other failure, no
// restart and nothing else in between. Every transition is counted (no stint is dropped).
#include "controller_scenario.hpp"

#include <sstream>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("skeleton sequence: balance, pushed backwards, fall, rest, roll over", "[controllers][skeleton_sequence]") {
  auto world = runScene("skeleton_sequence.yaml");
  INFO(describe(*world));
  std::ostringstream order;
  for (const Transition& t : transitions(*world)) order << t.to << " ";
  CHECK(order.str() == "default balance default skeleton_fall default roll_over default ");
  // The hand-overs and why: the push ends the balance (its E), the others end by their O.
  const std::vector<Transition> all = transitions(*world);
  REQUIRE(all.size() == 7);
  CHECK(all[2].reason.find("balance failed (E: com.speed < 0.3") != std::string::npos);
  CHECK(all[2].time == Approx(1.005).margin(0.01));
  CHECK(all[4].reason.find("skeleton_fall succeeded") != std::string::npos);
  CHECK(all[6].reason.find("roll_over succeeded") != std::string::npos);
  // Face down at the end.
  const System& s = *world->systems()[0];
  CHECK((s.bodies[0].R * Vec3::UnitX()).y() < -0.5);
}
