// Crouch-to-stand (§4.2.10): from a balanced crouch (knees 1.2 rad, feet flat) the controller wins
// the first bid with contacts, reaches its post-conditions (straightened, still, balanced) within
// its 8 s limit and hands over to the balance controller; on the robot, and on the skeleton.
#include "controller_scenario.hpp"

#include "stuntman/sensors.hpp"
#include "stuntman/world.hpp"

#include <cmath>
#include <cstdio>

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

// The same controller on the 37-DOF skeleton (assets/controllers/skeleton/crouch_to_stand.yaml):
// from crouches of three depths, facing three directions (the COM law works along the heading,
// not world x), at friction 0.4, 0.6 and 1.0. Each run: crouch_to_stand takes over at once,
// succeeds within 4 s (E allows 8) with no failure or restart, and balance then holds the stance
// to the end: upright, on both feet, still, facing where the crouch faced.
TEST_CASE("crouch_to_stand raises the skeleton from crouches of three depths facing any way",
          "[controllers][crouch_to_stand]") {
  const int k = GENERATE(range(0, 6));
  // Crouches (hip, knee, pelvis pitch; ankle from a flat foot): shallow, the scene's, deep.
  const double crouches[3][3] = {{-1.2, 1.0, -0.55}, {-1.45, 1.2, -0.6}, {-1.6, 1.3, -0.7}};
  const double* c = crouches[k % 3];
  const double hip = c[0], knee = c[1], pitch = c[2], ankle = knee + hip - pitch;  // foot pitch 0
  const double yaw = k < 3 ? 0.8 * k : -2.0 + 0.5 * (k - 3);                     // rad about +y
  const double friction = k % 3 == 0 ? 0.4 : k % 3 == 1 ? 0.6 : 1.0;
  // The pelvis above the ankles (skeleton.yaml: thigh 0.441 m, shank 0.4428 m, sole 0.0702 m
  // below the ankle), in the sagittal plane, then turned by the yaw.
  const double thigh = pitch - hip, shank = thigh - knee;  // world pitch of each, from hanging down
  const double x = -(0.441 * std::sin(thigh) + 0.4428 * std::sin(shank));
  const double y = 0.441 * std::cos(thigh) + 0.4428 * std::cos(shank) + 0.0702;
  const Eigen::AngleAxisd turn(yaw, Vec3::UnitY());
  const Eigen::AngleAxisd rotation(Quat(turn) * Quat(Eigen::AngleAxisd(pitch, Vec3::UnitZ())));
  const Vec3 at = turn * Vec3(x, y, 0.0), rv = rotation.angle() * rotation.axis();
  char start[600];
  std::snprintf(start, sizeof start,
                "    position: [%.5f, %.5f, %.5f]\n    rotation: [%.6f, %.6f, %.6f]\n"
                "    pose: {hip_l.flex: %.3f, hip_r.flex: %.3f, knee_l.flex: %.3f, knee_r.flex: %.3f,\n"
                "           ankle_l.flex: %.4f, ankle_r.flex: %.4f, waist.flex: 0.45}\n",
                at.x(), at.y(), at.z(), rv.x(), rv.y(), rv.z(), hip, hip, knee, knee, ankle, ankle);
  std::string scene = sceneText("skeleton_crouch_to_stand.yaml");
  replaceOnce(scene,
              "    position: [-0.1784, 0.7785, 0]     # the soles on y = 0 (ankles at x = 0)\n"
              "    rotation: [0, 0, -0.6]\n"
              "    pose: {hip_l.flex: -1.45, hip_r.flex: -1.45, knee_l.flex: 1.2, knee_r.flex: 1.2,\n"
              "           ankle_l.flex: 0.35, ankle_r.flex: 0.35, waist.flex: 0.75}\n",
              start);
  replaceOnce(scene, "friction: 0.6", "friction: " + std::to_string(friction));
  auto world = loadSceneText(scene, STUNTMAN_SOURCE_DIR "/assets/scenes/skeleton_crouch_to_stand.yaml",
                             controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO("crouch " << k % 3 << ", yaw " << yaw << ", friction " << friction << "\n" << describe(*world));

  const double begun = activated(*world, "crouch_to_stand");
  REQUIRE(begun >= 0.0);
  CHECK(begun < 0.05);
  const double done = succeeded(*world, "crouch_to_stand");
  REQUIRE(done > begun);
  CHECK(done - begun < 4.0);
  CHECK(firstLog(*world, "transition", "failed") < 0);
  const auto ts = transitions(*world);
  REQUIRE(!ts.empty());
  CHECK(ts.back().to == "balance");
  CHECK(std::abs(ts.back().time - done) < 0.01);  // nothing after the hand-over
  // At the end (6 s): upright, both feet down, still, facing the crouch's way.
  const System& skeleton = *world->systems()[0];
  SensorState sensors(SensorConfig::fromModel(*skeleton.model()));
  sensors.update(*world, skeleton, world->time());
  const Sensors& s = sensors.sensors();
  CHECK(s.up.y() > 0.98);
  CHECK(s.contact(BodyGroup::LeftFoot).active);
  CHECK(s.contact(BodyGroup::RightFoot).active);
  CHECK(s.comSpeed < 0.05);
  CHECK(s.heading.dot(Vec3(std::cos(yaw), 0.0, -std::sin(yaw))) > std::cos(0.2));
}
