// The `kneel_to_crouch` controller (§4.2.7 of The Virtual Stuntman, Faloutsos et al. 2001, the
// two-dimensional model): from kneeling on knees and tucked toes to a symmetric crouch on the
// feet, by the paper's hint, "first shift the COM above the front foot". Phases, sequenced in code
// because the leg targets come from inverse kinematics (sagittal_biped.hpp):
//   hold    the pelvis blends in `hold_time` to one kneel posture (`kneel_height` above and
//           `kneel_over` ahead of the ankles, pitch `kneel_pitch`: a deep kneel on the heels, as
//           supine_to_kneel leaves, is raised), then the phase waits for the body to be still
//           (feedback, not time: |ċ| < `hold_speed`, pelvis and leg joints slower than
//           `hold_rate`, for `hold_still`; at most `hold_max`): the kneel handed over may still
//           be moving, and a step begun then rocks the robot off its knees and toes
//   step    the front (left) foot lifts and swings on an arc to flat on the ground `step` m ahead
//           of the hip joints (half kneel), `step_time`; the back knee and toes carry the body,
//           the trunk leans forward (`step_lean`) against the swing's backward rock. The ground
//           height is where the feet touch (the robot sequence kneels on a floor at y = -0.85)
//   shift   the pelvis blends forward and up to `over` m ahead of the front ankle and `height`
//           m above it, the trunk leaning forward (`lean`) over `shift_time`; the back leg,
//           IK to its tucked toes, drives it (the knee leaves the ground), while the front leg
//           follows the pelvis where it is until the COM nears the front foot (unloaded, it
//           would only drag its foot back), then takes the planned pose; the front ankle's COM
//           strategy acts once the COM is within 0.15 m behind its target (in full ahead of it),
//           and a COM past its target draws the pelvis target back (`com_feedback`: feet that
//           creep forward carry the pose reached ahead of the one planned). S: the COM within
//           `com_tolerance` of `com_offset` ahead of the front ankle, slower than 0.15 m/s
//   gather  the back foot swings to beside the front foot (`swing_time`); the front leg holds
//           the pelvis, its ankle the COM, its hip the torso (τ_stance = τ_torso − τ_swing)
//   settle  both legs take the same IK pose under the pelvis, which sinks in `settle_time` to
//           `settle_height` / `settle_over` (a crouch crouch_to_stand accepts); O ends it.
// Joint torques only: PD targets and added torques; hip and knee targets are kept inside the
// joints' ranges. Note the ankle's dorsiflexion limit (0.4 rad):
// a flat front foot allows the pelvis over it only high up, hence `height`.
#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  double holdTime, kneelHeight, kneelOver, holdSpeed, holdRate, holdStill, holdMax, step, stepTime, stepLift, stepLean,
      kneelPitch, shiftTime, over, height, lean, comOffset, comFeedback, comTolerance, swingTime, liftHeight, comK,
      comB, legStiffness, torsoK, torsoD, press, xDelay, settleHeight, settleOver, settleTime, trace;
  bool follow;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"hold_time", &Settings::holdTime, "0.6", "s", 0.0, 5.0, "shortest initial hold, the blend to the kneel posture"},
    {"kneel_height", &Settings::kneelHeight, "0.17", "m", 0.0, 0.4,
     "the hold's kneel: pelvis above the ankles (0: the kneel as handed over) ..."},
    {"kneel_over", &Settings::kneelOver, "0.13", "m", -0.2, 0.4, "... and ahead of them"},
    {"hold_speed", &Settings::holdSpeed, "0.05", "m/s", 0.0, 1.0, "the hold lasts until |ċ| is below this ..."},
    {"hold_rate", &Settings::holdRate, "0.2", "rad/s", 0.0, 5.0,
     "... and every leg joint and the pelvis turn slower than this ..."},
    {"hold_still", &Settings::holdStill, "0.15", "s", 0.0, 2.0, "... for this long"},
    {"hold_max", &Settings::holdMax, "3.0", "s", 0.0, 8.0, "longest hold (then the step starts anyway)"},
    {"step", &Settings::step, "0.18", "m", 0.05, 0.6, "front ankle ahead of the hip joints"},
    {"step_time", &Settings::stepTime, "0.8", "s", 0.1, 5.0, "duration of the front foot's swing"},
    {"step_lift", &Settings::stepLift, "0.08", "m", 0.0, 0.3, "apex of the front foot's arc"},
    {"step_lean", &Settings::stepLean, "0.4", "rad", -0.5, 1.2, "waist forward bend by the end of the step"},
    {"kneel_pitch", &Settings::kneelPitch, "-0.2", "rad", -1.0, 1.0, "pelvis pitch during the step"},
    {"shift_time", &Settings::shiftTime, "3.0", "s", 0.1, 10.0, "duration of the shift over the front foot"},
    {"over", &Settings::over, "-0.06", "m", -0.3, 0.3, "pelvis target ahead of the front ankle"},
    {"height", &Settings::height, "0.78", "m", 0.3, 0.85, "pelvis height above the ankles in the crouch"},
    {"lean", &Settings::lean, "0.7", "rad", -1.0, 1.5, "waist forward bend during the shift"},
    {"com_offset", &Settings::comOffset, "0.03", "m", -0.2, 0.3, "COM target ahead of the ankle(s)"},
    {"com_feedback", &Settings::comFeedback, "1.0", "", 0.0, 5.0,
     "shift: pelvis target drawn back by this × the COM's excess over its target"},
    {"com_tolerance", &Settings::comTolerance, "0.04", "m", 0.0, 0.5, "COM error that allows the gather"},
    {"swing_time", &Settings::swingTime, "0.8", "s", 0.1, 5.0, "duration of the back foot's swing"},
    {"lift_height", &Settings::liftHeight, "0.08", "m", 0.0, 0.4, "apex of the back foot's swing"},
    {"com_stiffness", &Settings::comK, "1500", "N", 0.0, 1e5, "ankle strategy k_x, N*m per m"},
    {"com_damping", &Settings::comB, "400", "N*s", 0.0, 1e5, "ankle strategy b_x, N*m per m/s"},
    {"leg_stiffness", &Settings::legStiffness, "2.0", "", 0.0, 10.0, "× the model's gains on hips and knees"},
    {"torso_stiffness", &Settings::torsoK, "1500", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", &Settings::torsoD, "150", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"follow", &Settings::follow, "true", "true: the front leg follows the pelvis until the COM nears it"},
    {"press", &Settings::press, "0.02", "m", 0.0, 0.1, "front ankle target below where it is"},
    {"x_delay", &Settings::xDelay, "0.0", "", 0.0, 0.9, "fraction of the shift before the pelvis moves forward"},
    {"settle_height", &Settings::settleHeight, "0.74", "m", 0.3, 0.85, "pelvis height above the ankles in the crouch"},
    {"settle_over", &Settings::settleOver, "-0.08", "m", -0.3, 0.3, "pelvis ahead of the mean ankle in the crouch"},
    {"settle_time", &Settings::settleTime, "1.0", "s", 0.1, 5.0, "duration of the sink into the crouch"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the COM, feet and pelvis every this many s (0: off)"},
});

