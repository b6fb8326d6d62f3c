// The biped toolkit's sagittal plane: a biped's flexion DOFs resolved from its model (Biped), the
// two-link leg IK with the sole flat, the ankle strategy in COM form, SIMBICON's torso law and the
// ankle torque within a flat foot — the robot's stepping and crouching controllers (protective_step,
// walk, fall, double_stance_to_crouch, sit_to_crouch, kneel_to_crouch, the pose controllers'
// feedback) and crouch_to_stand, which both characters run. Header only, compiled into each plugin;
// tested in tests/actuators/controllers/biped/sagittal_biped_test.cpp.
//
// Conventions (docs/model_format.md): the planar robot faces +x, y is up, every hinge turns about
// ±z. Angles below are world pitch angles, counter-clockwise about +z (a forward lean of an
// upright segment is negative), with the model's DOF signs:
//   pelvis  θp                  (root.pitch)
//   thigh   θp − hip            hip flexion is negative: a thigh swung forward has θ > 0
//   shank   θp − hip − knee     knee flexion is positive
//   foot    θp − hip − knee + ankle   (0: flat; ankle dorsiflexion is positive)
//   trunk   θp − waist          waist forward bend is positive
// A DOF torque τ acts +τ about the joint axis on the child and −τ on the parent. So a hip torque
// τ pitches the pelvis by +τ (counter-clockwise, backwards) and an ankle torque τ pitches the
// shank, and the body above it, forwards by τ.
#pragma once

#include "stuntman/biped/body_model.hpp"
#include "stuntman/biped/min_jerk.hpp"
#include "stuntman/controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace stuntman::biped {

constexpr double kG = 9.81;

// One actuated DOF: its output channel and its coordinates in System::q, System::v.
struct Dof {
  int ch = -1, q = -1, v = -1;
  bool ok() const { return ch >= 0; }
};

struct Leg {
  Dof hip, knee, ankle;
  int foot = -1;  // body index
  BodyGroup group = BodyGroup::LeftFoot;
};

enum Side { kLeft = 0, kRight = 1 };
inline int other(int side) { return 1 - side; }

inline double lerp(double a, double b, double s) { return a + (b - a) * s; }

class Biped {
 public:
  std::array<Leg, 2> leg;
  Dof waist, back, neck;
  std::array<Dof, 2> shoulder, elbow;
  int pelvis = 0;
  double mass = 0.0, footMass = 0.0;
  // The leg's geometry from the model (biped toolkit, body_model.hpp), m: thigh and shank lengths,
  // the sole's depth below the ankle and its heel and toe reach ahead of it (heel < 0 < toe).
  double thigh = 0.0, shank = 0.0, soleDepth = 0.0, heel = 0.0, toe = 0.0;

  // Resolves the robot's sagittal DOFs; throws Error naming a missing one.
  void resolve(const ModelDescription& m, const ControlOutput& out) {
    auto dof = [&](const char* name, bool required) {
      Dof d;
      d.ch = out.find(name);
      if (d.ch < 0) {
        if (required) throw Error(std::string("planar biped: the model has no DOF '") + name + "'");
        return d;
      }
      d.q = out[static_cast<size_t>(d.ch)].q;
      d.v = out[static_cast<size_t>(d.ch)].v;
      return d;
    };
    const char* sides[2] = {"l", "r"};
    for (int s = 0; s < 2; ++s) {
      const std::string x = sides[s];
      leg[s].hip = dof(("hip_" + x + ".flex").c_str(), true);
      leg[s].knee = dof(("knee_" + x + ".flex").c_str(), true);
      leg[s].ankle = dof(("ankle_" + x + ".flex").c_str(), true);
      leg[s].foot = m.bodyIndex("foot_" + x);
      if (leg[s].foot < 0) throw Error("planar biped: the model has no body 'foot_" + x + "'");
      leg[s].group = s == kLeft ? BodyGroup::LeftFoot : BodyGroup::RightFoot;
      shoulder[s] = dof(("shoulder_" + x + ".flex").c_str(), false);
      elbow[s] = dof(("elbow_" + x + ".flex").c_str(), false);
    }
    waist = dof("waist.flex", true);
    back = dof("back.flex", false);
    neck = dof("neck.flex", false);
    pelvis = std::max(0, m.bodyIndex("pelvis"));
    mass = m.totalMass();
    footMass = m.bodies[static_cast<size_t>(leg[0].foot)].mass + m.bodies[static_cast<size_t>(leg[1].foot)].mass;
    const BodyModel body = BodyModel::fromModel(m, out);
    const LegModel& left = body.leg[0];
    thigh = left.thighLength, shank = left.shankLength;
    soleDepth = left.sole.depth, heel = left.sole.heel, toe = left.sole.toe;
  }
  // The toe on the sole, in the foot frame.
  Vec3 toePoint() const { return {toe, -soleDepth, 0.0}; }

  static double q(const ControlContext& c, Dof d) { return d.q >= 0 ? c.system.q[d.q] : 0.0; }
  static double qd(const ControlContext& c, Dof d) { return d.v >= 0 ? c.system.v[d.v] : 0.0; }

  // Pelvis world pitch θp (counter-clockwise, rad) and its rate.
  double pitch(const ControlContext& c) const {
    const Mat3& R = body(c, pelvis).R;
    return std::atan2(R(1, 0), R(0, 0));
  }
  double pitchRate(const ControlContext& c) const { return body(c, pelvis).omega.z(); }

