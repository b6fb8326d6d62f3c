// Ankle torques a flat foot can hold: the 3D form of the robot's addAnkleTorqueWithinFoot.
//
// An ankle DOF torque T acts +T about its axis on the foot (the child). Quasi-statically the
// ground holds the foot's moment m = Σ T_i â_i (world) by moving its centre of pressure p,
// relative to the ankle on the ground, with (N p) × ŷ = −m for a vertical load N: in the foot's
// ground axes (x_f along the sole, z_f across it)
//     μ_fwd = N p·x_f = −m·z_f,     μ_lat = N p·z_f = m·x_f.
// The foot stays flat while heel + margin ≤ p·x_f ≤ toe − margin and left + margin ≤ p·z_f ≤
// right − margin (the sole of body_model.hpp); beyond, an edge lifts and S collapses to it. The
// added torques are cut so that the whole moment (servo + added) stays inside, coordinate by
// coordinate; the servo's own part is never pushed further out (a barely loaded foot gets no
// extra torque and keeps its servo's, as the planar rule). The yaw part of m is left alone
// (friction holds it). The cut moment goes back to the ankle's DOFs by least squares on their
// axes (exact for the two orthogonal axes of a rot2 ankle; the in-plane part for a hinge).
// Frames: world, y up; N·m, m.
#pragma once

#include "stuntman/biped/body_model.hpp"

namespace stuntman::biped {

// The world axes of the ankle's DOFs (flexion, inversion; the second zero for a hinge).
std::array<Vec3, 2> ankleAxes(const ModelDescription& model, const LegModel& leg, std::span<const BodyState> bodies,
                              const System& system);

// Adds (flexion, inversion) torques to the ankle of `leg`, cut to what its flat sole holds under
// the load `load` (N, the vertical ground force on that foot). margin < 0: added as they are.
// Returns the torques actually added.
std::array<double, 2> addAnkleTorquesWithinSole(const ModelDescription& model, const LegModel& leg,
                                                const System& system, ControlOutput& out,
                                                const std::array<double, 2>& torque, double load, double margin);

}  // namespace stuntman::biped
