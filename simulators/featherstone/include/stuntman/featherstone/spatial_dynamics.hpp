// A 3-D model's forward dynamics on flat per-body records: ABA after the general kinematics.
//
// abaAfterKinematics (aba.cpp) reads each body's constants from several of Model's vectors and its
// working terms from several of Data's, and updates full 6×6 articulated inertias. SpatialDynamics
// runs the same three passes in the same frame F (world axes, origin at body 0's origin) with:
//   - one record of constants per body (parent, joint kind, mass, centre of mass, inertia about
//     it, armature) and one of working terms (inertia, bias force, subspace, U, D⁻¹, u, a), both
//     in the model's parents-first order;
//   - the articulated inertias updated on their lower triangle only (they are symmetric), and
//     mirrored once per body before its products;
//   - the subspaces of the rotational joints (Revolute, Rot2, Rot3, Ball: S = [s; 0] in body
//     coordinates) moved to F from their angular halves alone;
//   - a Free root solved as IA a = ^FX_i^* τ - pA for its acceleration a (S = ^FX_i is
//     square and invertible, and a Free joint has no armature), then q̈ = ^iX_F (a - a'), instead
//     of forming U, D and D⁻¹ for six columns.
// The equations are those of aba.cpp, so q̈ agrees with it up to round-off (tested to 1e-12 on
// random trees of every joint type and on the skeleton).
//
// Use: forwardKinematics (or forwardKinematicsForDynamics) on a Data of the model at the stage
// state, then accelerations(data, τ, forces) — as often as wanted on the same kinematics; or
// kinematics(q, v) directly in F (the bodies' world poses for the actuators: pose(i)), then
// accelerations(τ, forces).
// Nothing allocates after construction.
#pragma once

#include "stuntman/featherstone/model.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace stuntman::fs {

class SpatialDynamics {
 public:
  // Any model with at least one body (a planar one too, though PlanarDynamics is faster there).
  // Gravity, masses and placements are copied: a later change to the model is not seen.
  explicit SpatialDynamics(const Model& model);

  int bodyCount() const { return static_cast<int>(links_.size()); }

  // q̈ (size nv) from the kinematics in data (forwardKinematics of the same model at (q, v)), joint
  // forces τ (size nv) and external forces: body i's world [n; f] (moment about the world origin,
  // external_forces.hpp) as the six doubles at forces + i * stride, or none (nullptr).
  void accelerations(const Data& data, const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd);

  // Its own kinematics instead: the bodies' poses, velocities, subspaces and velocity-product
  // terms at (q, v) (sizes nq, nv), computed directly in F; then q̈ from them as above, as often
  // as wanted with other loads.
  void kinematics(const double* q, const double* v);
  void accelerations(const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd);

  // After kinematics (or either accelerations): body i's axes in the world (R), its origin, its
  // angular velocity and its origin's velocity, all in world coordinates.
  struct Pose {
    Mat3 R = Mat3::Identity();
    Vec3 p = Vec3::Zero(), omega = Vec3::Zero(), v = Vec3::Zero();
  };
  Pose pose(int i) const;

 private:
  // Angular: the subspace is [s; 0] in body coordinates (Revolute, Rot2, Rot3, Ball).
  // FreeRoot: a Free joint at a root. General: any other joint with DOFs (Prismatic, Planar,
  // a Free joint below another body).
  enum class Kind { Fixed, Angular, General, FreeRoot };
  struct Link {
    Kind kind = Kind::Fixed;
    JointType type = JointType::Fixed;
    int parent = -1, iq = 0, iv = 0, nv = 0;
    int iAngle = -1;                  // Revolute, Rot2, Rot3: its first angle's index in sines_
    std::array<Vec3, 3> axes;         // the joint's axes (joint frame)
    int axisIndex[3] = {-1, -1, -1};  // axes[k] = axisSign[k] e_j for j = axisIndex[k] >= 0
    double axisSign[3] = {1.0, 1.0, 1.0};
    double treeRotationRows[9] = {
        1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};  // E_T^T, row-major:
                                                       // the joint frame's axes in the parent frame
    Vec3 treeOrigin = Vec3::Zero();                    // its origin there
    bool treeRotationIdentity = true;
    bool hasChildren = false;  // else its acceleration is not needed
    double m = 0.0;
    Vec3 com = Vec3::Zero();           // body coordinates
    Mat3 inertiaAtCom = Mat3::Zero();  // body axes
    Vec3 principalMoments = Vec3::Zero();  // its diagonal
    bool principal = false;                // it is diagonal (the body axes are principal)
    double armature[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  };
  // Working terms in F (RBDA Table 7.1): IA (lower triangle kept, upper mirrored before use),
  // pA, c, a (with the -a_g offset), and per DOF column S, U = IA S, D⁻¹ (top-left nv × nv), u.
  struct Node {
    Mat3 E;  // world to body rotation (its transpose: the body's axes in the world)
    Vec3 p;  // the body's origin in the world
    Vec6 v;  // its velocity in F
    Mat6 IA;
    Vec6 pA, c, a;
    Eigen::Matrix<double, 6, 6> S, U, Dinv;
    Vec6 u;
  };

  template <int K>
  void backward(int i, const double* tau);
  template <int K>
  void forward(int i, const Vec6& aPrime, double* qdd);
  void freeRoot(int i, const Transform& X_iF, const double* tau, double* qdd);
  void solve(const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd);

  std::vector<Link> links_;
  std::vector<Node> nodes_;
  std::vector<int> angleIndex_;                   // the rotational joints' angles in q, parents first
  std::vector<double> angles_, sines_, cosines_;  // their values (scratch, one spare)
  Vec3 gravity_ = Vec3::Zero();
  Vec3 o_ = Vec3::Zero();  // F's origin (body 0's) at the last kinematics
};

}  // namespace stuntman::fs
