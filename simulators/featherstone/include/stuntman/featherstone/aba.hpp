// Forward dynamics by the articulated-body algorithm (RBDA §7.3, Table 7.1): joint accelerations
// q̈ from positions q, velocities v, joint forces τ and external body forces, in O(N).
#pragma once

#include "stuntman/featherstone/external_forces.hpp"
#include "stuntman/featherstone/kinematics.hpp"

namespace stuntman::fs {

// q̈ = FD(q, v, τ, fext). fext: one world-frame spatial force per body (external_forces.hpp), or
// nullptr for none. Sizes: q nq, v/tau/qdd nv. Also leaves the kinematics of (q, v) in data (body
// accelerations only in the internal frame F, data.a_F; call forwardKinematics with q̈ for a_i).
void aba(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, ConstVecRef tau,
         const BodyForces* fext, VecRef qdd);

// The same after forwardKinematics(model, data, q, v) was already run on this data: lets a caller
// compute loads from the kinematics (contacts, sensors) and then the dynamics without repeating
// the first pass.
// bodyAccelerations false: data.a_F may be left unwritten (a planar model's ABA does not need
// them; the others write them anyway), for a caller that wants q̈ alone.
void abaAfterKinematics(const Model& model, Data& data, ConstVecRef tau, const BodyForces* fext,
                        VecRef qdd, bool bodyAccelerations = true);

}  // namespace stuntman::fs
