// Gathering the feet from a double stance (§4.2.11 of The Virtual Stuntman, double-stance-to-
// crouch: "shift the COM over the front foot, then bring the back leg to a symmetric position"),
// shared by double_stance_to_crouch (shift, gather, settle) and by protective_step's closing step
// after a forward step (shift, close, crouch). Each controller keeps its own phases, conditions
// and logging; this file holds the method's targets and torques for the three stages:
//
//   shift   the pelvis (hip joints) travels along a min-jerk blend from where it is to `over` m
//           ahead of the front ankle, at the height the back leg can still reach (no higher than
//           `max_height` above the front ankle), and its pitch and the waist blend to a forward
//           lean (`lean_pitch`, `lean_waist`: the trunk carries the COM over the front foot with
//           the pelvis further back); each leg's hip, knee and ankle targets follow from two-link
//           IK (sagittal_biped.hpp legIk()) with the soles flat; the ankles move the COM by the
//           ankle strategy toward a reference `com_offset` ahead of the front ankle that follows
//           the blend, shared by the feet in proportion to their loads, and both hips add the
//           world-frame torso torque
//   swing   the back foot lifts and swings on an arc (`lift_height`) to beside the front foot in
//           `swing_time`; the stance leg holds the pelvis, its ankle holds the COM over the foot
//           by the ankle strategy, its hip carries the torso torque minus the swing hip's torque
//   settle  both legs take the same IK pose under the pelvis, `settle_over` m ahead of the mean
//           ankle (a symmetric crouch; the back leg and the pelvis blend to it from the landing
//           over `settle_time`), the ankles balance the COM over the feet
// Wide stances (a protective step lands 0.6-0.85 m apart): the back leg must reach the ground
// with the pelvis over the front foot. Where, flat, it would hold the pelvis lower than
// `raise_below`, the back heel rises up to `heel_raise` (the foot pivots on its toe, which stays
// where it is; the ankle sits higher and nearer): the least heel-up angle that keeps the ankle
// within reach of the hip is chosen every step.
// Times t are the time in the stage after this step's phase change (a stage starts at 0).
// Frames and angles as in sagittal_biped.hpp: world x forward, y up (m), world pitch angles (rad).
#pragma once

#include "stuntman/biped/sagittal_biped.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman::biped {

// The method's settings. No defaults here: each controller declares the parameters that fill
// them once, in its own ParamTable (stuntman/param_table.hpp), under its own names, defaults and
// ranges ("over" for double_stance_to_crouch, "close_over" for protective_step): its Settings
// derive from GatherSettings, so that `&Settings::over` names the field below. A field a
// controller does not declare, it sets in code.
struct GatherSettings {
  double over;          // m, shift: pelvis target ahead of the front ankle
  double maxHeight;     // m, highest pelvis above the front ankle
  double shiftTime;     // s
  double comTolerance;  // m, COM error that allows the swing
  double comOffset;     // m, COM target ahead of the front (or mean) ankle
  double swingTime;     // s
  double liftHeight;    // m, apex of the swing above the ground
  double comK;          // ankle strategy k_x, N*m per m
  double comB;          // ankle strategy b_x, N*m per m/s
  double legStiffness;  // × the model's gains on hips and knees
  double leanPitch;     // rad, pelvis pitched forward at the end of the shift
  double leanWaist;     // rad, waist bend at the end of the shift
  double heelRaise;     // rad, the back heel may rise this much
  double raiseBelow;    // m (see the header comment)
  double settleOver;    // m, settle: pelvis target ahead of the mean ankle
  double settleTime;    // s, settle: blend from the landing to the symmetric pose
  // Double stance: the ankle torque shared by the feet's loads, or equally by the feet down.
  bool loadShare;
  // Settle: a pelvis the wide stance left low rises to `crouchHeight` (m) above the mean ankle
  // in `riseTime` (s).
  bool rise;
  double crouchHeight, riseTime;
  // The back toe no higher than the front sole's level, on the ground (after a step the body
  // rocks between the feet: the back foot may be up).
  bool backToeOnFrontSole;
};

// One gather: the state from the start of the shift to the settle, and the law of each stage.
class Gather {
 public:
  enum Stage { kShift, kSwing, kSettle };

  // What the stage aimed at this step, for the controllers' traces.
  struct Aim {
    Vec3 hip;    // pelvis target (m, world)
    double ref;  // COM target x (m, world)
  };

  GatherSettings settings{};

