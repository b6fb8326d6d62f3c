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

double exponentialSpringTorque(const ExponentialSpringSettings& s, double q, double qdot, double lower,
                               double upper) {
  if (lower - q > s.epsilon) return s.stiffness * std::expm1(s.exponent * (lower - q)) - s.damping * qdot;
  if (q - upper > s.epsilon) return -s.stiffness * std::expm1(s.exponent * (q - upper)) - s.damping * qdot;
  return 0.0;
}

}  // namespace stuntman::joint_limits
