// Shared fixtures of the featherstone tests: the trees every cross-check runs on.
#pragma once

#include "stuntman/featherstone/featherstone.hpp"

#include <Eigen/Core>

#include <cmath>

#include <string>
#include <vector>

namespace stuntman::fs::testing {

struct NamedModel {
  std::string name;
  Model model;
};

// A copy of a model with armature on every DOF of its non-root, non-free, non-planar joints
// (0.05-0.5 kg*m^2, seed-dependent), as buildModel would set it from DofDescription::armature.
inline Model withArmature(Model model, std::uint64_t seed) {
  Eigen::VectorXd r(model.nv);
  randomVector(seed, r, 1.0);
  for (int i = 1; i < model.nBodies; ++i) {
    const Joint& j = model.joints[i];
    if (j.type == JointType::Free || j.type == JointType::Planar) continue;
    for (int k = 0; k < j.nv; ++k) model.armature[j.idxV + k] = 0.275 + 0.225 * r[j.idxV + k];
  }
  model.hasArmature = (model.armature.array() > 0.0).any();
  return model;
}

// Random trees with every joint type and several root types, plus the two code-built characters;
// the first tree of each root type also with armature.
inline std::vector<NamedModel> crossCheckModels() {
  std::vector<NamedModel> out;
  const JointType roots[] = {JointType::Free, JointType::Planar, JointType::Ball, JointType::Rot3,
                             JointType::Revolute, JointType::Rot2, JointType::Prismatic};
  std::uint64_t seed = 1;
  for (JointType root : roots) {
    for (int k = 0; k < 3; ++k, ++seed) {
      RandomTreeOptions options;
      options.rootType = root;
      options.bodies = 10 + static_cast<int>(seed % 7);
      options.maxBranchBack = 1 + static_cast<int>(seed % 4);
      out.push_back({"random seed " + std::to_string(seed) + " root " + typeName(root), makeRandomTree(seed, options)});
      if (k == 0) out.push_back({out.back().name + " with armature", withArmature(out.back().model, 900 + seed)});
    }
  }
  out.push_back({"planar robot", buildModel(planarRobotDescription())});
  out.push_back({"skeleton", buildModel(skeletonDescription())});
  out.push_back({"skeleton with armature", withArmature(out.back().model, 999)});
  return out;
}

// A random tree made planar: hinges about ±z, slides in x-y, placements rotated about z only.
// The bodies keep their random (non-principal) inertias and centres of mass off the plane.
inline Model planarRandomTree(std::uint64_t seed, int bodies) {
  RandomTreeOptions options;
  options.bodies = bodies;
  options.rootType = JointType::Planar;
  options.maxBranchBack = 3;
  options.jointTypes = {JointType::Revolute, JointType::Prismatic, JointType::Fixed, JointType::Revolute};
  ModelDescription d = randomTreeDescription(seed, options);
  for (size_t i = 0; i < d.joints.size(); ++i) {
    JointDescription& j = d.joints[i];
    const double angle = 0.7 * static_cast<double>(i) + 0.1 * static_cast<double>(seed);
    if (i > 0) j.parentRotation = Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
    if (j.type == JointType::Revolute) j.axes[0] = i % 2 ? Vec3::UnitZ() : Vec3(0.0, 0.0, -1.0);
    if (j.type == JointType::Prismatic) j.axes[0] = Vec3(std::cos(angle), std::sin(angle), 0.0);
  }
  return buildModel(d);
}

// The planar fast path's cross-check set: planar random trees of 9-14 bodies and the robot.
inline std::vector<NamedModel> planarModels() {
  std::vector<NamedModel> out;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    out.push_back({"planar random tree " + std::to_string(seed), planarRandomTree(seed, 8 + static_cast<int>(seed))});
  out.push_back({"planar robot", buildModel(planarRobotDescription())});
  out.push_back({"planar robot with armature", withArmature(out.back().model, 998)});
  out.push_back({"planar random tree 1 with armature", withArmature(out.front().model, 997)});
  return out;
}

// A compound pendulum: one bob of the given mass with its centre of mass `length` below a hinge
// about z at the world origin, inertia Izz about every axis through it.
inline ModelDescription pendulumDescription(double mass, double length, double Izz) {
  ModelDescription d;
  d.name = "pendulum";
  BodyDescription b;
  b.name = "bob";
  b.mass = mass;
  b.com = Vec3(0, -length, 0);
  b.inertia = Vec3(Izz, Izz, Izz).asDiagonal();
  JointDescription j;
  j.name = "pivot";
  j.type = JointType::Revolute;
  j.child = "bob";
  j.axes[0] = Vec3::UnitZ();
  d.bodies.push_back(b);
  d.joints.push_back(j);
  return d;
}

inline double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

}  // namespace stuntman::fs::testing
