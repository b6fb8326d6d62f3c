// A joint's angles from the rotation it must make: the inverse of the model's joint maps
// (sensors.cpp poseBodies, docs/model_format.md)
//   revolute  E = Rot(a0, q0)
//   rot2      E = Rot(a0, q0) Rot(a1, q1)
//   rot3      E = Rot(a0, q0) Rot(a1, q1) Rot(a2, q2)         (intrinsic, axes in the joint frame)
// for mutually orthogonal unit axes (every joint of both characters). Method: in the basis
// B = [a0 a1 a2] the map is the XYZ Tait–Bryan sequence, B^T E B = Rx(σq0) Ry(σq1) Rz(σq2) with
// σ = det B (a left-handed basis reverses every angle: for an improper orthogonal M,
// M Rot(a, q) M^T = Rot(M a, −q)), whose angles are
//   q1 = asin(M02),  q0 = atan2(−M12, M22),  q2 = atan2(−M01, M00).
// A rot2 or revolute joint keeps the first angles of that sequence for the axes it has, completed
// to a basis by a0 × a1 (a0 and some perpendicular): the part of E it cannot make is dropped.
#pragma once

#include "stuntman/model_description.hpp"

#include <array>

namespace stuntman::biped {

// Rot(axis, angle) for a unit (or any non-zero) axis.
Mat3 axisRotation(const Vec3& axis, double angle);
// The joint map E(q) of `joint` (its first jointDofCount angles of q).
Mat3 jointRotation(const JointDescription& joint, const std::array<double, 3>& q);
// The angles whose joint map is nearest E (exact when E is reachable; gimbal lock at q1 = ±π/2
// gives q2 = 0). Throws Error for a joint whose axes are not orthogonal or that does not rotate.
std::array<double, 3> jointAngles(const JointDescription& joint, const Mat3& E);

}  // namespace stuntman::biped
