// Forward kinematics: poses, velocities and accelerations of every body; points on bodies and
// their Jacobians. See kinematics.cpp for the method.
//
// Frames: data.X_0[i] maps world coordinates to body i's; data.v[i] and data.a[i] are body i's
// spatial velocity and acceleration in body i's coordinates. Points, velocities and Jacobians
// returned here are in WORLD coordinates (m, m/s, m/s^2).
#pragma once

#include "stuntman/featherstone/model.hpp"

#include <Eigen/Core>

namespace stuntman::fs {

using ConstVecRef = const Eigen::Ref<const Eigen::VectorXd>&;
using VecRef = Eigen::Ref<Eigen::VectorXd>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Poses and motion subspaces (X_lambda, X_0, S) at q (size nq).
void forwardKinematics(const Model& model, Data& data, ConstVecRef q);
// ... and velocities v, velocity-product terms c at v (size nv).
void forwardKinematics(const Model& model, Data& data, ConstVecRef q, ConstVecRef v);
// The same for abaAfterKinematics and the world body states, which need X_0, S, v and c only: a
// planar model's X_lambda (read by rnea and crba alone) is left as it was. Bitwise the same X_0,
// S, v and c as forwardKinematics.
void forwardKinematicsForDynamics(const Model& model, Data& data, ConstVecRef q, ConstVecRef v);
// ... and true accelerations a (no gravity offset) at joint accelerations qdd (size nv).
void forwardKinematics(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, ConstVecRef qdd);

// World position of a point fixed on body i, given in body coordinates (after any FK).
inline Vec3 pointPosition(const Data& data, int body, const Vec3& p_body) {
  return data.X_0[body].E.transpose() * p_body + data.X_0[body].r;
}
// World velocity of that point (after FK with velocities).
Vec3 pointVelocity(const Data& data, int body, const Vec3& p_body);
// World (classical) acceleration of that point (after FK with accelerations, or rnea / aba,
// whose accelerations include the gravity offset -g: add g back for the true acceleration).
Vec3 pointAcceleration(const Data& data, int body, const Vec3& p_body);
// Spatial velocity of body i in world coordinates (about the world origin).
inline Vec6 bodyVelocityWorld(const Data& data, int body) {
  return data.X_0[body].inverseApplyMotion(data.v[body]);
}

// Point Jacobian J (3×nv, world frame) of a point fixed on body i: pointVelocity = J v. Needs FK
// with positions. J must be 3×nv; columns of joints that do not move the body are zeroed.
void pointJacobian(const Model& model, const Data& data, int body, const Vec3& p_body,
                   Eigen::Ref<Matrix3X> J);

}  // namespace stuntman::fs