  // The shift's start: the pelvis target over the `front` foot, no higher than the back leg
  // reaches; every joint holds where it is (legs stiffer).
  void start(const ControlContext& ctx, ControlOutput& out, const Biped& b, int front) {
    front_ = front;
    const GatherSettings& g = settings;
    const Vec3 af = b.ankle(ctx, front), ab = b.ankle(ctx, other(front));
    hip0_ = Biped::body(ctx, b.pelvis).p;
    com0_ = ctx.sensors.com.x();
    hip1_.x() = af.x() + g.over;
    // The back toe stays where it is; the heel may rise by up to `heel_raise` (a wide stance):
    // the back ankle then sits higher and nearer, and the pelvis can stay higher. Only where the
    // flat back foot would leave the pelvis lower than `raise_below` above the back ankle.
    {
      const double dxFlat = hip1_.x() - ab.x(), reachFlat = b.thigh + b.shank - 0.06;
      raise_ = reachFlat * reachFlat - dxFlat * dxFlat < g.raiseBelow * g.raiseBelow ? g.heelRaise : 0.0;
    }
    backToe_ = ab + footRotated(0.0, b.toePoint());
    if (g.backToeOnFrontSole) backToe_.y() = std::min(backToe_.y(), af.y() + b.toePoint().y());
    backReach0_ = (ab - hip0_).norm() + 0.005;  // no raise at the start
    const Vec3 raised = backToe_ - footRotated(-raise_, b.toePoint());
    const double dx = hip1_.x() - raised.x();
    const double reach = b.thigh + b.shank - 0.06;  // the back knee stays bent
    hip1_.y() = std::min(af.y() + g.maxHeight, raised.y() + std::sqrt(std::max(0.0, reach * reach - dx * dx)));
    hip1_.z() = hip0_.z();
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, ctx.system.q[out[i].q]), out.scaleGains(i, 0.6);
    for (int l = 0; l < 2; ++l) {
      out.scaleGains(ch(b.leg[l].hip), g.legStiffness);
      out.scaleGains(ch(b.leg[l].knee), g.legStiffness);
      out.scaleGains(ch(b.leg[l].ankle), 0.5);
    }
    out.scaleGains(ch(b.waist), 1.0);
    pitch0_ = b.pitch(ctx);
    waist0_ = Biped::q(ctx, b.waist);
  }

  // The shift is done when the COM is over the front foot and slow (`t`: the time in the shift).
  bool comOverFront(const ControlContext& ctx, const Biped& b, double t) const {
    const Sensors& s = ctx.sensors;
    return t >= settings.shiftTime && std::abs(s.com.x() - comTarget(ctx, b, true)) < settings.comTolerance &&
           std::abs(s.comVelocity.x()) < 0.15;
  }

  void startSwing(const ControlContext& ctx, const Biped& b) { swingStart_ = b.ankle(ctx, other(front_)); }
  // The back foot is down after 80 % of the swing.
  bool swingLanded(const ControlContext& ctx, const Biped& b, double t) const {
    return t > 0.8 * settings.swingTime && b.footDown(ctx, other(front_));
  }
  bool swingTimedOut(double t) const { return t > settings.swingTime + 1.0; }

  void startSettle(const ControlContext& ctx, const Biped& b) {
    const int bk = other(front_);
    landed_ = {Biped::q(ctx, b.leg[bk].hip), Biped::q(ctx, b.leg[bk].knee), Biped::q(ctx, b.leg[bk].ankle)};
  }

  // The stage's joint targets and torques, `t` s into it.
  Aim apply(const ControlContext& ctx, ControlOutput& out, const Biped& b, Stage stage, double t) const {
    const GatherSettings& g = settings;
    const int fr = front_, bk = other(front_);
    const Sensors& s = ctx.sensors;
    const Vec3 af = b.ankle(ctx, fr), ab = b.ankle(ctx, bk);

    // The pelvis: blended over the front foot in the shift; under the mean ankle in the settle.
    Vec3 hip = hip1_;
    if (stage == kShift) hip = hip0_ + (hip1_ - hip0_) * smooth(t / g.shiftTime);
    if (stage == kSettle) {
      // Both ankles under the pelvis: the midpoint of the feet plus `settle_over`, blended in
      // over `settle_time` (a jump of the targets as the foot lands would kick the body).
      hip.x() = lerp(hip1_.x(), 0.5 * (af.x() + ab.x()) + g.settleOver, smooth(t / g.settleTime));
      // A wide stance leaves the pelvis low: it rises to a slight crouch (`crouch_height`).
      if (g.rise) {
        const double crouch = 0.5 * (af.y() + ab.y()) + g.crouchHeight;
        if (crouch > hip1_.y()) hip.y() = lerp(hip1_.y(), crouch, smooth(t / g.riseTime));
      }
    }
    const double u = stage == kShift ? smooth(t / g.shiftTime) : 1.0;
    const double pitch = lerp(pitch0_, -g.leanPitch, u);
    out.setTarget(ch(b.waist), lerp(waist0_, g.leanWaist, u));
    const LegAngles front = legIk(b, af - hip, pitch);
    setLegTargets(out, b, fr, front);
    if (stage == kSwing) {
      // The back foot on an arc to beside the front foot.
      const double w = smooth(t / g.swingTime);
      Vec3 goal = swingStart_;
      goal.x() = lerp(swingStart_.x(), af.x(), w);
      // After the swing the goal sinks below the sole, so that the foot is put down.
      goal.y() = lerp(swingStart_.y(), af.y(), w) + g.liftHeight * std::sin(kPi * std::min(1.0, t / g.swingTime)) +
                 (t < g.swingTime ? 0.01 : -0.03 * std::min(1.0, (t - g.swingTime) / 0.3));
      setLegTargets(out, b, bk, legIk(b, goal - Biped::body(ctx, b.pelvis).p, pitch));
    } else if (stage == kSettle) {
      // Symmetric, from the pose at landing.
      const double w = smooth(t / g.settleTime);
      const LegAngles back{lerp(landed_.hip, front.hip, w), lerp(landed_.knee, front.knee, w),
                           lerp(landed_.ankle, front.ankle, w)};
      setLegTargets(out, b, bk, back);
    } else {
      // Shift: the back foot flat if the leg reaches, else pivoting on its toe (heel up by the
      // least angle that brings the ankle within reach).
      const double reach = std::max(b.thigh + b.shank - 0.03, backReach0_);
      double beta = 0.0;
      Vec3 ankle = backToe_ - footRotated(0.0, b.toePoint());
      while (beta > -raise_ && (ankle - hip).norm() > reach) {
        beta -= 0.02;
        ankle = backToe_ - footRotated(beta, b.toePoint());
      }
      LegAngles back = legIk(b, ankle - hip, pitch);
      back.ankle += beta;
      setLegTargets(out, b, bk, back);
    }

    // The ankle strategy over the feet on the ground (the swing: the front foot alone).
    double ref = comTarget(ctx, b, stage != kSettle);
    if (stage == kShift) ref = lerp(com0_, ref, smooth(t / g.shiftTime));  // the COM follows the blend
    const double tau = -(g.comK * (s.com.x() - ref) + g.comB * s.comVelocity.x());
    const double torso = torsoTorque(pitch, b.pitch(ctx), b.pitchRate(ctx), 600, 60);
    if (stage == kSwing) {
      out.addTorque(ch(b.leg[fr].ankle), tau);
      // The stance hip keeps the pelvis upright while the back leg swings (τ_stance = τ_torso − τ_swing).
      out.addTorque(ch(b.leg[fr].hip), 0.5 * (torso - servoTorque(out, ctx, b.leg[bk].hip)));
      return {hip, ref};
    }
    // Double stance: shared in proportion to the feet's loads (a lightly loaded back foot
    // cannot take a torque: it would slide or tip), or equally by the feet down; both hips share
    // the world-frame torso torque (protective_step's law).
    double load[2], total = 0.0;
    for (int l = 0; l < 2; ++l)
      total += load[l] = b.footDown(ctx, l) ? std::max(0.0, s.contact(b.leg[l].group).force.y()) : 0.0;
    for (int l = 0; l < 2; ++l) {
      if (total > 1.0 && g.loadShare) out.addTorque(ch(b.leg[l].ankle), tau * load[l] / total);
      else if (!g.loadShare && b.footDown(ctx, l)) {
        const int down = (b.footDown(ctx, kLeft) ? 1 : 0) + (b.footDown(ctx, kRight) ? 1 : 0);
        out.addTorque(ch(b.leg[l].ankle), tau / std::max(1, down));
      }
      out.addTorque(ch(b.leg[l].hip), 0.5 * torso);
    }
    return {hip, ref};
  }

  // The COM target x: `com_offset` ahead of the front ankle (or of the mean ankle when settled).
  double comTarget(const ControlContext& ctx, const Biped& b, bool frontOnly) const {
    const double x =
        frontOnly ? b.ankle(ctx, front_).x() : 0.5 * (b.ankle(ctx, kLeft).x() + b.ankle(ctx, kRight).x());
    return x + settings.comOffset;
  }

  int front() const { return front_; }

 private:
  static size_t ch(Dof d) { return static_cast<size_t>(d.ch); }

  // A point p of the foot frame, rotated by the foot's world pitch β (0 flat; negative: heel up).
  static Vec3 footRotated(double beta, Vec3 p) {
    return Vec3(p.x() * std::cos(beta) - p.y() * std::sin(beta), p.x() * std::sin(beta) + p.y() * std::cos(beta), 0.0);
  }

  // robot.yaml foot_l/foot_r contact point `toe`, foot frame (m).

  int front_ = kLeft;
  // The pelvis at the start of the shift and its target, the COM, pelvis pitch and waist at the
  // start, this gather's heel-raise limit, the back leg's reach at the start, the back toe, the
  // swing's start and the back leg at touch-down.
  Vec3 hip0_ = Vec3::Zero(), hip1_ = Vec3::Zero(), backToe_ = Vec3::Zero(), swingStart_ = Vec3::Zero();
  double com0_ = 0.0, pitch0_ = 0.0, waist0_ = 0.0, raise_ = 0.0, backReach0_ = 0.0;
  LegAngles landed_;
};

}  // namespace stuntman::biped
