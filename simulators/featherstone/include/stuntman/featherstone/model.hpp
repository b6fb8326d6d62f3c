// The articulated-body model (immutable) and the working memory of its algorithms (Data).
//
// A Model is a kinematic tree of N bodies numbered 0..N-1 with parents first; body i is moved
// relative to its parent λ(i) (or the world, λ(i) = -1) by exactly one joint i with a 6×k_i motion
// subspace (no chains of massless bodies). Body i's frame sits at its joint, after the joint's
// motion; joint i's frame at zero motion is placed in the parent's frame by X_tree[i].
//
// A Data holds every buffer an algorithm writes, sized once by Data(model): algorithms never
// allocate. A Model may be shared by several Data evaluating different states concurrently.
//
// Coordinates of each joint type (q: positions, v: velocities, all in the joint frame):
//   Fixed      nq 0  nv 0
//   Revolute   nq 1  nv 1  angle about axes[0], rad
//   Prismatic  nq 1  nv 1  displacement along axes[0], m
//   Rot2       nq 2  nv 2  intrinsic angles: rotate about axes[0], then about the moved axes[1]
//   Rot3       nq 3  nv 3  same with axes[2]; v = angle rates (q̇ = v)
//   Ball       nq 4  nv 3  unit quaternion (x, y, z, w: Eigen's coefficient order) of the child
//                          relative to the joint frame; v = angular velocity in CHILD coordinates
//   Planar     nq 3  nv 3  (x, y, θ): translate along the joint frame's x and y, then rotate θ
//                          about its z; q̇ = v
//   Free       nq 7  nv 6  (p, quaternion x y z w): child origin p in PARENT coordinates and
//                          orientation; v = the child's spatial velocity in CHILD coordinates
//                          [ω; v_origin] (body twist). Positions integrate on SE(3) by the
//                          exponential map (see configuration.hpp).
// With this choice the motion subspaces of Ball and Free are constant ([1; 0] and 1_6) and
// their velocity-product terms c_J vanish.
#pragma once

#include "stuntman/featherstone/spatial.hpp"
#include "stuntman/model_description.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace stuntman::fs {

// The joint types of the neutral model description (Fixed, Revolute, Prismatic, Rot2, Rot3, Ball,
// Planar, Free).
using JointType = stuntman::JointType;

// Velocity DOFs and position coordinates of a joint type.
int dofCount(JointType type);
int positionCount(JointType type);
const char* typeName(JointType type);

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
// Per-body external forces; see aba.hpp for their frame.
using BodyForces = std::vector<Vec6>;

// One joint: its type, where its coordinates live in q and v, and its axes (unit, joint frame).
struct Joint {
  JointType type = JointType::Fixed;
  int idxQ = 0, idxV = 0;  // first position / velocity coordinate
  int nq = 0, nv = 0;
  std::array<Vec3, 3> axes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  bool treeRotationIdentity = true;  // X_tree has no rotation (saves a 3×3 product per body)
};

struct Model {
  int nBodies = 0;
  int nq = 0, nv = 0;
  std::vector<int> parent;            // λ(i), -1 for the world
  std::vector<Joint> joints;          // joint i moves body i
  std::vector<Transform> X_tree;      // ^{joint i frame} X_{λ(i)}: joint frame in parent frame
  std::vector<Inertia> I;             // body inertia in body coordinates
  std::vector<Vec3> com;              // centre of mass in body coordinates (derived from I)
  std::vector<Mat3> inertiaAtCom;     // rotational inertia about it, body axes (derived from I)
  std::vector<Mat3> inertiaAtComInverse;  // its inverse (a free body's ABA solves with it each call)
  std::vector<std::string> bodyNames, jointNames;
  std::vector<std::string> dofNames;  // one per velocity coordinate
  Vec3 gravity{0.0, -9.81, 0.0};      // world frame, m/s^2 (y-up)
  double totalMass = 0.0;             // kg
  // Per velocity coordinate: the armature added to the joint-space inertia's diagonal (the DOFs'
  // DofDescription::armature; zero for an unactuated root). The dynamics are then those of the
  // Lagrangian with kinetic energy T_bodies + ½ vᵀ diag(armature) v: energy is conserved, and so
  // is the bodies' momentum in flight (the term depends on joint velocities only).
  Eigen::VectorXd armature;
  bool hasArmature = false;
  // Every joint moves in the world x-y plane (planar_aba.hpp; set by buildModel): ABA then runs
  // in the plane's 3-D algebra.
  bool planar = false;

  // Body index of a name; -1 if absent.
  int bodyIndex(const std::string& name) const;
  // The body whose joint owns velocity coordinate k (or position coordinate, for the Q form).
  int bodyOfVelocity(int k) const;
  int bodyOfPosition(int k) const;
};

// Working memory of the algorithms. Fields are public so that callers (contact, sensors) can read
// poses and velocities; each group says which algorithm fills it.
struct Data {
  explicit Data(const Model& model);

  // forwardKinematics (and every algorithm that starts with it):
  std::vector<Transform> X_lambda;  // ^i X_λ(i) = X_J X_tree
  std::vector<Transform> X_0;       // ^i X_0: world to body i. Orientation R_0i = E^T, origin r
  Matrix6X S;                       // motion subspaces in body coordinates, columns idxV..idxV+nv
  std::vector<Vec6> v;              // spatial velocity of body i, body coordinates
  std::vector<Vec6> c;              // velocity-product acceleration c_J + v_i × v_J
  std::vector<Vec6> a;              // spatial acceleration (rnea; forwardKinematics with qdd)

  // aba, in coordinates F: world axes, origin at body 0's origin (see aba.cpp): subspaces,
  // velocity-product terms, articulated inertias, bias forces and the joint-space terms of
  // RBDA Table 7.1.
  Matrix6X S_F;
  std::vector<Vec6> c_F;
  std::vector<Mat6> IA;
  std::vector<Vec6> pA;
  Matrix6X U;               // U_i = IA_i S_i, columns like S
  std::vector<Mat6> Dinv;   // D_i^{-1}, top-left nv_i × nv_i block
  Eigen::VectorXd u;        // u_i = τ_i - S_i^T pA_i
  std::vector<Vec6> a_F;    // body accelerations in F, with the -a_g offset
  // The same in F's x-y plane for a planar model (planar_aba.cpp): [ω_z; v_x; v_y] motions,
  // [n_z; f_x; f_y] forces, 3×3 inertias; Dinv_P in the top-left nv_i × nv_i block.
  Eigen::Matrix3Xd S_P, U_P;
  std::vector<Vec3> c_P, pA_P, a_P;
  std::vector<Mat3> IA_P, Dinv_P;

  // rnea: body forces; crba: composite inertias and the joint-space inertia.
  std::vector<Vec6> f;
  std::vector<Inertia> Ic;
  Eigen::MatrixXd H;

  // A zero velocity vector (for algorithms evaluated at rest).
  Eigen::VectorXd zeroV;
};

// Orientation (body axes in world coordinates) and origin of body i after forwardKinematics.
inline Mat3 bodyRotation(const Data& data, int i) { return data.X_0[i].E.transpose(); }
inline Vec3 bodyPosition(const Data& data, int i) { return data.X_0[i].r; }

}  // namespace stuntman::fs
