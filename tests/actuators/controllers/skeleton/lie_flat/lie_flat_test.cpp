// Lie flat (assets/controllers/skeleton/lie_flat.yaml): the skeleton pushed over from standing
// comes to rest on its side — in neither roll-over's P nor prone-to-crouch's — in the sequence
// scene with one push (pushes found by a scan of 24 headings × 2 sizes × 3 frictions: these six
// are the ones of the scan that end on the side; none at μ 0.4 did). lie_flat bids once the body
// is still, straightens it until it lies face up or face down (its O), with no failure or restart,
// well inside E's 5 s; the body is then extended (knees and hips nearly straight) and the
// controller whose P it now meets (roll-over or prone-to-crouch) takes it on.
#include "controller_scenario.hpp"

#include "stuntman/controller.hpp"
#include "stuntman/world.hpp"

#include <cmath>
#include <string>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("lie-flat tips a body at rest on its side onto its back or its front", "[controllers][lie_flat]") {
  struct Start {
    double friction, fx, fz;
  };
  const Start starts[] = {{0.6, 0, 26000},     {0.6, 0, -26000},      {0.6, 13000, -22517},
                          {1.0, -4659, 17387}, {1.0, -4659, -17387}, {1.0, 12728, -12728}};
  const Start& st = starts[GENERATE(range(0, 6))];
  std::string scene = sceneText("skeleton_sequence.yaml");
  const size_t timeline = scene.find("timeline:");
  REQUIRE(timeline != std::string::npos);
  scene = scene.substr(0, timeline) + "timeline:\n  - {at: 1.0, do: \"push pelvis " + std::to_string(st.fx) + " 0 " +
          std::to_string(st.fz) + " 0.005\"}\n";
  replaceOnce(scene, "duration: 72", "duration: 12");
  replaceOnce(scene, "friction: 0.6", "friction: " + std::to_string(st.friction));
  auto world = loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_sequence.yaml", controllerRegistry());
  while (succeeded(*world, "lie_flat") < 0 && world->time() < 8.0)
    REQUIRE(world->runUntil(world->time() + 0.05) == StepStatus::Ok);
  INFO("friction " << st.friction << ", push " << st.fx << " 0 " << st.fz << "\n" << describe(*world));
  const double start = activated(*world, "lie_flat"), done = succeeded(*world, "lie_flat");
  REQUIRE(start >= 0);
  REQUIRE(done > start);
  CHECK(done - start < 2.5);  // measured 1.0–1.6 s; E allows 5
  // At O, read from the bodies: face up or face down, extended.
  const System& s = *world->systems()[0];
  const ModelDescription& m = *s.model();
  const double facing = (s.bodies[static_cast<size_t>(m.bodyIndex("pelvis"))].R * Vec3::UnitX()).y();
  CHECK((facing < -0.55 || facing > 0.5));
  const ControlOutput channels(m);
  for (const char* dof : {"knee_l.flex", "knee_r.flex", "hip_l.flex", "hip_r.flex"}) {
    const int ch = channels.find(dof);
    REQUIRE(ch >= 0);
    INFO(dof);
    CHECK(std::abs(s.q[channels[static_cast<size_t>(ch)].q]) < 0.35);
  }
  // The next controller is the one for the new side, within 3 s; lie-flat neither failed nor ran again.
  REQUIRE(world->runUntil(done + 3.0) == StepStatus::Ok);
  CHECK(firstLog(*world, "transition", "lie_flat failed") < 0);
  std::string next;
  int activations = 0;
  for (const Transition& t : transitions(*world)) {
    activations += t.to == "lie_flat";
    if (t.time >= done && next.empty() && t.to != "default" && t.to != "lie_flat") next = t.to;
  }
  CHECK(activations == 1);
  CHECK((next == (facing > 0.5 ? "roll_over" : "prone_to_crouch")));
}
