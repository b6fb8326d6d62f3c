// The `kneel_to_crouch` controller (§4.2.7 of The Virtual Stuntman, Faloutsos et al. 2001, the
// two-dimensional model): from kneeling on knees and tucked toes to a symmetric crouch on the
// feet, by the paper's hint, "first shift the COM above the front foot". Phases, sequenced in code
// because the leg targets come from inverse kinematics (planar_biped.hpp):
//   hold    the kneel settles (`hold_time`); the torso law holds the pelvis pitch
//   step    the front (left) foot lifts and swings on an arc to flat on the ground `step` m ahead
//           of the hip joints (half kneel), `step_time`; the back knee and toes carry the body
//   shift   the pelvis blends forward and up to `over` m ahead of the front ankle and `height`
//           m above it, the trunk leaning forward (`lean`) over `shift_time`; the back leg,
//           IK to its tucked toes, drives it (the knee leaves the ground), while the front leg
//           follows the pelvis where it is until the COM nears the front foot (unloaded, it
//           would only drag its foot back), then takes the planned pose; the front ankle's COM
//           strategy acts once the COM is within 0.15 m of its target. S: the COM within
//           `com_tolerance` of `com_offset` ahead of the front ankle, slower than 0.15 m/s
//   gather  the back foot swings to beside the front foot (`swing_time`); the front leg holds
//           the pelvis, its ankle the COM, its hip the torso (τ_stance = τ_torso − τ_swing)
//   settle  both legs take the same IK pose under the pelvis, which sinks in `settle_time` to
//           `settle_height` / `settle_over` (a crouch crouch_to_stand accepts); O ends it.
// Joint torques only: PD targets and added torques. Note the ankle's dorsiflexion limit (0.4 rad):
// a flat front foot allows the pelvis over it only high up, hence `height`.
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
    {"hold_time", STUNTMAN_PARAM_DOUBLE, "0.3", "s", 0.0, 5.0, "duration of the initial hold"},
    {"step", STUNTMAN_PARAM_DOUBLE, "0.25", "m", 0.05, 0.6, "front ankle ahead of the hip joints"},
    {"step_time", STUNTMAN_PARAM_DOUBLE, "0.8", "s", 0.1, 5.0, "duration of the front foot's swing"},
    {"step_lift", STUNTMAN_PARAM_DOUBLE, "0.08", "m", 0.0, 0.3, "apex of the front foot's arc"},
    {"kneel_pitch", STUNTMAN_PARAM_DOUBLE, "-0.3", "rad", -1.0, 1.0, "pelvis pitch during the step"},
    {"shift_time", STUNTMAN_PARAM_DOUBLE, "3.0", "s", 0.1, 10.0, "duration of the shift over the front foot"},
    {"over", STUNTMAN_PARAM_DOUBLE, "-0.06", "m", -0.3, 0.3, "pelvis target ahead of the front ankle"},
    {"height", STUNTMAN_PARAM_DOUBLE, "0.78", "m", 0.3, 0.85, "pelvis height above the ankles in the crouch"},
    {"lean", STUNTMAN_PARAM_DOUBLE, "0.7", "rad", -1.0, 1.5, "waist forward bend during the shift"},
    {"com_offset", STUNTMAN_PARAM_DOUBLE, "0.03", "m", -0.2, 0.3, "COM target ahead of the ankle(s)"},
    {"com_tolerance", STUNTMAN_PARAM_DOUBLE, "0.04", "m", 0.0, 0.5, "COM error that allows the gather"},
    {"swing_time", STUNTMAN_PARAM_DOUBLE, "0.8", "s", 0.1, 5.0, "duration of the back foot's swing"},
    {"lift_height", STUNTMAN_PARAM_DOUBLE, "0.08", "m", 0.0, 0.4, "apex of the back foot's swing"},
    {"com_stiffness", STUNTMAN_PARAM_DOUBLE, "1500", "N", 0.0, 1e5, "ankle strategy k_x, N*m per m"},
    {"com_damping", STUNTMAN_PARAM_DOUBLE, "400", "N*s", 0.0, 1e5, "ankle strategy b_x, N*m per m/s"},
    {"leg_stiffness", STUNTMAN_PARAM_DOUBLE, "2.0", "", 0.0, 10.0, "× the model's gains on hips and knees"},
    {"torso_stiffness", STUNTMAN_PARAM_DOUBLE, "1500", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", STUNTMAN_PARAM_DOUBLE, "150", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"follow", STUNTMAN_PARAM_DOUBLE, "1", "", 0.0, 1.0, "1: the front leg follows the pelvis until the COM nears it"},
    {"press", STUNTMAN_PARAM_DOUBLE, "0.02", "m", 0.0, 0.1, "front ankle target below where it is"},
    {"x_delay", STUNTMAN_PARAM_DOUBLE, "0.0", "", 0.0, 0.9, "fraction of the shift before the pelvis moves forward"},
    {"settle_height", STUNTMAN_PARAM_DOUBLE, "0.74", "m", 0.3, 0.85, "pelvis height above the ankles in the crouch"},
    {"settle_over", STUNTMAN_PARAM_DOUBLE, "-0.08", "m", -0.3, 0.3, "pelvis ahead of the mean ankle in the crouch"},
    {"settle_time", STUNTMAN_PARAM_DOUBLE, "1.0", "s", 0.1, 5.0, "duration of the sink into the crouch"},
    {"trace", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 10.0, "log the COM, feet and pelvis every this many s (0: off)"},
};

