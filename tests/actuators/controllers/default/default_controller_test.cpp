// The default controller (§4.1) lying: the skeleton on its back with both arms out on the ground
// (shoulder abduction 1.2 rad), only the default in its supervisor (the skeleton's file,
// assets/controllers/skeleton/default.yaml). With lying_hold the arms stay where they lie, within
// 0.1 rad, and the body is at rest after 2 s; without it (the robot's behaviour) the servos drag
// them back over the ground toward the rest angle, 0, past half-way in 3 s. The relaxed pose's own
// DOFs go to its angles either way (elbows 0.4 rad).
#include "controller_scenario.hpp"

#include "stuntman/controller.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>

using namespace stuntman;
using namespace stuntman::test;

namespace {

std::unique_ptr<World> lyingWithArmsOut(bool hold) {
  std::string scene = R"(world: {timestep: 0.0005, control_step: 0.005, duration: 3, seed: 1}
systems:
  - name: skeleton
    type: articulated
    model: ../models/skeleton.yaml
    position: [0, 0.12, 0]
    rotation: [0, 0, 1.5708]
    pose: {shoulder_l.abd: 1.2, shoulder_r.abd: 1.2}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [skeleton], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [skeleton], friction: 0.6, damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [skeleton]
    default: default
    controllers:
      - {type: default, conditions: ../controllers/skeleton/default.yaml, params: {lying_hold: HOLD}}
)";
  replaceOnce(scene, "HOLD", hold ? "true" : "false");
  return loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/default_controller_test.yaml", controllerRegistry());
}

double angle(const World& world, const char* dof) {
  const System& s = *world.systems()[0];
  const ControlOutput channels(*s.model());
  return s.q[channels[static_cast<size_t>(channels.find(dof))].q];
}

}  // namespace

TEST_CASE("default controller: lying_hold keeps the limbs where they lie", "[controllers][default]") {
  auto held = lyingWithArmsOut(true);
  REQUIRE(held->runUntil(2.0) == StepStatus::Ok);
  INFO(describe(*held));
  CHECK(firstLog(*held, "phase", "default: lying") == Approx(0.0));
  for (const char* dof : {"shoulder_l.abd", "shoulder_r.abd"}) CHECK(std::abs(angle(*held, dof) - 1.2) < 0.1);
  for (const char* dof : {"elbow_l.flex", "elbow_r.flex"}) CHECK(std::abs(angle(*held, dof) - 0.4) < 0.1);
  const System& s = *held->systems()[0];
  double fastest = 0.0;
  for (const BodyState& b : s.bodies) fastest = std::max(fastest, b.v.norm());
  CHECK(fastest < 0.01);

  auto dragged = lyingWithArmsOut(false);
  REQUIRE(dragged->runUntil(3.0) == StepStatus::Ok);
  for (const char* dof : {"shoulder_l.abd", "shoulder_r.abd"}) CHECK(angle(*dragged, dof) < 0.6);
  for (const char* dof : {"elbow_l.flex", "elbow_r.flex"}) CHECK(std::abs(angle(*dragged, dof) - 0.4) < 0.1);
}
