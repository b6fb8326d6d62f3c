// External forces on bodies, as the dynamics algorithms take them (rnea, aba, integrators).
//
// Convention: fext[i] is the spatial force on body i in WORLD coordinates, about the WORLD origin:
// [n_0; f] with f the force (N) and n_0 its moment about the world origin (N*m). A force f applied
// at world point p is therefore [p × f; f]; a pure torque τ is [τ; 0]. Forces on one body simply
// add. The algorithms turn them into body coordinates with ^iX_0^* (RBDA eq. 2.21).
#pragma once

#include "stuntman/featherstone/model.hpp"

namespace stuntman::fs {

// Zero every body's external force (fext must have one entry per body).
inline void clearForces(BodyForces& fext) {
  for (Vec6& f : fext) f.setZero();
}

// Add a world-frame force (N) applied at a world point (m) to body i.
inline void addWorldForceAtPoint(BodyForces& fext, int body, const Vec3& force, const Vec3& point) {
  fext[body].head<3>() += point.cross(force);
  fext[body].tail<3>() += force;
}

// Add a world-frame torque (N*m) to body i.
inline void addWorldTorque(BodyForces& fext, int body, const Vec3& torque) {
  fext[body].head<3>() += torque;
}

}  // namespace stuntman::fs
