// Exponential joint-limit springs, Faloutsos, van de Panne & Terzopoulos, "The Virtual Stuntman"
// (2001), §3:
//   if (q_i^l - q_i) > ε then f_i^l = k_s^l (e^{k_s^e (q_i^l - q_i)} - 1) - k_d q̇_i
//   if (q_i - q_i^u) > ε then f_i^u = k_s^l (e^{k_s^e (q_i - q_i^u)} - 1) - k_d q̇_i
// with k_s^l = 10, k_s^e = 1, k_d = 10, angles in radians.
//
// Sign of the upper-limit spring: the paper prints both springs with the same sign, which would
// push a DOF past its upper limit further out. A restoring force must push q down there, so the
// spring term is negated: f_i^u = -k_s^l (e^{k_s^e (q_i - q_i^u)} - 1) - k_d q̇_i. The damper
// keeps the paper's -k_d q̇ on both sides (it opposes the motion, whichever way), and like the
// spring it acts only while the limit is violated by more than ε.
//
// The spring term starts at k_s^l (e^{k_s^e ε} - 1) when the violation reaches ε (zero for ε = 0)
// and grows like k_s^l k_s^e x for small violations x, then exponentially.
#include "exponential_spring.hpp"

#include <cmath>

namespace stuntman::joint_limits {

constexpr double kUnlimited = 1e8;

std::vector<LimitedDof> limitedDofs(const ModelDescription& m) {
  std::vector<LimitedDof> out;
  int qIndex = 0;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const JointDescription& joint = m.joints[j];
    const int vIndex = m.dofOffset(static_cast<int>(j));
    int first = 0, count = 0;  // the rotational DOFs of this joint with q̇ = v
    switch (joint.type) {
      case JointType::Revolute: count = 1; break;
      case JointType::Rot2: count = 2; break;
      case JointType::Rot3: count = 3; break;
      case JointType::Planar: first = 2; count = 1; break;
      default: break;
    }
    for (int k = first; k < first + count; ++k) {
      const DofDescription& d = joint.dofs[static_cast<size_t>(k)];
      if (d.lower <= -kUnlimited && d.upper >= kUnlimited) continue;
      out.push_back({qIndex + k, vIndex + k, d.lower, d.upper});
    }
    qIndex += jointPositionCount(joint.type);
  }
  return out;
}

}  // namespace stuntman::joint_limits
