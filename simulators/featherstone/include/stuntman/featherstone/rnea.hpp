// Inverse dynamics by the recursive Newton-Euler algorithm (RBDA §5.3, Table 5.1).
#pragma once

#include "stuntman/featherstone/external_forces.hpp"
#include "stuntman/featherstone/kinematics.hpp"

namespace stuntman::fs {

// τ = ID(q, v, q̈, fext): the joint forces that produce q̈ (N*m or N per DOF). fext as in aba.hpp
// (world-frame spatial forces, or nullptr). Leaves kinematics, a_i (with the -a_g offset) and the
// joint-transmitted forces f_i (body coordinates) in data.
void rnea(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, ConstVecRef qdd,
          const BodyForces* fext, VecRef tau);

// C(q, v) = ID(q, v, 0, fext): Coriolis, centrifugal and gravity forces minus external forces, so
// that H q̈ + C = τ.
void biasForces(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, const BodyForces* fext,
                VecRef C);

// G(q) = ID(q, 0, 0): gravity forces alone.
void gravityForces(const Model& model, Data& data, ConstVecRef q, VecRef G);

}  // namespace stuntman::fs
