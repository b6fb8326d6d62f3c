// The configuration manifold: integrating positions by velocities, differences of positions, and
// the tangent-space rate used by the RK4 stages. See configuration.cpp for the maths.
//
// q has model.nq coordinates and v model.nv. Vector-space joints (Revolute, Prismatic, Rot2,
// Rot3, Planar) have q̇ = v. Ball and Free hold unit quaternions (x, y, z, w) and move on SO(3)
// and SE(3) by the exponential map of their body-frame velocities (model.hpp):
//   Ball   Q ← Q ⊗ exp(h ω)               ω in child coordinates
//   Free   T ← T · Exp(h [ω; v])           T = (R(Q), p), [ω; v] the body twist
// A position is never updated by q += h v on a quaternion; quaternions are renormalised.
#pragma once

#include "stuntman/featherstone/kinematics.hpp"

namespace stuntman::fs {

// The zero configuration: zero angles and displacements, identity quaternions.
void neutralConfiguration(const Model& model, VecRef q);
Eigen::VectorXd neutralConfiguration(const Model& model);

// Renormalises every quaternion of q in place.
void normalizeConfiguration(const Model& model, VecRef q);

// qout = q ⊕ h v: positions after moving with constant velocity v for time h. qout may be q.
void integrate(const Model& model, ConstVecRef q, ConstVecRef v, double h, VecRef qout);

// dv = q1 ⊖ q0, the constant velocity that takes q0 to q1 in unit time:
// integrate(q0, dv, 1) = q1 (shortest rotation for quaternions).
void difference(const Model& model, ConstVecRef q0, ConstVecRef q1, VecRef dv);

// Rate of the tangent coordinates ξ of q(t) = q0 ⊕ ξ(t) when the body velocity is v:
// ξ̇ = dexp⁻¹_{-ξ}(v) = v + ½ ad_ξ v + 1/12 ad_ξ² v - 1/720 ad_ξ⁴ v + O(|ξ|⁶) per Ball/Free joint,
// ξ̇ = v for the others. The RK4 integrator advances ξ, which keeps it fourth order on the group.
void tangentRate(const Model& model, ConstVecRef xi, ConstVecRef v, VecRef xiDot);

}  // namespace stuntman::fs
