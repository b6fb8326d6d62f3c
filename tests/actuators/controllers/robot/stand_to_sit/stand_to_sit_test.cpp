// Stand-to-sit (§4.2.3): from a quiet stance in front of a 40 cm chair, `sit` at t = 1 s makes the
// stand_to_sit controller win the bid, and it reaches its post-conditions — seated, upright,
// still — well within the 3 s its lowering pose allows, then holds them (on_success: continue).
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("stand_to_sit sits the robot down on the chair", "[controllers][stand_to_sit]") {
  auto world = runScene("robot_stand_to_sit.yaml");
  INFO(describe(*world));
  const double start = activated(*world, "stand_to_sit");
  REQUIRE(start == Approx(1.0).margin(0.01));
  const double done = succeeded(*world, "stand_to_sit");
  REQUIRE(done > start);
  CHECK(done - start < 3.0);
  // Still in control at the end, sitting: no transition away from it.
  const auto ts = transitions(*world);
  CHECK(ts.back().to == "stand_to_sit");
}
