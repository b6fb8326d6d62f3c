// Penalty contact: the force laws of a contact point against a solid.
//
// Reference: the van de Panne lab's penalty ground (Laszlo, MASc thesis, Toronto, §2.4.1) and
// IHMC's LinearStickSlipGroundContactModel, as summarised in biomechanics-and-control.md §4d.
//
// Notation (world frame): d penetration depth (m, > 0 inside), n unit normal out of the solid,
// v velocity of the body's material point, v_n = v·n, v_t = v - v_n n, A the anchor (the surface
// point where the contact started), δ = tangential part of (p - A), mu the friction coefficient.
//
//   normal     F_n = max(0, k_n d - c_n v_n)
//     The clamp makes the contact push only: when the point rises fast (v_n > k_n d / c_n) the
//     damper would pull the body down, i.e. resist lift-off; it is cut to zero instead.
//   tangent    F_t* = -k_t δ - c_t v_t                     (trial, a spring-damper to the anchor)
//              F_t  = F_t*                   if |F_t*| <= mu F_n        (stick)
//                   = mu F_n F_t*/|F_t*|     otherwise                   (slip, Coulomb)
//   anchor     after each step, on the committed state, if the trial force is outside the cone
//              the anchor moves along the slip so that |k_t δ| = mu F_n: the spring then holds the
//              kinetic friction by itself and the point re-sticks as soon as it slows down, instead
//              of jumping to δ = 0 (Laszlo's "anchor directly above the point"), which would drop
//              friction to the damper alone for a step and chatter.
// The cone scaling is applied at every integrator stage as well, so |F_t| <= mu F_n always holds;
// a sliding body therefore decelerates at exactly mu g on level ground.
#include "penalty_contact.hpp"

#include <algorithm>

namespace stuntman::contact {

// normalForce and frictionForce are inline in penalty_contact.hpp.

Vec3 slideElongation(const PenaltyContactSettings& s, const Vec3& elongation, const Vec3& tangentVelocity,
                     double normalForceN, bool& sliding) {
  const Vec3 trial = -s.tangentStiffness * elongation - s.tangentDamping * tangentVelocity;
  const double limit = s.friction * std::max(0.0, normalForceN);
  const double magnitude = trial.norm();
  sliding = magnitude > limit;
  if (!sliding) return elongation;
  if (magnitude <= 0.0) return Vec3::Zero();
  // The spring alone at the cone, along the trial force: -k_t δ' = mu F_n F*/|F*|.
  return -(limit / (s.tangentStiffness * magnitude)) * trial;
}

}  // namespace stuntman::contact
