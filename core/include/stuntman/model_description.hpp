// A character or prop as plain data: bodies, joints, limits, gains, contact points and groups.
//
// This is what a model file (YAML or URDF) loads into, what a simulator builds its dynamics
// model from, what sensors and renderers read. It knows nothing of any simulator.
//
// Conventions: SI units (m, kg, kg*m^2, rad, N*m). The world is y-up (as the paper and glTF).
// Each body's frame sits at its joint (the joint frame after the joint's motion); the body's
// centre of mass and inertia are given in that frame. A joint is placed in its parent body's
// frame by `parentPosition` and `parentRotation` (the joint frame at zero motion).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stuntman {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

enum class JointType {
  Fixed,      // 0 DOF
  Revolute,   // 1 DOF about axes[0]
  Prismatic,  // 1 DOF along axes[0]
  Rot2,       // 2 DOF: rotation about axes[0], then about axes[1] (intrinsic), per-DOF angles
  Rot3,       // 3 DOF: rotation about axes[0], then axes[1], then axes[2] (intrinsic)
  Ball,       // 3 DOF on a unit quaternion (4 position coordinates, 3 velocity)
  Planar,     // 3 DOF: translation along x and y of the joint frame, then rotation about z
  Free,       // 6 DOF: translation (3) + unit quaternion (4) = 7 position, 6 velocity
};

// Number of velocity degrees of freedom and of position coordinates of a joint type.
int jointDofCount(JointType type);
int jointPositionCount(JointType type);
const char* jointTypeName(JointType type);
// The inverse of jointTypeName ("revolute", "rot3", ...); nullopt for an unknown name.
std::optional<JointType> jointTypeFromName(std::string_view name);
// Number of axes a model file gives for a joint type: 1 for revolute/prismatic, 2 for rot2,
// 3 for rot3, 0 for the others (their axes are fixed: planar moves in the joint's x-y plane).
int jointAxisCount(JointType type);

enum class ShapeType { Sphere, Capsule, Box, Mesh };
const char* shapeTypeName(ShapeType type);
std::optional<ShapeType> shapeTypeFromName(std::string_view name);

// A collision or render shape, placed in its body's frame.
struct ShapeDescription {
  ShapeType type = ShapeType::Box;
  Vec3 position = Vec3::Zero();
  Quat rotation = Quat::Identity();
  double radius = 0.0;               // sphere, capsule
  double length = 0.0;               // capsule: distance between the two sphere centres, along local y
  Vec3 size = Vec3::Zero();          // box: full extents
  std::string mesh;                  // mesh: glTF file, relative to the model file
};

// A named point of a body that touches the world (heel, toe, hand, knee...).
struct ContactPointDescription {
  std::string name;                  // unique within the model, e.g. "foot_l.heel"
  Vec3 position = Vec3::Zero();      // in the body frame
};

struct BodyDescription {
  std::string name;
  double mass = 0.0;                   // kg
  Vec3 com = Vec3::Zero();             // centre of mass in the body frame, m
  Mat3 inertia = Mat3::Zero();         // about the centre of mass, body axes, kg*m^2
  std::vector<ShapeDescription> collision;
  std::vector<ShapeDescription> visual;
  std::vector<ContactPointDescription> contactPoints;
};

// Per-DOF data of a joint: range of motion, default servo gains, torque limit.
struct DofDescription {
  std::string name;                    // e.g. "hip_l.flex"; unique within the model
  double lower = -1e9, upper = 1e9;    // rad (or m for prismatic); lower < upper
  double kp = 0.0, kd = 0.0;           // default PD gains, N*m/rad, N*m*s/rad
  double torqueLimit = 1e9;            // N*m
  double rest = 0.0;                   // the neutral angle q0
  // Armature, kg*m^2 (kg for prismatic): inertia added to this DOF's diagonal of the joint-space
  // inertia, as the rotor of a geared motor reflects its inertia through the gearbox (MuJoCo's
  // joint armature). It lets a light segment carry a stiff servo and contact damping at the step
  // an explicit integrator is stable with (docs/model_format.md).
  double armature = 0.0;
};

struct JointDescription {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent;                  // parent body name; empty for the root joint
  std::string child;                   // the body this joint moves
  Vec3 parentPosition = Vec3::Zero();  // joint frame origin in the parent body frame
  Quat parentRotation = Quat::Identity();
  std::array<Vec3, 3> axes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  // in the joint frame
  std::vector<DofDescription> dofs;    // one per velocity DOF (jointDofCount(type))
};

// Named groups of bodies that sensors report on (feet, hands, knees, head, pelvis...).
struct GroupDescription {
  std::string name;
  std::vector<std::string> bodies;
  // Optional: only these contact points (of the bodies above) count for the group, e.g. the knee
  // points of the shanks. Empty = every contact point and shape of the bodies.
  std::vector<std::string> points;
};

struct ModelDescription {
  std::string name;
  std::string sourceFile;              // the file this was loaded from, for messages
  std::vector<BodyDescription> bodies;  // bodies[i] is moved by joints[i]; parents come first
  std::vector<JointDescription> joints;
  std::vector<GroupDescription> groups;
  // Height of the root joint's origin above the ground (y = 0) when the model stands in its
  // neutral pose (all joint coordinates zero, root rotation identity) with its soles on the
  // ground: put the root at (0, standingRootHeight, 0). 0 for models that do not stand.
  double standingRootHeight = 0.0;

  int dofCount() const;                // velocity DOFs
  int positionCount() const;           // position coordinates
  double totalMass() const;
  int bodyIndex(const std::string& name) const;    // -1 if absent
  int jointIndex(const std::string& name) const;   // -1 if absent
  const GroupDescription* group(const std::string& name) const;
  // Index of the first velocity DOF of joint j in the model's DOF vector (joints in order).
  int dofOffset(int joint) const;
};

}  // namespace stuntman
