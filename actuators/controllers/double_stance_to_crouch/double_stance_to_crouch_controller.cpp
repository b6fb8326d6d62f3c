// The `double_stance_to_crouch` controller (§4.2.11 of The Virtual Stuntman): from a double
// stance with the feet apart (after a protective step, or a split stance) to a symmetric crouch:
// "shift the COM over the front foot, then bring the back leg to a symmetric position". Three
// phases, sequenced in code because the leg targets come from inverse kinematics of the feet
// where they are:
//
//   shift   the pelvis (hip joints) travels along a min-jerk blend from where it is to `over`
//           m ahead of the front ankle, at the height the back leg can still reach, and its
//           pitch and the waist blend to a forward lean (`lean_pitch`, `lean_waist`: the trunk
//           carries the COM over the front foot with the pelvis further back); each leg's hip,
//           knee and ankle targets follow from two-link IK (thigh lt, shank ls) with the soles
//           flat; the ankles move the COM by the ankle strategy toward a reference that follows
//           the blend, shared by the feet in proportion to their loads, and both hips add the
//           world-frame torso torque. T: `shift_time`, then S: the COM within `com_tolerance` of
//           its target and slower than 0.15 m/s
// Wide stances (a protective step lands 0.6-0.85 m apart): the back leg must reach the ground
// with the pelvis over the front foot. Where, flat, it would hold the pelvis lower than
// `raise_below`, the back heel rises up to `heel_raise` (the foot pivots on its toe, which stays
// where it is; the ankle sits higher and nearer): the least heel-up angle that keeps the ankle
// within reach of the hip is chosen every step.
//   gather  the back foot lifts and swings on an arc (`lift_height`) to beside the front foot,
//           in `swing_time`; the stance leg holds the pelvis, its ankle holds the COM over the
//           foot by the ankle strategy (planar_biped.hpp). S: the foot is down after 80 % of the
//           swing; T: `swing_time` + 1 s fails
//   settle  both legs take the same IK pose under the pelvis (symmetric crouch; the back leg and
//           the pelvis blend to it from the landing over `settle_time`), the ankles balance the
//           COM over the feet; O ends it.
// Blends use the time in the phase after this step's phase change (a phase starts at 0).
// IK: legIk() of planar_biped.hpp. During the gather the stance hip carries the torso torque
// minus the swing hip's torque.
#include "../planar_biped/planar_biped.hpp"

#include "stuntman/plugin.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;
using namespace stuntman::biped;


const ParamDecl kParams[] = {
    {"over", STUNTMAN_PARAM_DOUBLE, "-0.03", "m", -0.2, 0.3, "pelvis target ahead of the front ankle"},
    {"max_height", STUNTMAN_PARAM_DOUBLE, "0.8", "m", 0.4, 0.88, "highest pelvis above the ankles"},
    {"shift_time", STUNTMAN_PARAM_DOUBLE, "2.5", "s", 0.1, 10.0, "duration of the COM shift"},
    {"com_tolerance", STUNTMAN_PARAM_DOUBLE, "0.04", "m", 0.0, 0.5, "COM error that allows the gather"},
    {"com_offset", STUNTMAN_PARAM_DOUBLE, "0.03", "m", -0.2, 0.3, "COM target ahead of the ankle(s)"},
    {"swing_time", STUNTMAN_PARAM_DOUBLE, "0.8", "s", 0.1, 5.0, "duration of the back foot's swing"},
    {"lift_height", STUNTMAN_PARAM_DOUBLE, "0.08", "m", 0.0, 0.4, "apex of the swing above the ground"},
    {"com_stiffness", STUNTMAN_PARAM_DOUBLE, "1500", "N", 0.0, 1e5, "ankle strategy k_x, N*m per m"},
    {"com_damping", STUNTMAN_PARAM_DOUBLE, "400", "N*s", 0.0, 1e5, "ankle strategy b_x, N*m per m/s"},
    {"leg_stiffness", STUNTMAN_PARAM_DOUBLE, "2.0", "", 0.0, 10.0, "× the model's gains on hips and knees"},
    {"lean_pitch", STUNTMAN_PARAM_DOUBLE, "0", "rad", -0.2, 0.5, "pelvis pitched forward at the end of the shift"},
    {"lean_waist", STUNTMAN_PARAM_DOUBLE, "0", "rad", -0.2, 0.8, "waist bend forward at the end of the shift"},
    {"heel_raise", STUNTMAN_PARAM_DOUBLE, "0", "rad", 0.0, 1.0, "shift: the back heel may rise this much (wide stances)"},
    {"raise_below", STUNTMAN_PARAM_DOUBLE, "10", "m", 0.0, 10.0,
     "the heel rises only when, flat, the back leg would hold the pelvis lower than this above its ankle"},
    {"settle_over", STUNTMAN_PARAM_DOUBLE, "-0.03", "m", -0.2, 0.3, "settle: pelvis target ahead of the mean ankle"},
    {"settle_time", STUNTMAN_PARAM_DOUBLE, "0.01", "s", 0.005, 5.0, "settle: blend from the landing to the symmetric pose"},
    {"load_share", STUNTMAN_PARAM_DOUBLE, "1", "", 0.0, 1.0, "double stance: the ankle torque shared by the feet's loads (1) or equally (0)"},
    {"trace", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 10.0, "log the COM, feet and pelvis every this many s (0: off)"},
};

