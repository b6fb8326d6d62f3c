// The articulated-body algorithm of a planar model in the plane's own spatial algebra.
//
// A model is planar when every joint moves its body in the world x-y plane: revolute about z,
// prismatic along an axis in x-y, the Planar joint, Fixed; and every X_tree rotation is about z.
// Then every body frame differs from the world's by a rotation about z, every motion subspace
// has only the (ω_z, v_x, v_y) components, and the forward dynamics of those coordinates needs
// only the same components of velocities, forces and inertias (see planar_aba.cpp): ABA runs on
// 3-vectors and 3×3 inertias instead of 6 and 6×6, about a quarter of the work.
#pragma once

#include "stuntman/featherstone/external_forces.hpp"
#include "stuntman/featherstone/kinematics.hpp"

namespace stuntman::fs {

// Whether every joint and joint placement of the model is planar in the world x-y plane (exact
// zeros: axes and rotations as the model file gives them). buildModel stores it in Model::planar.
bool isPlanar(const Model& model);

// abaAfterKinematics for a planar model (model.planar) under gravity in the x-y plane; the same
// contract. The external forces' out-of-plane parts (n_x, n_y, f_z) do no work on a planar
// model and are ignored. data.a_F gets the in-plane accelerations with zero out-of-plane parts
// (unless bodyAccelerations is false: a caller that wants q̈ alone saves writing them).
void planarAbaAfterKinematics(const Model& model, Data& data, ConstVecRef tau, const BodyForces* fext,
                              VecRef qdd, bool bodyAccelerations = true);

}  // namespace stuntman::fs
