// Plunge (§4.3.2): balancing still at the top of a flight of stairs, `dive 40` makes the plunge
// controller win the bid; it tips forward to the take-off lean (50° for a 40° dive), pushes off,
// flies and succeeds when the hands touch the ground — within the 2 s of ground contact its E
// allows after take-off.
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("plunge dives down the stairs until the hands touch", "[controllers][plunge]") {
  auto world = runScene("robot_plunge.yaml");
  INFO(describe(*world));
  const double start = activated(*world, "plunge");
  REQUIRE(start == Approx(1.0).margin(0.01));
  const double takeoff = firstLog(*world, "phase", "plunge: flight");
  REQUIRE(takeoff > start);
  const double done = firstLog(*world, "transition", "plunge succeeded (O: contact.hands)");
  REQUIRE(done > takeoff);
  CHECK(done - takeoff < 2.0);
  // The body went forward and down the stairs: the pelvis is past the platform edge (x = 0.3 m).
  const System& robot = *world->systems().front();
  CHECK(robot.q[0] > 0.3);
}
