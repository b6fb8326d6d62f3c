// Prone-to-crouch (§4.2.6): the skeleton lying face down, still, from perturbed starts (every limb
// and trunk joint of the scene's pose moved by up to ±0.05 rad, seeded; friction 0.4, 0.6, 1.0):
// prone_to_crouch bids once the COM is still, reaches O (a crouch: on both feet only, the COM over
// them, v^u_y > 0.7) within E, with no failure or restart, and crouch-to-stand then takes the
// crouch to an upright stance that the balance controller holds to the end. Checked on the bodies
// themselves at O, independently of the controller's own sensors: both soles flat, the hands clear
// of the ground, the COM over the feet and the pelvis up. (The sweep row prone_to_crouch samples
// wider starts, ±0.2 rad: docs/robustness.md.)
#include "controller_scenario.hpp"

#include "stuntman/sensors.hpp"
#include "stuntman/world.hpp"

#include <cmath>
#include <cstdio>
#include <random>

using namespace stuntman;
using namespace stuntman::test;

TEST_CASE("prone-to-crouch from face-down starts, at three frictions, then stand and balance",
          "[controllers][skeleton_prone_to_crouch]") {
  const int k = GENERATE(range(0, 6));
  const double friction = k % 3 == 0 ? 0.4 : k % 3 == 1 ? 0.6 : 1.0;
  std::mt19937 rng(static_cast<unsigned>(200 + k));
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const char* joints[] = {"waist.flex", "waist.bend", "waist.twist", "back.flex", "neck.flex", "shoulder_l.flex",
                          "shoulder_r.flex", "hip_l.flex", "hip_l.abd", "hip_l.twist", "hip_r.flex", "hip_r.abd",
                          "hip_r.twist", "ankle_l.flex", "ankle_r.flex"};
  std::string pose = "    pose: {shoulder_l.abd: " + std::to_string(0.3 + u(rng)) + ", shoulder_r.abd: " +
                     std::to_string(0.3 + u(rng)) + ", elbow_l.flex: " + std::to_string(0.1 + u(rng)) +
                     ", elbow_r.flex: " + std::to_string(0.1 + u(rng)) + ", knee_l.flex: " + std::to_string(std::abs(u(rng))) +
                     ", knee_r.flex: " + std::to_string(std::abs(u(rng)));
  for (const char* j : joints) pose += std::string(", ") + j + ": " + std::to_string(u(rng));
  pose += "}\n";
  std::string scene = sceneText("skeleton_prone_to_crouch.yaml");
  replaceOnce(scene, "    pose: {shoulder_l.abd: 0.3, shoulder_r.abd: 0.3, elbow_l.flex: 0.1, elbow_r.flex: 0.1}\n", pose);
  replaceOnce(scene, "friction: 0.6", "friction: " + std::to_string(friction));
  auto world = loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_prone_to_crouch.yaml", controllerRegistry());
  const System& s = *world->systems()[0];
  const ModelDescription& m = *s.model();
  const double end = world->settings().duration;
  while (succeeded(*world, "prone_to_crouch") < 0 && world->time() < end)
    REQUIRE(world->runUntil(world->time() + 0.01) == StepStatus::Ok);
  INFO("friction " << friction << ", start " << k << "\n" << describe(*world));
  const double start = activated(*world, "prone_to_crouch");
  REQUIRE(start >= 0);
  REQUIRE(succeeded(*world, "prone_to_crouch") > start);
  // The crouch, from the bodies: each sole within 0.1 rad of flat, the lowest point of each hand
  // 5 cm or more above the ground, the COM's ground point within 0.12 m of the ankles' midpoint.
  auto body = [&](const char* name) -> const BodyState& { return s.bodies[static_cast<size_t>(m.bodyIndex(name))]; };
  for (const char* foot : {"foot_l", "foot_r"}) CHECK(std::acos((body(foot).R * Vec3::UnitY()).y()) < 0.1);
  for (const char* hand : {"hand_l", "hand_r"}) CHECK(body(hand).p.y() > 0.05);
  const Vec3 ankles = 0.5 * (body("foot_l").p + body("foot_r").p);
  const Vec3 com = centreOfMass(m, s.bodies);
  CHECK(std::hypot(com.x() - ankles.x(), com.z() - ankles.z()) < 0.12);
  CHECK(body("pelvis").p.y() > 0.6);
  // Then stand and balance, to the end.
  REQUIRE(world->runUntil(end) == StepStatus::Ok);
  const std::vector<Transition> all = transitions(*world);
  int activations = 0;
  for (const Transition& t : all) activations += t.to == "prone_to_crouch";
  CHECK(activations == 1);
  CHECK(firstLog(*world, "transition", "failed") < 0);
  REQUIRE(all.size() >= 2);
  CHECK(all[all.size() - 2].reason.find("prone_to_crouch succeeded") != std::string::npos);
  CHECK(all.back().reason.find("crouch_to_stand succeeded") != std::string::npos);
  CHECK(all.back().to == "balance");
}
