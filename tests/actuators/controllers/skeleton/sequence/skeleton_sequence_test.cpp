// The skeleton's Fig. 1 sequence as far as its controllers go (assets/scenes/skeleton_sequence.yaml):
// balance; pushed backwards, the balance fails its E (the one failure allowed: the push); then
// fall, default and roll-over, each reaching its O, in this order, with no other failure, no
// restart and nothing else in between. Every transition is counted (no stint is dropped).
#include "controller_scenario.hpp"

#include <algorithm>
#include <sstream>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("skeleton sequence: balance, pushed backwards, fall, rest, roll over", "[controllers][skeleton_sequence]") {
  auto world = loadScene(STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_sequence.yaml", controllerRegistry());
  const System& s = *world->systems()[0];
  // Run to the end, sampling the contact points from 3 s to 3.5 s after the roll's end (issue 16
  // §1 after the skeleton's own controllers: at rest within 3 s, every contact point slower than
  // 2 cm/s and none deeper than 1 cm).
  double rolled = -1.0;
  ContactPointExtremes rest;
  int samples = 0;
  while (world->time() < world->settings().duration) {
    REQUIRE(world->step() == StepStatus::Ok);
    if (rolled < 0) rolled = succeeded(*world, "roll_over");
    if (rolled < 0 || world->time() < rolled + 3.0 || world->time() > rolled + 3.5) continue;
    ++samples;
    rest.sample(*world);
  }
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
  // Face down at the end, and at rest within 3 s of the roll's end.
  CHECK((s.bodies[0].R * Vec3::UnitX()).y() < -0.5);
  CHECK(samples > 900);  // 0.5 s of 0.5 ms steps
  CHECK(rest.fastest < 0.02);
  CHECK(rest.lowest > -0.01);
}