enum Phase { kHold, kStep, kShift, kGather, kSettle };
const char* const kPhaseNames[] = {"hold", "step", "shift", "gather", "settle"};

// legIk with a shorter minimum reach (a folded, kneeling leg) and the foot at world pitch `foot`.
LegAngles ik(Vec3 d, double pitch, double foot) {
  const double L = std::clamp(std::hypot(d.x(), d.y()), 0.06, kThigh + kShank - 1e-3);
  const double c = std::clamp((kThigh * kThigh + kShank * kShank - L * L) / (2 * kThigh * kShank), -1.0, 1.0);
  LegAngles a;
  a.knee = std::min(2.98, kPi - std::acos(c));
  const double phi = std::atan2(d.x(), -d.y()) + std::atan2(kShank * std::sin(a.knee), kThigh + kShank * std::cos(a.knee));
  a.hip = pitch - phi;
  a.ankle = a.hip + a.knee - pitch + foot;
  return a;
}

class KneelToCrouch : public Controller {
 public:
  void configure(const Params& p) override {
    holdTime_ = p.getDouble("hold_time");
    step_ = p.getDouble("step");
    stepTime_ = p.getDouble("step_time");
    stepLift_ = p.getDouble("step_lift");
    kneelPitch_ = p.getDouble("kneel_pitch");
    shiftTime_ = p.getDouble("shift_time");
    over_ = p.getDouble("over");
    height_ = p.getDouble("height");
    lean_ = p.getDouble("lean");
    comOffset_ = p.getDouble("com_offset");
    comTolerance_ = p.getDouble("com_tolerance");
    swingTime_ = p.getDouble("swing_time");
    liftHeight_ = p.getDouble("lift_height");
    comK_ = p.getDouble("com_stiffness");
    comB_ = p.getDouble("com_damping");
    legStiffness_ = p.getDouble("leg_stiffness");
    trace_ = p.getDouble("trace");
    settleHeight_ = p.getDouble("settle_height");
    settleOver_ = p.getDouble("settle_over");
    settleTime_ = p.getDouble("settle_time");
    follow_ = p.getDouble("follow");
    press_ = p.getDouble("press");
    xDelay_ = p.getDouble("x_delay");
    torsoK_ = p.getDouble("torso_stiffness");
    torsoD_ = p.getDouble("torso_damping");
    declarePhases({kPhaseNames, kPhaseNames + 5});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    out.resetToDefaults();
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, ctx.system.q[out[i].q]);
    for (int l = 0; l < 2; ++l) {
      out.scaleGains(ch(b_.leg[l].hip), legStiffness_);
      out.scaleGains(ch(b_.leg[l].knee), legStiffness_);
    }
    pitch0_ = b_.pitch(ctx);
    waist0_ = Biped::q(ctx, b_.waist);
    hip0_ = Biped::body(ctx, b_.pelvis).p;
    for (int l = 0; l < 2; ++l) ankle0_[l] = b_.ankle(ctx, l), foot0_[l] = b_.footPitch(ctx, l);
    phase_ = kHold;
    setPhase("hold", ctx.time);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double t = ctx.time - phaseStart();
    const int fr = kLeft, bk = kRight;
    const Sensors& s = ctx.sensors;
    const Vec3 pel = Biped::body(ctx, b_.pelvis).p;
    switch (phase_) {
      case kHold:
        if (t >= holdTime_) {
          phase_ = kStep;
          setPhase("step", ctx.time);
          stepGoal_ = Vec3(pel.x() + step_, 0.0702 - 0.015, pel.z());
        }
        break;
      case kStep:
        if (t >= stepTime_ + 0.2) {
          phase_ = kShift;
          setPhase("shift", ctx.time);
          hip0_ = pel;
          pitch0_ = b_.pitch(ctx);
          waist0_ = Biped::q(ctx, b_.waist);
          com0_ = s.com.x();
          loadMax_ = 0.0;
          const Vec3 af = b_.ankle(ctx, fr);
          hip1_ = Vec3(af.x() + over_, af.y() + height_, pel.z());
          for (int l = 0; l < 2; ++l) ankle0_[l] = b_.ankle(ctx, l), foot0_[l] = b_.footPitch(ctx, l);
        }
        break;
      case kShift:
        if (t >= shiftTime_ && std::abs(s.com.x() - (b_.ankle(ctx, fr).x() + comOffset_)) < comTolerance_ && std::abs(s.comVelocity.x()) < 0.15) {
          phase_ = kGather;
          setPhase("gather", ctx.time);
          swingStart_ = b_.ankle(ctx, bk);
        } else if (t > shiftTime_ + 3.0) {
          return ControlStatus::Failed;
        }
        break;
      case kGather:
        if (t > 0.8 * swingTime_ && b_.footDown(ctx, bk)) {
          phase_ = kSettle;
          setPhase("settle", ctx.time);
        } else if (t > swingTime_ + 1.0) {
          return ControlStatus::Failed;
        }
        break;
      case kSettle: break;
    }

