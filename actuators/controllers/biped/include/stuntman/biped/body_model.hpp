// A biped's geometry and actuated DOFs read from its model (never typed in): both characters'
// controllers resolve their legs, arms and trunk through this, so the same controller code serves
// another body with the same joint names.
//
// What is read, per side (s = "l", "r"):
//   legs   joints hip_s (revolute: flexion only, the planar robot; rot3: flex, abd, twist),
//          knee_s (revolute), ankle_s (revolute or rot2: flex, inversion); the thigh, shank and
//          foot bodies they move; the hip centre in the pelvis frame; thigh and shank lengths
//          (the knee and ankle joint offsets); the sole from the foot's contact points
//   arms   shoulder_s (revolute or rot3), elbow_s, wrist_s (optional); upper arm and forearm
//          lengths; the hand's reach past the wrist (its farthest contact point)
//   trunk  waist (revolute or rot3), back, neck (optional)
// A DOF of a joint is taken by its place in the joint (flexion first, docs/model_format.md), so
// the names of the DOFs themselves are the model's business.
//
// Frames: a body's frame sits at its joint and is world-aligned in the neutral pose (q = 0,
// docs/model_format.md): the character faces +x, y is up, its right is +z. Lengths in m.
#pragma once

#include "stuntman/controller.hpp"

#include <array>
#include <string>
#include <vector>

namespace stuntman::biped {

// One actuated DOF: its output channel, its coordinates in System::q and System::v, its range.
struct Channel {
  int ch = -1, q = -1, v = -1;
  double lower = -1e9, upper = 1e9;  // rad
  double rest = 0.0;                 // rad
  bool ok() const { return ch >= 0; }
  double clamp(double angle) const { return angle < lower ? lower : (angle > upper ? upper : angle); }
};

// A joint of the model with its actuated DOFs in the joint's order.
struct JointChannels {
  int joint = -1;  // index in ModelDescription::joints (and of the body it moves)
  std::array<Channel, 3> dof{};
  int count = 0;
  bool ok() const { return joint >= 0; }
  const Channel& operator[](int i) const { return dof[static_cast<size_t>(i)]; }
};

// The sole of a foot from its contact points, in the foot frame (m): heel < 0 < toe along +x,
// inner and outer edges along z (signed: the side of the body's midline is `inner`).
struct Sole {
  double heel = 0.0, toe = 0.0;    // x reach of the rearmost and foremost points
  double left = 0.0, right = 0.0;  // z of the leftmost (most −z) and rightmost points
  double depth = 0.0;              // how far the sole lies below the ankle (−y), m
  std::vector<Vec3> points;        // every contact point of the foot
};

constexpr int kSides = 2;
inline const char* sideSuffix(int side) {
  return side == 0 ? "l" : "r";
}

struct LegModel {
  JointChannels hip, knee, ankle;
  int thigh = -1, shank = -1, foot = -1;  // bodies
  Vec3 hipOffset = Vec3::Zero();          // hip centre in the pelvis frame
  double thighLength = 0.0, shankLength = 0.0;
  Sole sole;
  BodyGroup group = BodyGroup::LeftFoot;
};

struct ArmModel {
  JointChannels shoulder, elbow, wrist;
  int upperArm = -1, forearm = -1, hand = -1;        // bodies (hand: the last body of the arm)
  int trunk = -1;                                    // the body the shoulder hangs from
  Vec3 shoulderOffset = Vec3::Zero();                // shoulder centre in that body's frame
  double upperArmLength = 0.0, forearmLength = 0.0;  // shoulder→elbow, elbow→wrist (or hand end)
  double handReach = 0.0;                            // wrist → farthest hand contact point
  bool ok() const { return shoulder.ok() && elbow.ok(); }
};

class BodyModel {
 public:
  // Resolves the legs (required), arms and trunk (optional) of `model` against the supervisor's
  // output channels. Throws Error naming what is missing or not of a kind the toolkit handles.
  static BodyModel fromModel(const ModelDescription& model, const ControlOutput& channels);

  std::array<LegModel, kSides> leg;
  std::array<ArmModel, kSides> arm;
  JointChannels waist, back, neck;
  int pelvis = 0, head = -1;
  double mass = 0.0, footMass = 0.0;
  bool planar = false;  // the root is a planar joint: sagittal motion only

  // Angle and rate of a channel in the system's state (0 for a missing one).
  static double q(const System& s, const Channel& c) { return c.q >= 0 ? s.q[c.q] : 0.0; }
  static double qd(const System& s, const Channel& c) { return c.v >= 0 ? s.v[c.v] : 0.0; }
  // A leg's straight length hip → ankle and the hip centre's height above the sole when the leg
  // stands straight, m.
  double legLength(int side) const { return leg[side].thighLength + leg[side].shankLength; }
  double hipHeight(int side) const { return legLength(side) + leg[side].sole.depth; }
};

// Resolves one joint by name; `required` throws Error("<who>: the model has no joint 'x'").
JointChannels resolveJoint(const ModelDescription& model, const ControlOutput& channels, const std::string& joint,
                           bool required, const char* who = "biped");

}  // namespace stuntman::biped
