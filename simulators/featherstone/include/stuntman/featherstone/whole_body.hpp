// Whole-body quantities: centre of mass, energies, spatial momentum. All read the kinematics left
// in data by forwardKinematics (positions; velocities where they say so). World frame, SI units.
#pragma once

#include "stuntman/featherstone/kinematics.hpp"
#include "stuntman/featherstone/model.hpp"

namespace stuntman::fs {

// Centre of mass of the whole tree, m (needs positions).
Vec3 centreOfMass(const Model& model, const Data& data);
// Its velocity, m/s (needs velocities).
Vec3 centreOfMassVelocity(const Model& model, const Data& data);
// Σ ½ v_i^T I_i v_i + ½ vᵀ diag(armature) v, J (needs velocities; v: the joint velocities the
// kinematics were computed with, for the armature's term).
double kineticEnergy(const Model& model, const Data& data, ConstVecRef v);
// -Σ m_i g·c_i with c_i the body's world centre of mass, J; zero at the world origin (positions).
double potentialEnergy(const Model& model, const Data& data);
// Σ ^0X_i^* I_i v_i: spatial momentum [angular about the world origin; linear], world coordinates
// (needs velocities). Conserved without gravity and external forces.
Vec6 spatialMomentum(const Model& model, const Data& data);

}  // namespace stuntman::fs
