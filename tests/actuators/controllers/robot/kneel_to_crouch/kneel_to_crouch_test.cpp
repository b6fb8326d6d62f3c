// Kneel-to-crouch (§4.2.7): kneeling on knees and tucked toes, the robot brings its left foot
// forward (half kneel), shifts its COM over it and rises, gathers the back foot into a symmetric
// crouch on its feet (projection(c) ∈ S, still, knees up) within the 8 s of its E; crouch-to-stand
// then stands it up and balance takes over (§5.1).
#include "controller_scenario.hpp"

#include <iterator>
#include <string>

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

// The same kneel on a floor 0.85 m below the origin, as after the dive of the robot sequence
// (§5.1): the controller places the front foot relative to the ground it finds under the feet, not
// to y = 0.
TEST_CASE("kneel_to_crouch rises on a floor below y = 0", "[controllers][kneel_to_crouch]") {
  const std::string file = STUNTMAN_SOURCE_DIR "/assets/scenes/robot_kneel_to_crouch.yaml";
  std::string text = sceneText("robot_kneel_to_crouch.yaml");
  replaceOnce(text, "position: [0, 0.399, 0]", "position: [0, -0.451, 0]");
  replaceOnce(text, "{name: ground, type: plane}", "{name: ground, type: plane, point: [0, -0.85, 0]}");
  auto world = loadSceneText(text, file, controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO(describe(*world));
  const double start = activated(*world, "kneel_to_crouch");
  REQUIRE(start >= 0.0);
  const double done = firstLog(*world, "transition", "kneel_to_crouch succeeded (O:");
  REQUIRE(done > start);
  CHECK(done - start < 8.0);
  CHECK(firstLog(*world, "transition", "crouch_to_stand -> balance: crouch_to_stand succeeded") > done);
}