    const Vec3 af = b_.ankle(ctx, fr), ab = b_.ankle(ctx, bk);
    double pitch = pitch0_, waist = waist0_;
    double tau = 0.0;  // ankle strategy torque
    bool ankleFront = false, ankleBoth = false, singleFront = false, singleBack = false;
    if (phase_ == kHold) {
      const double u = smooth(t / std::max(1e-3, holdTime_));
      pitch = lerp(pitch0_, kneelPitch_, u);
      setLeg(out, fr, ik(ankle0_[fr] - hip0_, pitch, foot0_[fr]));
      setLeg(out, bk, ik(ankle0_[bk] - hip0_, pitch, foot0_[bk]));
    } else if (phase_ == kStep) {
      pitch = kneelPitch_;
      const double u = std::min(1.0, t / stepTime_), w = smooth(u);
      Vec3 goal = ankle0_[fr];
      goal.x() = lerp(ankle0_[fr].x(), stepGoal_.x(), w);
      goal.y() = lerp(ankle0_[fr].y(), stepGoal_.y(), w) + stepLift_ * std::sin(kPi * u);
      setLeg(out, fr, ik(goal - pel, pitch, lerp(foot0_[fr], 0.0, smooth(2.0 * u))));
      setLeg(out, bk, ik(ankle0_[bk] - hip0_, pitch, foot0_[bk]));
      singleBack = true;
    } else if (phase_ == kShift) {
      // First forward over the front foot at the kneeling height, then up.
      const double ux = smooth((t - xDelay_ * shiftTime_) / ((1.0 - xDelay_) * shiftTime_)), uy = smooth(t / shiftTime_);
      pitch = lerp(lerp(pitch0_, kneelPitch_ - 0.2, ux), 0.0, uy);
      waist = lerp(waist0_, lean_, ux);
      const Vec3 hip(lerp(hip0_.x(), hip1_.x(), ux), lerp(hip0_.y(), hip1_.y(), uy), hip0_.z());
      // The front leg follows the pelvis where it is (it cannot pull the body forward while it
      // bears no weight: its foot would slide back) until the COM is near the front foot.
      const double load = std::clamp((s.com.x() - (ankle0_[fr].x() - 0.2)) / 0.15, 0.0, 1.0);
      loadMax_ = std::max({loadMax_, load, follow_ > 0.0 ? 0.0 : 1.0});
      const Vec3 hipFront = pel + (hip - pel) * loadMax_;
      setLeg(out, fr, ik(ankle0_[fr] - Vec3(0.0, press_, 0.0) - hipFront, b_.pitch(ctx) + (pitch - b_.pitch(ctx)) * loadMax_, 0.0));
      setLeg(out, bk, ik(ankle0_[bk] - hip, pitch, foot0_[bk]));
      const double ref = af.x() + comOffset_;
      // The ankle strategy only once the COM is near the front foot: far behind it, its torque
      // would push the body back.
      const double near = std::clamp(1.0 - (std::abs(s.com.x() - ref) - 0.05) / 0.1, 0.0, 1.0);
      tau = -near * (comK_ * (s.com.x() - ref) + comB_ * s.comVelocity.x());
      ankleFront = true;
    } else if (phase_ == kGather) {
      pitch = 0.0;
      waist = lean_;
      setLeg(out, fr, ik(af - hip1_, pitch, 0.0));
      const double w = smooth(t / swingTime_);
      Vec3 goal = swingStart_;
      goal.x() = lerp(swingStart_.x(), af.x(), w);
      goal.y() = lerp(swingStart_.y(), af.y(), w) + liftHeight_ * std::sin(kPi * std::min(1.0, t / swingTime_)) +
                 (t < swingTime_ ? 0.01 : -0.03 * std::min(1.0, (t - swingTime_) / 0.3));
      setLeg(out, bk, ik(goal - pel, pitch, 0.0));
      tau = -(comK_ * (s.com.x() - (af.x() + comOffset_)) + comB_ * s.comVelocity.x());
      ankleFront = true;
      singleFront = true;
    } else {
      pitch = 0.0;
      waist = lean_;
      // Both ankles under the pelvis, which sinks to the crouch's height.
      const double u = smooth(t / settleTime_);
      const Vec3 hip(0.5 * (af.x() + ab.x()) + lerp(over_, settleOver_, u), lerp(hip1_.y(), 0.5 * (af.y() + ab.y()) + settleHeight_, u), hip1_.z());
      const LegAngles a = ik(af - hip, pitch, 0.0);
      setLeg(out, fr, a);
      setLeg(out, bk, a);
      tau = -(comK_ * (s.com.x() - (0.5 * (af.x() + ab.x()) + comOffset_)) + comB_ * s.comVelocity.x());
      ankleBoth = true;
    }
    out.setTarget(ch(b_.waist), waist);
    if (ankleFront) out.addTorque(ch(b_.leg[fr].ankle), tau);
    if (ankleBoth)
      for (int l = 0; l < 2; ++l)
        if (b_.footDown(ctx, l)) out.addTorque(ch(b_.leg[l].ankle), 0.5 * tau);
    const double torso = torsoTorque(pitch, b_.pitch(ctx), b_.pitchRate(ctx), torsoK_, torsoD_);
    if (singleFront) {
      out.addTorque(ch(b_.leg[fr].hip), 0.5 * (torso - servoTorque(out, ctx, b_.leg[bk].hip)));
    } else if (singleBack) {
      out.addTorque(ch(b_.leg[bk].hip), 0.5 * (torso - servoTorque(out, ctx, b_.leg[fr].hip)));
    } else {
      for (int l = 0; l < 2; ++l) out.addTorque(ch(b_.leg[l].hip), 0.5 * torso);
    }
    if (trace_ > 0.0 && ctx.time >= nextTrace_) {
      nextTrace_ = ctx.time + trace_;
      char line[240];
      std::snprintf(line, sizeof line, "%s com %+.3f,%.3f v %+.3f front %+.3f,%.3f%s back %+.3f,%.3f%s knees %d pel %+.3f,%.3f pitch %+.3f S %+.3f",
                    kPhaseNames[phase_], s.com.x(), s.com.y(), s.comVelocity.x(), af.x(), af.y(), b_.footDown(ctx, fr) ? "*" : "", ab.x(), ab.y(),
                    b_.footDown(ctx, bk) ? "*" : "", ctx.sensors.contact(BodyGroup::Knees).active ? 1 : 0, pel.x(), pel.y(), b_.pitch(ctx), s.comSupportDistance);
      ctx.world.log("trace", name(), line);
    }
    return ControlStatus::Nominal;
  }

 private:
  static size_t ch(Dof d) { return static_cast<size_t>(d.ch); }
  
  void setLeg(ControlOutput& out, int side, const LegAngles& a) const { setLegTargets(out, b_, side, a); }

  Biped b_;
  double holdTime_ = 0.3, step_ = 0.25, stepTime_ = 0.8, stepLift_ = 0.08, kneelPitch_ = -0.3, shiftTime_ = 3.0, over_ = -0.06, height_ = 0.78,
         lean_ = 0.7, comOffset_ = 0.03, comTolerance_ = 0.04, swingTime_ = 0.8, liftHeight_ = 0.08, comK_ = 1500, comB_ = 400, legStiffness_ = 2.0;
  double trace_ = 0.0, nextTrace_ = 0.0, com0_ = 0.0, pitch0_ = 0.0, waist0_ = 0.0;
  double settleHeight_ = 0.74, settleOver_ = -0.08, settleTime_ = 1.0, follow_ = 1.0, press_ = 0.02, xDelay_ = 0.0, loadMax_ = 0.0, torsoK_ = 1500, torsoD_ = 150;
  Phase phase_ = kHold;
  Vec3 hip0_ = Vec3::Zero(), hip1_ = Vec3::Zero(), swingStart_ = Vec3::Zero(), stepGoal_ = Vec3::Zero();
  Vec3 ankle0_[2] = {Vec3::Zero(), Vec3::Zero()};
  double foot0_[2] = {0.0, 0.0};
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-kneel-to-crouch", "0.1.0",
                STUNTMAN_TYPE(Actuator, "kneel_to_crouch", KneelToCrouch, kParams, "rise from kneeling to a crouch on the feet (Faloutsos et al. 2001, §4.2.7)"))