  // The ankle (the foot frame origin) of a leg, world.
  Vec3 ankle(const ControlContext& c, int side) const { return body(c, leg[side].foot).p; }
  bool footDown(const ControlContext& c, int side) const { return c.sensors.contact(leg[side].group).active; }
  // Foot sole pitch (0 flat), rad.
  double footPitch(const ControlContext& c, int side) const {
    const Mat3& R = body(c, leg[side].foot).R;
    return std::atan2(R(1, 0), R(0, 0));
  }

  static const BodyState& body(const ControlContext& c, int b) { return c.system.bodies[static_cast<size_t>(b)]; }
};

constexpr double kPi = 3.14159265358979323846;

struct LegAngles {
  double hip = 0.0, knee = 0.0, ankle = 0.0;
};

// PD targets of one leg's hip, knee and ankle flexion (side 0 left, 1 right).
inline void setLegTargets(ControlOutput& out, const Biped& b, int side, const LegAngles& a) {
  out.setTarget(static_cast<size_t>(b.leg[side].hip.ch), a.hip);
  out.setTarget(static_cast<size_t>(b.leg[side].knee.ch), a.knee);
  out.setTarget(static_cast<size_t>(b.leg[side].ankle.ch), a.ankle);
}

// Two-link IK of the sagittal leg: the joint angles that put the ankle at d = A − H from the hip
// joint H (world, m) with the pelvis at pitch θp and the sole flat. L = |d|,
//   knee k = π − acos((lt² + ls² − L²) / (2 lt ls)),  thigh φ = atan2(d_x, −d_y) + atan2(ls sin k, lt + ls cos k),
//   hip = θp − φ, ankle = hip + knee − θp.
// L is clamped to [0.2 m, lt + ls − 1 mm] (a target out of reach gives the straightest leg); lt and
// ls are the model's (Biped::thigh, Biped::shank).
inline LegAngles legIk(const Biped& b, Vec3 d, double pitch) {
  const double lt = b.thigh, ls = b.shank;
  const double L = std::clamp(std::hypot(d.x(), d.y()), 0.2, lt + ls - 1e-3);
  const double c = std::clamp((lt * lt + ls * ls - L * L) / (2 * lt * ls), -1.0, 1.0);
  LegAngles a;
  a.knee = kPi - std::acos(c);
  const double phi = std::atan2(d.x(), -d.y()) + std::atan2(ls * std::sin(a.knee), lt + ls * std::cos(a.knee));
  a.hip = pitch - phi;
  a.ankle = a.hip + a.knee - pitch;
  return a;
}

// The torque the supervisor's servo will apply on channel `ch` at the current state (an estimate
// of the PD part, for the stance-hip balance of the torso).
inline double servoTorque(const ControlOutput& out, const ControlContext& c, Dof d) {
  const DofCommand& cmd = out[static_cast<size_t>(d.ch)];
  if (!cmd.servo) return cmd.torque;
  return cmd.kp * (cmd.target - Biped::q(c, d)) - cmd.kd * Biped::qd(c, d) + cmd.torque;
}

// SIMBICON's torso law (Yin, Loken, van de Panne 2007; biomechanics-and-control.md §4a): the
// world-frame PD torque on the pelvis that holds its pitch at `target`, applied through the
// stance hip(s) with the swing hip's torque subtracted (τ_stance = τ_torso − τ_swing).
inline double torsoTorque(double target, double pitch, double rate, double kp, double kd) {
  return kp * (target - pitch) - kd * rate;
}

// The ankle strategy (§4.2.1; biomechanics-and-control.md §4c) in COM form: the body torque that
// brings the horizontal COM offset d from the ankles (m) to dRef: gravity's m g d cancelled plus
// a spring and damper. Positive pitches the body forward (an ankle torque of the same sign).
inline double ankleStrategy(double massAbove, double d, double dRef, double dDot, double kp, double kd) {
  return -(massAbove * kG * d + kp * (d - dRef) + kd * dDot);
}

// Adds `tau` to the ankle of `leg`, keeping the joint's whole torque (its servo's and tau) within
// what the flat foot can hold. An ankle torque τ pitches the body above it forwards by τ and the
// ground holds it by moving the centre of pressure: −N (toe − m) ≤ τ ≤ N (−heel − m), N the foot's
// normal load, heel/toe their offsets ahead of the ankle, m a margin. Beyond, the heel or the toes
// lift, S collapses to the other end and the COM leaves it. The servo's own torque is never pushed
// further past the bounds (a foot barely loaded gets no extra torque, and keeps its servo's).
// A negative margin adds tau unclamped (the controllers' `cop_margin` −1).
inline void addAnkleTorqueWithinFoot(const ControlContext& c, ControlOutput& out, const Leg& leg, double tau,
                                     double heel, double toe, double margin) {
  const size_t a = static_cast<size_t>(leg.ankle.ch);
  if (margin < 0.0) {
    out.addTorque(a, tau);
    return;
  }
  const DofCommand& cmd = out[a];
  const double pd = cmd.servo ? cmd.kp * (cmd.target - Biped::q(c, leg.ankle)) - cmd.kd * Biped::qd(c, leg.ankle) : 0.0;
  const double load = std::max(0.0, c.sensors.contact(leg.group).force.y());
  const double lo = -load * std::max(0.0, toe - margin), hi = load * std::max(0.0, -heel - margin);
  out.addTorque(a, std::clamp(pd + tau, std::min(lo, pd), std::max(hi, pd)) - pd);
}

}  // namespace stuntman::biped
