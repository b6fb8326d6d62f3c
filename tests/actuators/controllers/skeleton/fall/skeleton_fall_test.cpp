// The skeleton's fall (§4.2.2, Fig. 6 "falling in different directions"): the balancing skeleton
// is pushed at the pelvis by 100 N*s within one control step from each of 8 directions, at ground
// friction 0.4, 0.6 and 1.0. The balance fails, skeleton_fall wins the bid, reads the direction
// (forward, backward or sideways, as the push), reaches the arms toward it, the hands touch the
// ground before the head does, the facing never reverses (its E) and O (|ċ| < 0.3 m/s or the head
// on the ground) is reached within the 3 s of E, with no failure on the way. Then, under the
// skeleton's default controller, it comes to rest within 3 s of the hands' impact (issue 16 §1,
// after the skeleton's own controllers): from that time on, over 0.5 s, every contact point slower
// than 2 cm/s and none deeper than 1 cm. (With the robot's default settings — limbs pulled to the
// rest pose at 0.1 × the gains — the falls toward 45°, 90°, 270° and 315° were still creeping at
// 0.11–0.34 m/s: assets/controllers/skeleton/default.yaml.)
#include "controller_scenario.hpp"

#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("skeleton fall: pushed from 8 directions at three frictions, hands first, facing kept, then at rest",
          "[controllers][skeleton_fall]") {
  const int k = GENERATE(range(0, 8));
  const char* mu = GENERATE("0.4", "0.6", "1.0");
  // The push direction in the world; the skeleton faces +x, its right is +z.
  const double angle = k * 3.14159265358979323846 / 4.0, impulse = 100.0, duration = 0.005;
  char push[96];
  std::snprintf(push, sizeof push, "push pelvis %.1f 0 %.1f %.3f", impulse / duration * std::cos(angle),
                impulse / duration * std::sin(angle), duration);
  std::string scene = sceneText("skeleton_fall.yaml");
  replaceOnce(scene, "push pelvis -20000 0 0 0.005", push);
  replaceOnce(scene, "duration: 5", "duration: 3");  // then on to 3.5 s past the impact, below
  replaceOnce(scene, "friction: 0.6", std::string("friction: ") + mu);
  auto world = loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_fall.yaml", controllerRegistry());
  const FirstTouch touch = runWatchingTouches(*world, "hand");
  INFO(push << ", friction " << mu << "\n" << describe(*world));

  const double start = activated(*world, "skeleton_fall");
  REQUIRE(start > 1.0);
  CHECK(start < 1.3);
  const char* kind = std::abs(std::cos(angle)) > 0.7 ? (std::cos(angle) > 0 ? "falling forward" : "falling backward")
                                                     : "falling sideways";
  CHECK(firstLog(*world, "trace", kind) == Approx(start));
  const double done = succeeded(*world, "skeleton_fall");
  REQUIRE(done > start);
  CHECK(done - start < 3.0);
  CHECK(firstLog(*world, "transition", "skeleton_fall failed") < 0);
  REQUIRE(touch.hands > start);
  CHECK((touch.head < 0 || touch.hands < touch.head));

  // At rest 3 s after the impact.
  REQUIRE(world->time() < touch.hands + 3.0);
  REQUIRE(world->runUntil(touch.hands + 3.0) == StepStatus::Ok);
  ContactPointExtremes rest;
  while (world->time() < touch.hands + 3.5) {
    REQUIRE(world->step() == StepStatus::Ok);
    rest.sample(*world);
  }
  INFO("fastest contact point on " << rest.body << " at " << rest.at << " s: " << rest.fastest
                                   << " m/s; hands down at " << touch.hands << " s");
  CHECK(rest.fastest < 0.02);
  CHECK(rest.lowest > -0.01);
}
