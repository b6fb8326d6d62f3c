// A planar model's forward dynamics end to end on flat arrays: kinematics and ABA in the plane.
//
// planar_aba.hpp runs ABA in the plane's 3-D algebra after the general forwardKinematics (6-D
// body-coordinate poses, subspaces and velocities, moved to F in ABA's first pass). A simulator
// that wants q̈ and the bodies' world poses alone can skip those: PlanarDynamics keeps, per body,
// its constants (parent, joint, placement, mass) in one record, computes the kinematics directly
// in F (world axes, origin at body 0's origin) and runs the three passes on scalars, the
// articulated inertias as their six distinct entries. The same equations as planar_aba.cpp
// (RBDA §2.16 and Table 7.1), so the same q̈ up to round-off, in about a third of the
// instructions on the robot.
//
// Use: kinematics(q, v) at the stage state; read the poses (for the actuators); then
// accelerations(τ, forces) — as often as wanted on the same kinematics, with other loads.
// Nothing allocates after construction.
#pragma once

#include "stuntman/featherstone/model.hpp"

#include <cstddef>
#include <vector>

namespace stuntman::fs {

class PlanarDynamics {
 public:
  // The model must be planar (Model::planar) and its gravity in the x-y plane; otherwise
  // std::invalid_argument. Gravity, masses and placements are copied: a later change to the
  // model is not seen.
  explicit PlanarDynamics(const Model& model);

  int bodyCount() const { return static_cast<int>(links_.size()); }

  // The bodies' poses, velocities, subspaces and velocity-product terms at (q, v) (sizes nq, nv
  // of the model).
  void kinematics(const double* q, const double* v);
  // q̈ (size nv) for joint forces τ and external forces: body i's world [n; f] (moment about the
  // world origin) as the six doubles at forces + i * stride, or none (nullptr). Their out-of-plane
  // parts do no work on a planar model and are ignored.
  void accelerations(const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd);

  // After kinematics: body i's rotation about z as (cos θ, sin θ), its origin in the world, its
  // angular velocity about z and its origin's world velocity (x, y; z is zero); all of them at once
  // in a Pose.
  struct Pose {
    double c = 1.0, s = 0.0;
    Vec3 p = Vec3::Zero();
    double w = 0.0;
    Vec3 v = Vec3::Zero();
  };
  Pose pose(int i) const {
    // v_F is the velocity of the body's point at o: the origin's is v_F + ω ẑ × (p - o).
    const Node& n = node(i);
    const double rx = n.x - ox_, ry = n.y - oy_;
    return Pose{n.c, n.s, Vec3(n.x, n.y, n.z), n.w, Vec3(n.vx - n.w * ry, n.vy + n.w * rx, 0.0)};
  }
  double cosine(int i) const { return node(i).c; }
  double sine(int i) const { return node(i).s; }
  Vec3 position(int i) const { return Vec3(node(i).x, node(i).y, node(i).z); }
  double angularVelocity(int i) const { return node(i).w; }
  Vec3 originVelocity(int i) const { return pose(i).v; }

 private:
  enum class Kind { Fixed, Revolute, Prismatic, Planar };
  // A body's constants.
  struct Link {
    Kind kind = Kind::Fixed;
    int body = 0;                      // the model's index of the body
    int parent = -1, iq = 0, iv = 0;   // parent: its slot
    int iAngle = -1;                   // q index of the joint's rotation angle (revolute, planar)
    double ax = 0.0, ay = 0.0;         // prismatic axis in the joint frame; revolute: ay = ±1 (about ±z)
    double tc = 1.0, ts = 0.0;         // placement rotation Rz(φ): cos φ, sin φ
    double tx = 0.0, ty = 0.0, tz = 0.0;  // placement origin in the parent frame
    double m = 0.0, comX = 0.0, comY = 0.0, izz = 0.0;  // mass, centre of mass (body frame), I_zz about it
    double armature[3] = {0.0, 0.0, 0.0};
  };
  // A body's state at the last kinematics and its ABA terms. Motions [ω; v_x; v_y] and forces
  // [n; f_x; f_y] in F; a symmetric 3×3 as (00, 01, 02, 11, 12, 22).
  struct Node {
    double sq = 0.0, cq = 1.0;  // the joint's rotation: sin and cos of its angle (about +z)
    double c = 1.0, s = 0.0, x = 0.0, y = 0.0, z = 0.0;  // world pose
    double w = 0.0, vx = 0.0, vy = 0.0;                  // velocity
    double cx = 0.0, cy = 0.0;    // velocity-product acceleration (its angular part is zero)
    double S[9] = {};             // subspace columns (3 each)
    double A[6] = {};             // articulated inertia
    double p[3] = {};             // articulated bias force
    double U[9] = {};             // U = A S, columns
    double Dinv[9] = {};          // D⁻¹ (1×1 or 3×3, column-major)
    double u[3] = {};
    double a[3] = {};             // acceleration (with the -a_g offset)
  };

  const Node& node(int i) const { return nodes_[static_cast<size_t>(slot_[static_cast<size_t>(i)])]; }
  void jointTerms(int i, const double* tau);
  void toParent(int i);
  void backwardPlanar(int i, const double* tau);

  std::vector<Link> links_;
  std::vector<Node> nodes_;
  std::vector<int> slot_;    // where the model's body i is in links_ and nodes_ (by depth: constructor)
  std::vector<int> levels_;  // where each depth starts there, and its end
  std::vector<int> rotating_;  // the slots whose joint rotates their body
  std::vector<double> angles_, sines_, cosines_;  // their angles (scratch, one spare)
  double ox_ = 0.0, oy_ = 0.0;  // F's origin
  double gx_ = 0.0, gy_ = 0.0;  // gravity
};

}  // namespace stuntman::fs
