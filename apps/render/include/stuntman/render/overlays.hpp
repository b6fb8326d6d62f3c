// What the overlays show, computed from a World without any OpenGL: centre of mass and its ground
// projection, the support polygon (convex hull of the foot contacts on the ground), contact forces,
// the pelvis's facing and up vectors, joints at their limits. World frame, y up, SI units.
#pragma once

#include "stuntman/world.hpp"

#include <string>
#include <vector>

namespace stuntman::render {

struct JointAtLimit {
  const System* system = nullptr;
  int joint = -1;
  int dof = -1;           // index within the joint
  Vec3 position;          // the joint centre, world
  bool upper = false;     // at the upper (true) or lower limit
};

struct ContactForce {
  Vec3 point, force;      // world, m and N
  bool sliding = false;
};

struct CharacterOverlay {
  const System* system = nullptr;
  double mass = 0.0;                  // kg
  Vec3 com = Vec3::Zero();            // whole-body centre of mass
  Vec3 comVelocity = Vec3::Zero();
  Vec3 comGround = Vec3::Zero();      // the COM's projection on the ground below it
  int pelvis = -1;                    // body index of "pelvis", or the root
  Vec3 pelvisOrigin = Vec3::Zero();
  Vec3 facing = Vec3::UnitX();        // pelvis +x in the world (the models face +x)
  Vec3 up = Vec3::UnitY();            // pelvis +y in the world
  std::vector<Vec3> supportPolygon;   // convex hull of the foot contacts, on the ground, CCW seen from above
};

struct SceneOverlay {
  std::vector<CharacterOverlay> characters;
  std::vector<ContactForce> contacts;
  std::vector<JointAtLimit> jointsAtLimits;
  double totalContactForce = 0.0;     // sum of |force| over all contacts, N
};

// A DOF is "at its limit" within this margin (rad, or m for prismatic joints).
constexpr double kJointLimitMarginRad = 0.02;

// Height of the ground below `p`: the highest surface point of the world's geometries straight
// below (or above, when `p` is under the surface); y = 0 when the world has no geometry.
double groundHeightBelow(const World& world, const Vec3& p);

SceneOverlay computeOverlay(const World& world);

// The convex hull of points in the x-z plane (their y is kept), counter-clockwise seen from +y.
// Collinear points are dropped; one or two points come back as they are (deduplicated).
std::vector<Vec3> convexHullXZ(std::vector<Vec3> points);

// Index of the first position coordinate of each joint in System::q (joints in model order).
std::vector<int> positionOffsets(const ModelDescription& model);

}  // namespace stuntman::render
