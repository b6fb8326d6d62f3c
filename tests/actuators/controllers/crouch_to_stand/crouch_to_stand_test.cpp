// Crouch-to-stand (§4.2.10): from a balanced crouch (knees 1.2 rad, feet flat) the controller wins
// the first bid with contacts, reaches its post-conditions (straightened, still, balanced) within
// its 8 s limit and hands over to the balance controller.
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("crouch_to_stand raises the robot from a crouch to the balance controller", "[controllers][crouch_to_stand]") {
  auto world = runScene("robot_crouch_to_stand.yaml");
  const double start = activated(*world, "crouch_to_stand");
  REQUIRE(start >= 0.0);
  CHECK(start < 0.05);
  const double done = succeeded(*world, "crouch_to_stand");
  REQUIRE(done > start);
  CHECK(done - start < 8.0);
  // Then the balance controller holds the stance to the end.
  const auto ts = transitions(*world);
  CHECK(ts.back().to == "balance");
}
