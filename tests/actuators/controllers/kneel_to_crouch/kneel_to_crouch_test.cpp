// Kneel-to-crouch (§4.2.7): kneeling on knees and tucked toes, the robot brings its left foot
// forward (half kneel), shifts its COM over it and rises, gathers the back foot into a symmetric
// crouch on its feet (projection(c) ∈ S, still, knees up) within the 8 s of its E; crouch-to-stand
// then stands it up and balance takes over (§5.1).
#include "controller_scenario.hpp"

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("kneel_to_crouch raises the kneeling robot to a crouch", "[controllers][kneel_to_crouch]") {
  auto world = runScene("robot_kneel_to_crouch.yaml");
  INFO(describe(*world));
  const double start = activated(*world, "kneel_to_crouch");
  REQUIRE(start >= 0.0);
  const double done = firstLog(*world, "transition", "kneel_to_crouch succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 8.0);
  // The crouch is one crouch-to-stand accepts, and balance follows the rise.
  const double rise = firstLog(*world, "transition", "kneel_to_crouch -> crouch_to_stand");
  CHECK(rise == done);
  const double stood = firstLog(*world, "transition", "crouch_to_stand -> balance: crouch_to_stand succeeded");
  CHECK(stood > rise);
}
