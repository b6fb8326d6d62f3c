// Trees built in code, for tests and benchmarks until the real character files exist:
// random trees with every joint type, a 16-DOF planar robot and a 37-DOF skeleton.
#pragma once

#include "stuntman/featherstone/model.hpp"
#include "stuntman/model_description.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace stuntman::fs {

struct RandomTreeOptions {
  int bodies = 16;
  // Root joint type; unset = Free. Later joints cycle through every type (Fixed included) in a
  // seed-dependent order, so a tree of 9 or more bodies has them all.
  std::optional<JointType> rootType;
  // Parent of body i is drawn from the previous `maxBranchBack` bodies (1 = a chain).
  int maxBranchBack = 4;
  // Types of the non-root joints, cycled through; empty = every type.
  std::vector<JointType> jointTypes;
};

// A random tree: random placements, axes and physically valid inertias (triangle inequality).
ModelDescription randomTreeDescription(std::uint64_t seed, const RandomTreeOptions& options = {});
Model makeRandomTree(std::uint64_t seed, const RandomTreeOptions& options = {});

// A random valid configuration (unit quaternions, angles in ±angleRange) and velocity.
void randomConfiguration(const Model& model, std::uint64_t seed, Eigen::VectorXd& q, double angleRange = 1.0);
void randomVector(std::uint64_t seed, Eigen::VectorXd& x, double range = 1.0);

// The 16-DOF planar robot: pelvis on a planar root (x, y, θ in the world x-y plane) and 13
// hinges about z: waist (pelvis-abdomen), back (abdomen-thorax), neck (thorax-head), shoulder
// and elbow of each arm, hip, knee and ankle of each leg. 14 bodies.
ModelDescription planarRobotDescription();

// The 37-DOF skeleton: a free pelvis and 31 rotational DOFs over 16 bodies: lumbar Rot3,
// thoracic Revolute, neck Rot3, shoulders Rot3, elbows Revolute, wrists Rot2, hips Rot3, knees
// Revolute, ankles Rot2. Total mass 89.57 kg.
ModelDescription skeletonDescription();

}  // namespace stuntman::fs
