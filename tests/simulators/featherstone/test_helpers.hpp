// Shared fixtures of the featherstone tests: the trees every cross-check runs on.
#pragma once

#include "stuntman/featherstone/featherstone.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace stuntman::fs::testing {

struct NamedModel {
  std::string name;
  Model model;
};

// Random trees with every joint type and several root types, plus the two code-built characters.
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
    }
  }
  out.push_back({"planar robot", buildModel(planarRobotDescription())});
  out.push_back({"skeleton", buildModel(skeletonDescription())});
  return out;
}

inline double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

}  // namespace stuntman::fs::testing
