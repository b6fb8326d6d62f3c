// The joint-limit force law of The Virtual Stuntman (Faloutsos et al. 2001, §3): an exponential
// spring with a damper that acts on a rotational DOF only while it is beyond its range.
//
// Units: q and limits in rad, q̇ in rad/s, torque in N*m (a generalized force on that DOF).
// Reusable by any controller (the supervisor keeps the limits in the paper).
#pragma once

#include "stuntman/model_description.hpp"

#include <cmath>
#include <vector>

namespace stuntman::joint_limits {

struct ExponentialSpringSettings {
  double stiffness = 10.0;  // k_s^l, N*m        (Faloutsos et al. 2001, §3: 10.0)
  double exponent = 1.0;    // k_s^e, 1/rad      (§3: 1.0)
  double damping = 10.0;    // k_d, N*m*s/rad    (§3: 10.0)
  double epsilon = 0.0;     // ε, rad: the violation below which nothing acts (not given in §3)
};

// The generalized force on a DOF at q, q̇ with range [lower, upper]:
//   (q_l - q) > ε:  τ =  k_s^l (e^{k_s^e (q_l - q)} - 1) - k_d q̇     (pushes q up)
//   (q - q_u) > ε:  τ = -k_s^l (e^{k_s^e (q - q_u)} - 1) - k_d q̇     (pushes q down)
//   otherwise       τ = 0
// (Inline: every limited DOF at every integrator stage, and nothing acts inside the range.)
inline double exponentialSpringTorque(const ExponentialSpringSettings& s, double q, double qdot, double lower,
                                      double upper) {
  if (lower - q > s.epsilon) return s.stiffness * std::expm1(s.exponent * (lower - q)) - s.damping * qdot;
  if (q - upper > s.epsilon) return -s.stiffness * std::expm1(s.exponent * (q - upper)) - s.damping * qdot;
  return 0.0;
}

// A DOF with a finite range whose position coordinate is its angle (q̇ = v): revolute, rot2, rot3
// DOFs and the rotation of a planar root. Free and ball joints (quaternions) have no such DOF.
struct LimitedDof {
  int q = 0, v = 0;  // position and velocity coordinate
  double lower = 0.0, upper = 0.0;
};

// Every limited DOF of a model, in model order. A range at or beyond ±1e8 (the model default
// ±1e9) means "no limit" and is skipped.
std::vector<LimitedDof> limitedDofs(const ModelDescription& model);

}  // namespace stuntman::joint_limits