enum Phase { kShift, kGather, kSettle };
const char* const kPhaseNames[] = {"shift", "gather", "settle"};

class DoubleStanceToCrouch : public Controller {
 public:
  void configure(const Params& p) override {
    over_ = p.getDouble("over");
    maxHeight_ = p.getDouble("max_height");
    shiftTime_ = p.getDouble("shift_time");
    comTolerance_ = p.getDouble("com_tolerance");
    comOffset_ = p.getDouble("com_offset");
    swingTime_ = p.getDouble("swing_time");
    liftHeight_ = p.getDouble("lift_height");
    comK_ = p.getDouble("com_stiffness");
    comB_ = p.getDouble("com_damping");
    legStiffness_ = p.getDouble("leg_stiffness");
    trace_ = p.getDouble("trace");
    loadShare_ = p.getDouble("load_share") > 0.5;
    leanPitch_ = p.getDouble("lean_pitch");
    leanWaist_ = p.getDouble("lean_waist");
    heelRaise_ = p.getDouble("heel_raise");
    raiseBelow_ = p.getDouble("raise_below");
    settleOver_ = p.getDouble("settle_over");
    settleTime_ = p.getDouble("settle_time");
    declarePhases({kPhaseNames, kPhaseNames + 3});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    // The front foot is the one ahead along +x (the planar robot faces +x).
    front_ = b_.ankle(ctx, kLeft).x() >= b_.ankle(ctx, kRight).x() ? kLeft : kRight;
    const Vec3 af = b_.ankle(ctx, front_), ab = b_.ankle(ctx, other(front_));
    hip0_ = Biped::body(ctx, b_.pelvis).p;
    com0_ = ctx.sensors.com.x();
    // The pelvis target: over the front foot, no higher than the back leg reaches.
    hip1_.x() = af.x() + over_;
    // The back toe stays where it is; the heel may rise by up to `heel_raise` (a wide stance):
    // the back ankle then sits higher and nearer, and the pelvis can stay higher. Only where the
    // flat back foot would leave the pelvis lower than `raise_below` above the back ankle.
    {
      const double dxFlat = hip1_.x() - ab.x(), reachFlat = kThigh + kShank - 0.06;
      raise_ = reachFlat * reachFlat - dxFlat * dxFlat < raiseBelow_ * raiseBelow_ ? heelRaise_ : 0.0;
    }
    backToe_ = ab + footRotated(0.0, kToe);
    backReach0_ = (ab - hip0_).norm() + 0.005;  // no raise at the start
    const Vec3 raised = backToe_ - footRotated(-raise_, kToe);
    const double dx = hip1_.x() - raised.x();
    const double reach = kThigh + kShank - 0.06;  // the back knee stays bent
    hip1_.y() = std::min(af.y() + maxHeight_, raised.y() + std::sqrt(std::max(0.0, reach * reach - dx * dx)));
    hip1_.z() = hip0_.z();
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, out.defaults(i).target), out.scaleGains(i, 0.6);
    for (int l = 0; l < 2; ++l) {
      out.scaleGains(ch(b_.leg[l].hip), legStiffness_);
      out.scaleGains(ch(b_.leg[l].knee), legStiffness_);
      out.scaleGains(ch(b_.leg[l].ankle), 0.5);
    }
    // The rest of the body holds where it is, and comes upright during the shift.
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, ctx.system.q[out[i].q]);
    out.scaleGains(ch(b_.waist), 1.0);
    pitch0_ = b_.pitch(ctx);
    waist0_ = Biped::q(ctx, b_.waist);
    phase_ = kShift;
    setPhase("shift", ctx.time);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double inPhase = ctx.time - phaseStart();
    const int fr = front_, bk = other(front_);
    const Sensors& s = ctx.sensors;
    switch (phase_) {
      case kShift:
        if (inPhase >= shiftTime_ && std::abs(s.com.x() - comTarget(ctx, true)) < comTolerance_ && std::abs(s.comVelocity.x()) < 0.15) {
          phase_ = kGather;
          setPhase("gather", ctx.time);
          swingStart_ = b_.ankle(ctx, bk);
        }
        break;
      case kGather:
        if (inPhase > 0.8 * swingTime_ && b_.footDown(ctx, bk)) {
          phase_ = kSettle;
          setPhase("settle", ctx.time);
          hip0_ = Biped::body(ctx, b_.pelvis).p;
          landed_ = {Biped::q(ctx, b_.leg[bk].hip), Biped::q(ctx, b_.leg[bk].knee), Biped::q(ctx, b_.leg[bk].ankle)};
        } else if (inPhase > swingTime_ + 1.0) {
          return ControlStatus::Failed;
        }
        break;
      case kSettle: break;
    }
    // The time in the phase now (a phase entered in this step starts at 0).
    const double t = ctx.time - phaseStart();

    // Leg targets from IK.
    const Vec3 af = b_.ankle(ctx, fr), ab = b_.ankle(ctx, bk);
    Vec3 hip = hip1_;
    if (phase_ == kShift) hip = hip0_ + (hip1_ - hip0_) * smooth(t / shiftTime_);
    if (phase_ == kSettle) {
      // Both ankles under the pelvis: the midpoint of the feet plus `settle_over`, blended in
      // over `settle_time` (a jump of the targets as the foot lands would kick the body).
      hip.x() = lerp(hip1_.x(), 0.5 * (af.x() + ab.x()) + settleOver_, smooth(t / settleTime_));
    }
    const double u = phase_ == kShift ? smooth(t / shiftTime_) : 1.0;
    const double pitch = lerp(pitch0_, -leanPitch_, u);
    out.setTarget(ch(b_.waist), lerp(waist0_, leanWaist_, u));
    const LegAngles front = legIk(af - hip, pitch);
    setLeg(out, fr, front);
    if (phase_ == kGather) {
      // The back foot on an arc to beside the front foot.
      const double w = smooth(t / swingTime_);
      Vec3 goal = swingStart_;
      goal.x() = lerp(swingStart_.x(), af.x(), w);
      // After the swing the goal sinks below the sole, so that the foot is put down.
      goal.y() = lerp(swingStart_.y(), af.y(), w) + liftHeight_ * std::sin(kPi * std::min(1.0, t / swingTime_)) +
                 (t < swingTime_ ? 0.01 : -0.03 * std::min(1.0, (t - swingTime_) / 0.3));
      setLeg(out, bk, legIk(goal - Biped::body(ctx, b_.pelvis).p, pitch));
    } else if (phase_ == kSettle) {
      // Symmetric, from the pose at landing.
      const double w = smooth(t / settleTime_);
      setLeg(out, bk, {lerp(landed_.hip, front.hip, w), lerp(landed_.knee, front.knee, w), lerp(landed_.ankle, front.ankle, w)});
    } else {
      // Shift: the back foot flat if the leg reaches, else pivoting on its toe (heel up by the
      // least angle that brings the ankle within reach).
      const double reach = std::max(kThigh + kShank - 0.03, backReach0_);
      double beta = 0.0;
      Vec3 ankle = backToe_ - footRotated(0.0, kToe);
      while (beta > -raise_ && (ankle - hip).norm() > reach) {
        beta -= 0.02;
        ankle = backToe_ - footRotated(beta, kToe);
      }
      LegAngles back = legIk(ankle - hip, pitch);
      back.ankle += beta;
      setLeg(out, bk, back);
    }

    // The ankle strategy over the feet on the ground (single stance: the front foot).
    double ref = comTarget(ctx, phase_ != kSettle);
    if (phase_ == kShift) ref = lerp(com0_, ref, smooth(t / shiftTime_));  // the COM follows the blend
    const double tau = -(comK_ * (s.com.x() - ref) + comB_ * s.comVelocity.x());
    const bool single = phase_ == kGather;
    if (single) {
      out.addTorque(ch(b_.leg[fr].ankle), tau);
    } else {
      // Double stance: shared in proportion to the feet's loads (a lightly loaded back foot
      // cannot take a torque: it would slide or tip).
      double load[2], total = 0.0;
      for (int l = 0; l < 2; ++l) total += load[l] = b_.footDown(ctx, l) ? std::max(0.0, s.contact(b_.leg[l].group).force.y()) : 0.0;
      for (int l = 0; l < 2; ++l)
        if (total > 1.0 && loadShare_) out.addTorque(ch(b_.leg[l].ankle), tau * load[l] / total);
        else if (!loadShare_ && b_.footDown(ctx, l)) {
          const int down = (b_.footDown(ctx, kLeft) ? 1 : 0) + (b_.footDown(ctx, kRight) ? 1 : 0);
          out.addTorque(ch(b_.leg[l].ankle), tau / std::max(1, down));
        }
    }
    // The stance hip keeps the pelvis upright while the back leg swings (τ_stance = τ_torso − τ_swing).
    // In double stance both hips share the world-frame torso torque (protective_step's law).
    const double torso = torsoTorque(pitch, b_.pitch(ctx), b_.pitchRate(ctx), 600, 60);
    if (single) {
      out.addTorque(ch(b_.leg[fr].hip), 0.5 * (torso - servoTorque(out, ctx, b_.leg[bk].hip)));
    } else {
      for (int l = 0; l < 2; ++l) out.addTorque(ch(b_.leg[l].hip), 0.5 * torso);
    }
    if (trace_ > 0.0 && ctx.time >= nextTrace_) {
      nextTrace_ = ctx.time + trace_;
      char line[200];
      std::snprintf(line, sizeof line, "com %+.3f v %+.3f ref %+.3f front %+.3f%s back %+.3f%s hip %+.3f,%.3f target %+.3f,%.3f pitch %+.3f S %+.3f",
                    s.com.x(), s.comVelocity.x(), ref, af.x(), b_.footDown(ctx, fr) ? "*" : "", ab.x(), b_.footDown(ctx, bk) ? "*" : "", Biped::body(ctx, b_.pelvis).p.x(), Biped::body(ctx, b_.pelvis).p.y(),
                    hip.x(), hip.y(), b_.pitch(ctx), s.comSupportDistance);
      ctx.world.log("trace", name(), line);
    }
    return ControlStatus::Nominal;
  }

 private:
  static size_t ch(Dof d) { return static_cast<size_t>(d.ch); }

  void setLeg(ControlOutput& out, int side, const LegAngles& a) const { setLegTargets(out, b_, side, a); }

  // A point p of the foot frame, rotated by the foot's world pitch β (0 flat; negative: heel up).
  static Vec3 footRotated(double beta, Vec3 p) {
    return Vec3(p.x() * std::cos(beta) - p.y() * std::sin(beta), p.x() * std::sin(beta) + p.y() * std::cos(beta), 0.0);
  }

  // The COM target x: `com_offset` ahead of the front ankle (or of the mean ankle when settled).
  double comTarget(const ControlContext& ctx, bool frontOnly) const {
    const double x = frontOnly ? b_.ankle(ctx, front_).x() : 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x());
    return x + comOffset_;
  }

  Biped b_;
  double over_ = -0.03, maxHeight_ = 0.8, shiftTime_ = 2.5, comTolerance_ = 0.04, comOffset_ = 0.03, swingTime_ = 0.8,
         liftHeight_ = 0.08, comK_ = 1500, comB_ = 400, legStiffness_ = 2.0;
  double trace_ = 0.0, nextTrace_ = 0.0, com0_ = 0.0, pitch0_ = 0.0, waist0_ = 0.0;
  int front_ = kLeft;
  bool loadShare_ = true;
  double leanPitch_ = 0.0, leanWaist_ = 0.0, heelRaise_ = 0.0, raiseBelow_ = 10.0, settleOver_ = -0.03, settleTime_ = 0.01;
  double raise_ = 0.0, backReach0_ = 0.0;  // this gather's heel-raise limit, the back leg's reach at the start
  Vec3 backToe_ = Vec3::Zero();
  LegAngles landed_;  // the back leg at touch-down
  // robot.yaml foot_l/foot_r contact point `toe`, foot frame (m).
  static inline const Vec3 kToe{0.21888, -0.0702, 0.0};
  Phase phase_ = kShift;
  Vec3 hip0_ = Vec3::Zero(), hip1_ = Vec3::Zero(), swingStart_ = Vec3::Zero();
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-double-stance-to-crouch", "0.1.0",
                STUNTMAN_TYPE(Actuator, "double_stance_to_crouch", DoubleStanceToCrouch, kParams,
                              "from a double stance with the feet apart to a symmetric crouch (§4.2.11)"))
