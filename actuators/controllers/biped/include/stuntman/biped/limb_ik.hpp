// Inverse kinematics of a leg (hip, knee, ankle) and an arm (shoulder, elbow), closed form, on the
// model's own joint offsets and axes (body_model.hpp).
//
// Leg (Kajita et al., Introduction to Humanoid Robotics, 2014, §2.5: the leg from the foot up).
// Chain pelvis → hip (rot3 or revolute, at h in the pelvis frame) → thigh → knee (revolute about
// k̂, at k in the thigh frame) → shank → ankle (rot2 or revolute: a0 then a1, at a in the shank
// frame) → foot. Asked for the ankle at A with the foot frame at R_f (world) and the pelvis at
// (p_p, R_p):
//   1. r = R_f^T (H − A), H = p_p + R_p h: the hip seen from the foot. |r| = |R_k^T k + a|, so
//      with k, a ⟂ k̂:  (k·a) cos θ + (k·(k̂ × a)) sin θ = (|r|² − |k|² − |a|²) / 2  gives the
//      knee θ (the root inside the knee's range).
//   2. s = −r must satisfy (Rot(a1, q1) s) ⟂ a0 (a0 ∥ k̂: the flexion axes are parallel), so
//      tan q1 = (s·a0) / (s·(a1 × a0)) (the root with |q1| ≤ π/2), then q0 is the angle about a0
//      from u = Rot(a1, q1) s to w = R_k^T k + a.
//   3. The thigh: R_thigh = R_f E_ankle^T R_k^T, and the hip's own map
//      E_hip = Q_h^T R_p^T R_thigh (Q_h the hip joint's parentRotation), whose angles
//      joint_angles.hpp gives.
// A target out of reach gives the straightest (or most folded) leg toward it; `reached` says so.
// A revolute hip or ankle (the planar robot) makes the part of the rotation about its own axis.
//
// Arm: chain trunk → shoulder (rot3, at s in the trunk frame) → upper arm → elbow (revolute about
// ê, at e) → forearm → wrist at f. The elbow angle from |W − S| as the knee above; the shoulder
// rotation maps the arm's own frame {v̂, ê-plane} onto the target's {d̂, the elbow direction}:
// v = e + Rot(ê, θ) f is the shoulder → wrist vector of the bent arm in the upper-arm frame, and
// the elbow is put on the side of `elbowHint` (world, need not be unit or normal to d).
// Angles are clamped to the joints' ranges afterwards (then `reached` is false).
// Frames: world, y up, m, rad.
#pragma once

#include "stuntman/biped/body_model.hpp"

#include <array>

namespace stuntman::biped {

struct LegAngles3 {
  std::array<double, 3> hip{0, 0, 0};  // flex, abd, twist (only [0] for a revolute hip)
  double knee = 0.0;
  std::array<double, 2> ankle{0, 0};  // flex, inversion
  bool reached = true;                // the target was within reach and the angles in range
};

struct ArmAngles {
  std::array<double, 3> shoulder{0, 0, 0};
  double elbow = 0.0;
  bool reached = true;
};

// Throws Error when the leg is not of the shape the method needs (parallel knee and ankle flexion
// axes, segments normal to them); controllers call this once in setup.
void checkLegIk(const ModelDescription& model, const LegModel& leg);
LegAngles3 solveLeg(const ModelDescription& model, const LegModel& leg, const BodyState& pelvis, const Vec3& ankle,
                    const Mat3& footRotation);

// The shoulder's parent frame is the pose of `arm.trunk`.
ArmAngles solveArm(const ModelDescription& model, const ArmModel& arm, const BodyState& trunk, const Vec3& wrist,
                   const Vec3& elbowHint);

// Writes a leg's or an arm's angles as PD targets (the channels the model has).
void setLegTargets(ControlOutput& out, const LegModel& leg, const LegAngles3& a);
void setArmTargets(ControlOutput& out, const ArmModel& arm, const ArmAngles& a);

}  // namespace stuntman::biped