enum Phase { kHold, kStep, kShift, kGather, kSettle };
const char* const kPhaseNames[] = {"hold", "step", "shift", "gather", "settle"};

// legIk with a shorter minimum reach (a folded, kneeling leg) and the foot at world pitch `foot`.
LegAngles ik(const Biped& b, Vec3 d, double pitch, double foot) {
  const double lt = b.thigh, ls = b.shank;
  const double L = std::clamp(std::hypot(d.x(), d.y()), 0.06, lt + ls - 1e-3);
  const double c = std::clamp((lt * lt + ls * ls - L * L) / (2 * lt * ls), -1.0, 1.0);
  LegAngles a;
  a.knee = std::min(2.98, kPi - std::acos(c));
  const double phi = std::atan2(d.x(), -d.y()) + std::atan2(ls * std::sin(a.knee), lt + ls * std::cos(a.knee));
  a.hip = pitch - phi;
  a.ankle = a.hip + a.knee - pitch + foot;
  return a;
}

class KneelToCrouch : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    declarePhases({kPhaseNames, kPhaseNames + 5});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    b_.resolve(ctx.model, channels);
    // The leg joints' ranges: hip and knee targets beyond them (a knee folded past its stop in
    // a deep kneel) only drive the joint into its stop. (The ankle is left free: the swinging
    // foot flattens before its shank has turned, past the soft dorsiflexion stop.)
    for (int l = 0; l < 2; ++l) {
      const Dof* d[3] = {&b_.leg[l].hip, &b_.leg[l].knee, &b_.leg[l].ankle};
      for (int j = 0; j < 3; ++j) range_[l][j] = dofRange(ctx.model, channels[ch(*d[j])].name);
      soles_[l].clear();
      for (const ContactPointDescription& c : ctx.model.bodies[static_cast<size_t>(b_.leg[l].foot)].contactPoints)
        soles_[l].push_back(c.position);
    }
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    trace_.start(s_.trace);
    out.resetToDefaults();
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, ctx.system.q[out[i].q]);
    for (int l = 0; l < 2; ++l) {
      out.scaleGains(ch(b_.leg[l].hip), s_.legStiffness);
      out.scaleGains(ch(b_.leg[l].knee), s_.legStiffness);
    }
    pitch0_ = b_.pitch(ctx);
    waist0_ = Biped::q(ctx, b_.waist);
    hip0_ = Biped::body(ctx, b_.pelvis).p;
    for (int l = 0; l < 2; ++l) ankle0_[l] = b_.ankle(ctx, l), foot0_[l] = b_.footPitch(ctx, l);
    phase_ = kHold;
    stillSince_ = ctx.time;
    lastTime_ = 1e9;
    setPhase("hold", ctx.time);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double t = ctx.time - phaseStart();
    const int fr = kLeft, bk = kRight;
    const Sensors& s = ctx.sensors;
    const Vec3 pel = Biped::body(ctx, b_.pelvis).p;
    switch (phase_) {
      case kHold:
        // Feedback, not time: the kneel handed over may still be moving (supine_to_kneel's O
        // allows |ċ| < 0.1 m/s); the step starts once the body has been still for `hold_still`.
        if (!still(ctx)) stillSince_ = ctx.time;
        if ((t >= s_.holdTime && ctx.time - stillSince_ >= s_.holdStill) || t >= s_.holdMax) {
          phase_ = kStep;
          setPhase("step", ctx.time);
          // The flat foot's ankle 0.0702 m (the sole) above the ground, pressed 15 mm into it; the
          // ground is where the feet touch (the sequence kneels on a floor at y = -0.85).
          stepGoal_ = Vec3(pel.x() + s_.step, groundHeight(ctx) + 0.0702 - 0.015, pel.z());
          // The step starts from the pose reached: the stance leg's targets are where it is.
          hip0_ = pel;
          waist0_ = Biped::q(ctx, b_.waist);
          for (int l = 0; l < 2; ++l) ankle0_[l] = b_.ankle(ctx, l), foot0_[l] = b_.footPitch(ctx, l);
        }
        break;
      case kStep:
        if (t >= s_.stepTime + 0.2) {
          phase_ = kShift;
          setPhase("shift", ctx.time);
          hip0_ = pel;
          pitch0_ = b_.pitch(ctx);
          waist0_ = Biped::q(ctx, b_.waist);
          com0_ = s.com.x();
          loadMax_ = 0.0;
          const Vec3 af = b_.ankle(ctx, fr);
          hip1_ = Vec3(af.x() + s_.over, af.y() + s_.height, pel.z());
          for (int l = 0; l < 2; ++l) ankle0_[l] = b_.ankle(ctx, l), foot0_[l] = b_.footPitch(ctx, l);
        }
        break;
      case kShift:
        if (t >= s_.shiftTime && std::abs(s.com.x() - (b_.ankle(ctx, fr).x() + s_.comOffset)) < s_.comTolerance &&
            std::abs(s.comVelocity.x()) < 0.15) {
          phase_ = kGather;
          setPhase("gather", ctx.time);
          swingStart_ = b_.ankle(ctx, bk);
        } else if (t > s_.shiftTime + 3.0) {
          return ControlStatus::Failed;
        }
        break;
      case kGather:
        if (t > 0.8 * s_.swingTime && b_.footDown(ctx, bk)) {
          phase_ = kSettle;
          setPhase("settle", ctx.time);
        } else if (t > s_.swingTime + 1.0) {
          return ControlStatus::Failed;
        }
        break;
      case kSettle:
        break;
    }

    const Vec3 af = b_.ankle(ctx, fr), ab = b_.ankle(ctx, bk);
    double pitch = pitch0_, waist = waist0_;
    double tau = 0.0;  // ankle strategy torque
    bool ankleFront = false, ankleBoth = false, singleFront = false, singleBack = false;
    if (phase_ == kHold) {
      // The kneel is brought to one posture whatever the kneel handed over (a deep one, sitting
      // on the heels, leaves the step no knee to fold): the pelvis `kneel_height` above and
      // `kneel_over` ahead of the ankles.
      const double u = smooth(t / std::max(1e-3, s_.holdTime));
      pitch = lerp(pitch0_, s_.kneelPitch, u);
      const Vec3 mid = 0.5 * (ankle0_[fr] + ankle0_[bk]);
      const Vec3 hip = s_.kneelHeight > 0.0 ? Vec3(lerp(hip0_.x(), mid.x() + s_.kneelOver, u),
                                                   lerp(hip0_.y(), mid.y() + s_.kneelHeight, u), hip0_.z())
                                            : hip0_;
      setLeg(out, fr, ik(b_, ankle0_[fr] - hip, pitch, foot0_[fr]));
      setLeg(out, bk, ik(b_, ankle0_[bk] - hip, pitch, foot0_[bk]));
    } else if (phase_ == kStep) {
      pitch = s_.kneelPitch;
      const double u = std::min(1.0, t / s_.stepTime), w = smooth(u);
      // The trunk leans forward as the front leg swings: its reaction and the leg's own weight
      // coming forward off the ground would otherwise rock the COM back onto the back toes.
      waist = lerp(waist0_, s_.stepLean, w);
      Vec3 goal = ankle0_[fr];
      goal.x() = lerp(ankle0_[fr].x(), stepGoal_.x(), w);
      goal.y() = lerp(ankle0_[fr].y(), stepGoal_.y(), w) + s_.stepLift * std::sin(kPi * u);
      setLeg(out, fr, ik(b_, goal - pel, pitch, lerp(foot0_[fr], 0.0, smooth(2.0 * u))));
      setLeg(out, bk, ik(b_, ankle0_[bk] - hip0_, pitch, foot0_[bk]));
      singleBack = true;
    } else if (phase_ == kShift) {
      // First forward over the front foot at the kneeling height, then up.
      const double ux = smooth((t - s_.xDelay * s_.shiftTime) / ((1.0 - s_.xDelay) * s_.shiftTime)),
                   uy = smooth(t / s_.shiftTime);
      pitch = lerp(lerp(pitch0_, s_.kneelPitch - 0.2, ux), 0.0, uy);
      waist = lerp(waist0_, s_.lean, ux);
      Vec3 hip(lerp(hip0_.x(), hip1_.x(), ux), lerp(hip0_.y(), hip1_.y(), uy), hip0_.z());
      // A COM past its target over the front foot (feet that crept forward move the pose reached
      // ahead of the one planned) draws the pelvis target back by `com_feedback` × the excess.
      const double ahead = std::max(0.0, s.com.x() - (af.x() + s_.comOffset));
      hip.x() -= s_.comFeedback * ahead;
      // The front leg follows the pelvis where it is (it cannot pull the body forward while it
      // bears no weight: its foot would slide back) until the COM is near the front foot.
      const double load = std::clamp((s.com.x() - (ankle0_[fr].x() - 0.2)) / 0.15, 0.0, 1.0);
      loadMax_ = std::max({loadMax_, load, s_.follow ? 0.0 : 1.0});
      const Vec3 hipFront = pel + (hip - pel) * loadMax_;
      setLeg(out, fr,
             ik(b_, ankle0_[fr] - Vec3(0.0, s_.press, 0.0) - hipFront,
                b_.pitch(ctx) + (pitch - b_.pitch(ctx)) * loadMax_, 0.0));
      setLeg(out, bk, ik(b_, ankle0_[bk] - hip, pitch, foot0_[bk]));
      const double ref = af.x() + s_.comOffset;
      // The ankle strategy only once the COM is near the front foot: far behind it, its torque
      // would push the body back.
      // (Ahead of it, the strategy acts in full.)
      const double near = s.com.x() > ref ? 1.0 : std::clamp(1.0 - (ref - s.com.x() - 0.05) / 0.1, 0.0, 1.0);
      tau = -near * (s_.comK * (s.com.x() - ref) + s_.comB * s.comVelocity.x());
      ankleFront = true;
    } else if (phase_ == kGather) {
      pitch = 0.0;
      waist = s_.lean;
      setLeg(out, fr, ik(b_, af - hip1_, pitch, 0.0));
      const double w = smooth(t / s_.swingTime);
      Vec3 goal = swingStart_;
      goal.x() = lerp(swingStart_.x(), af.x(), w);
      goal.y() = lerp(swingStart_.y(), af.y(), w) + s_.liftHeight * std::sin(kPi * std::min(1.0, t / s_.swingTime)) +
                 (t < s_.swingTime ? 0.01 : -0.03 * std::min(1.0, (t - s_.swingTime) / 0.3));
      setLeg(out, bk, ik(b_, goal - pel, pitch, 0.0));
      tau = -(s_.comK * (s.com.x() - (af.x() + s_.comOffset)) + s_.comB * s.comVelocity.x());
      ankleFront = true;
      singleFront = true;
    } else {
      pitch = 0.0;
      waist = s_.lean;
      // Both ankles under the pelvis, which sinks to the crouch's height.
      const double u = smooth(t / s_.settleTime);
      const Vec3 hip(0.5 * (af.x() + ab.x()) + lerp(s_.over, s_.settleOver, u),
                     lerp(hip1_.y(), 0.5 * (af.y() + ab.y()) + s_.settleHeight, u), hip1_.z());
      const LegAngles a = ik(b_, af - hip, pitch, 0.0);
      setLeg(out, fr, a);
      setLeg(out, bk, a);
      tau = -(s_.comK * (s.com.x() - (0.5 * (af.x() + ab.x()) + s_.comOffset)) + s_.comB * s.comVelocity.x());
      ankleBoth = true;
    }
    out.setTarget(ch(b_.waist), waist);
    if (ankleFront) out.addTorque(ch(b_.leg[fr].ankle), tau);
    if (ankleBoth)
      for (int l = 0; l < 2; ++l)
        if (b_.footDown(ctx, l)) out.addTorque(ch(b_.leg[l].ankle), 0.5 * tau);
    const double torso = torsoTorque(pitch, b_.pitch(ctx), b_.pitchRate(ctx), s_.torsoK, s_.torsoD);
    if (singleFront) {
      out.addTorque(ch(b_.leg[fr].hip), 0.5 * (torso - servoTorque(out, ctx, b_.leg[bk].hip)));
    } else if (singleBack) {
      out.addTorque(ch(b_.leg[bk].hip), 0.5 * (torso - servoTorque(out, ctx, b_.leg[fr].hip)));
    } else {
      for (int l = 0; l < 2; ++l) out.addTorque(ch(b_.leg[l].hip), 0.5 * torso);
    }
    if (trace_.due(ctx.time)) {
      trace_(ctx.world, name(), ctx.time,
             "%s rate %.2f |v| %.3f com %+.3f,%.3f v %+.3f front %+.3f,%.3f%s back %+.3f,%.3f%s knees %d pel "
             "%+.3f,%.3f pitch %+.3f S %+.3f",
             kPhaseNames[phase_], maxRate_, s.comVelocity.norm(), s.com.x(), s.com.y(), s.comVelocity.x(),
             af.x(), af.y(), b_.footDown(ctx, fr) ? "*" : "", ab.x(), ab.y(), b_.footDown(ctx, bk) ? "*" : "",
             ctx.sensors.contact(BodyGroup::Knees).active ? 1 : 0, pel.x(), pel.y(), b_.pitch(ctx),
             s.comSupportDistance);
    }
    return ControlStatus::Nominal;
  }

 private:
  static size_t ch(Dof d) { return static_cast<size_t>(d.ch); }
  void setLeg(ControlOutput& out, int side, LegAngles a) const {
    const double m = 0.02;  // rad inside the stops
    a.hip = std::clamp(a.hip, range_[side][0][0] + m, range_[side][0][1] - m);
    a.knee = std::clamp(a.knee, range_[side][1][0] + m, range_[side][1][1] - m);
    setLegTargets(out, b_, side, a);
  }

  // The body is still: COM, pelvis and every leg joint. The joint rates are differences of the
  // joint angles over the control step (System::v of a joint pressed into the ground by a
  // contact can report a rate that its angle does not show).
  bool still(const ControlContext& ctx) {
    double rate = std::abs(b_.pitchRate(ctx));
    for (int l = 0; l < 2; ++l) {
      const Dof d[3] = {b_.leg[l].hip, b_.leg[l].knee, b_.leg[l].ankle};
      for (int j = 0; j < 3; ++j) {
        const double q = Biped::q(ctx, d[j]);
        if (ctx.time > lastTime_) rate = std::max(rate, std::abs(q - lastQ_[l][j]) / (ctx.time - lastTime_));
        lastQ_[l][j] = q;
      }
    }
    lastTime_ = ctx.time;
    maxRate_ = rate;
    return ctx.sensors.comVelocity.norm() < s_.holdSpeed && rate < s_.holdRate;
  }

  // Height of the ground under the robot (m, world y): the lowest contact point (heel, toe) of
  // the feet that touch it, of both feet if neither does.
  double groundHeight(const ControlContext& ctx) const {
    double lo = 1e9, any = 1e9;
    for (int l = 0; l < 2; ++l) {
      const BodyState& f = Biped::body(ctx, b_.leg[l].foot);
      for (const Vec3& c : soles_[l]) {
        const double y = (f.p + f.R * c).y();
        any = std::min(any, y);
        if (b_.footDown(ctx, l)) lo = std::min(lo, y);
      }
    }
    if (lo < 1e8) return lo;
    return any < 1e8 ? any : 0.0;
  }

  static std::array<double, 2> dofRange(const ModelDescription& m, const std::string& name) {
    for (const JointDescription& j : m.joints)
      for (const DofDescription& d : j.dofs)
        if (d.name == name) return {d.lower, d.upper};
    return {-1e9, 1e9};
  }

  Biped b_;
  double lastQ_[2][3] = {}, lastTime_ = 1e9, maxRate_ = 0.0;
  Settings s_{};
  double stillSince_ = 0.0;
  std::array<double, 2> range_[2][3] = {};
  Trace trace_;
  double com0_ = 0.0, pitch0_ = 0.0, waist0_ = 0.0;
  double loadMax_ = 0.0;
  Phase phase_ = kHold;
  std::vector<Vec3> soles_[2];  // contact points of each foot, foot frame (setup)
  Vec3 hip0_ = Vec3::Zero(), hip1_ = Vec3::Zero(), swingStart_ = Vec3::Zero(), stepGoal_ = Vec3::Zero();
  Vec3 ankle0_[2] = {Vec3::Zero(), Vec3::Zero()};
  double foot0_[2] = {0.0, 0.0};
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-kneel-to-crouch", "0.1.0",
                STUNTMAN_TYPE(Actuator, "kneel_to_crouch", KneelToCrouch, kParams.decls,
                              "rise from kneeling to a crouch on the feet (Faloutsos et al. 2001, §4.2.7)"))
