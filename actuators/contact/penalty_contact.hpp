// Penalty contact laws shared by the ground contact and the collision actuators: a spring-damper
// along the normal that never pulls, and a tangential spring-damper to an anchor limited by the
// Coulomb cone (stick-slip). See penalty_contact.cpp for the laws and docs/contact.md for the
// choice of the default constants.
//
// Frames and units: world frame, SI. `penetration` d >= 0 is how deep a point is inside the other
// solid (m); the normal n points out of that solid towards the body; velocities are of the body's
// material point relative to the other solid (m/s); forces act on the body (N).
#pragma once

#include "stuntman/model_description.hpp"

#include <algorithm>

namespace stuntman::contact {

// The constants of one contact model (Box2D-style Def struct: the defaults are the documented ones).
struct PenaltyContactSettings {
  // k_n, c_n: 1e5 N/m and 300 N*s/m keep explicit RK4 stable down to an effective point mass of
  // 0.1 kg at the world's 0.5 ms step (dt_max 1.06 ms, rk4dt.py; docs/contact.md), with 2.2 mm of
  // sink per 220 N (a quarter of an 89.6 kg body on two two-point feet).
  double normalStiffness = 1e5;   // N/m
  double normalDamping = 300.0;   // N*s/m
  // k_t, c_t: the anchor spring; k_t ~ k_n, c_t ~ c_n (biomechanics-and-control.md §4d).
  double tangentStiffness = 1e5;  // N/m
  double tangentDamping = 300.0;  // N*s/m
  // mu: 0.6, the ground of the paper's rising controllers (Faloutsos et al. 2001, §4.2.4).
  double friction = 0.6;
};

// F_n = max(0, k_n d - c_n v_n), v_n = v·n (> 0 separating). Zero when d <= 0.
// (Inline, like frictionForce: both are evaluated per contact at every integrator stage.)
inline double normalForce(const PenaltyContactSettings& s, double penetration, double normalVelocity) {
  if (penetration <= 0.0) return 0.0;
  return std::max(0.0, s.normalStiffness * penetration - s.normalDamping * normalVelocity);
}

struct FrictionForce {
  Vec3 force = Vec3::Zero();  // tangential, N
  bool sliding = false;       // the trial force was outside the cone and was scaled onto it
};

// F_t = -k_t δ - c_t v_t, scaled onto the cone |F_t| <= mu F_n when outside it. δ is the tangential
// elongation of the anchor spring (material point minus anchor, m), v_t the tangential velocity.
inline FrictionForce frictionForce(const PenaltyContactSettings& s, const Vec3& elongation,
                                   const Vec3& tangentVelocity, double normalForceN) {
  FrictionForce f;
  const Vec3 trial = -s.tangentStiffness * elongation - s.tangentDamping * tangentVelocity;
  const double limit = s.friction * std::max(0.0, normalForceN);
  const double magnitude = trial.norm();
  if (magnitude <= limit) {
    f.force = trial;
    return f;
  }
  f.force = magnitude > 0.0 ? Vec3(trial * (limit / magnitude)) : Vec3::Zero();
  f.sliding = true;
  return f;
}

// The stick-slip rule, on the committed state: when the trial force -k_t δ - c_t v_t leaves the
// cone, the anchor slides so that the spring alone pulls with mu F_n along the trial force; returns
// the new elongation (unchanged while sticking). `sliding` tells which.
Vec3 slideElongation(const PenaltyContactSettings& s, const Vec3& elongation, const Vec3& tangentVelocity,
                     double normalForce, bool& sliding);

// Removes the component of v along the unit normal n.
inline Vec3 tangential(const Vec3& v, const Vec3& n) { return v - v.dot(n) * n; }

}  // namespace stuntman::contact
