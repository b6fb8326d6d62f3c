// The `walk` controller (§4.2.12 of The Virtual Stuntman): `walk N`, a slow, statically balanced
// gait of N steps that ends in double stance. Statically balanced: the COM is over the stance foot
// before a foot leaves the ground, so the robot could stop at any instant. Each step is two
// phases, sequenced in code because the targets come from inverse kinematics of the feet where
// they are (legIk() of sagittal_biped.hpp, pelvis upright, soles flat):
//
//   shift   double stance: the pelvis travels on a min-jerk blend to where it puts the COM
//           `com_offset` m ahead of the front ankle, at `height` above it (lower if the back leg cannot reach), and the ankles
//           bring the COM over the front foot by the ankle strategy, its reference following
//           the blend, and once the blend is over an integral term (`com_integral`) moves the
//           pelvis target until the COM gets there. T: `shift_time`, then S: the COM within
//           `com_tolerance` behind / `com_tolerance_ahead` ahead of its target (ahead is further
//           over the stance foot, its toe 16 cm further on: still statically balanced) and
//           slower than 0.15 m/s
//   swing   the back foot lifts and swings on an arc (`lift_height`) to `step_length` m ahead
//           of the stance ankle in `swing_time`; the stance hip keeps the pelvis upright in the
//           world (SIMBICON's torso law), the stance ankle keeps the COM over the foot. S: the
//           foot is down after 80 % of the swing — one step counted; T: `swing_time` + 1 s fails
// After the N-th step:
//   settle  double stance: the pelvis goes to the middle of the feet and the COM with it; O ends
//           it (still, in S, both feet down).
// The first step swings the foot behind (feet together: the left one). Values for the
// conditions: walk.steps (steps taken), walk.remaining (N − steps).
#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  int steps;
  double stepLength, over, height, shiftTime, comTolerance, comToleranceAhead, comOffset, swingTime, liftHeight, comK,
      comB, legStiffness, landTime, comIntegral, copMargin, trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"steps", &Settings::steps, "4", "", 1, 100, "steps when the goal `walk` has no number"},
    {"step_length", &Settings::stepLength, "0.25", "m", 0.05, 0.6, "swing ankle ahead of the stance ankle"},
    {"over", &Settings::over, "0.0", "m", -0.2, 0.3, "pelvis target correction (m, forward)"},
    {"height", &Settings::height, "0.82", "m", 0.4, 0.88, "pelvis height above the ankles while walking"},
    {"shift_time", &Settings::shiftTime, "2.5", "s", 0.1, 10.0, "duration of a COM shift"},
    {"com_tolerance", &Settings::comTolerance, "0.04", "m", 0.0, 0.5, "COM error that allows the swing"},
    {"com_tolerance_ahead", &Settings::comToleranceAhead, "0.06", "m", 0.0, 0.5,
     "COM error ahead of the target (further over the stance foot) that allows the swing"},
    {"com_offset", &Settings::comOffset, "0.06", "m", -0.2, 0.3, "COM target ahead of the stance ankle"},
    {"swing_time", &Settings::swingTime, "1.2", "s", 0.1, 5.0, "duration of a swing"},
    {"lift_height", &Settings::liftHeight, "0.06", "m", 0.0, 0.4, "apex of the swing above the ground"},
    {"com_stiffness", &Settings::comK, "1500", "N", 0.0, 1e5, "ankle strategy k_x, N*m per m"},
    {"com_damping", &Settings::comB, "800", "N*s", 0.0, 1e5, "ankle strategy b_x, N*m per m/s"},
    {"leg_stiffness", &Settings::legStiffness, "2.0", "", 0.0, 10.0, "× the model's gains on hips and knees"},
    {"land_time", &Settings::landTime, "0.5", "s", 0.0, 5.0, "double stance after a landing before the next shift"},
    {"com_integral", &Settings::comIntegral, "1.0", "1/s", 0.0, 10.0,
     "pelvis target correction per s per m of COM error in a shift"},
    {"cop_margin", &Settings::copMargin, "-1", "m", -1.0, 0.1,
     "the ankle strategy keeps each foot's centre of pressure this far inside heel and toe (-1: unclamped)"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the COM, feet and pelvis every this many s (0: off)"},
});

enum Phase { kShift, kSwing, kSettle };
const char* const kPhaseNames[] = {"shift", "swing", "settle"};

class Walk : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    declarePhases({kPhaseNames, kPhaseNames + 3});
    stepsValue_ = declareValue("walk.steps");
    remainingValue_ = declareValue("walk.remaining");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void updateValues(const ControlContext& ctx) override {
    setValue(stepsValue_, steps_);
    setValue(remainingValue_, active_ ? target(ctx) - steps_ : target(ctx));
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    trace_.start(s_.trace);
    active_ = true;
    steps_ = 0;
    wanted_ = target(ctx);
    // The stance foot is the one ahead (feet together: the right one; the left steps first).
    const double ahead = b_.ankle(ctx, kLeft).x() - b_.ankle(ctx, kRight).x();
    front_ = ahead > 0.02 ? kLeft : kRight;
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, ctx.system.q[out[i].q]), out.scaleGains(i, 0.6);
    for (int l = 0; l < 2; ++l) {
      out.scaleGains(ch(b_.leg[l].hip), s_.legStiffness);
      out.scaleGains(ch(b_.leg[l].knee), s_.legStiffness);
      out.scaleGains(ch(b_.leg[l].ankle), 0.5);
    }
    out.scaleGains(ch(b_.waist), 1.0);
    waist0_ = Biped::q(ctx, b_.waist);
    pitch0_ = b_.pitch(ctx);
    ankleHeight_ = std::min(b_.ankle(ctx, kLeft).y(), b_.ankle(ctx, kRight).y());
    beginShift(ctx);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double inPhase = ctx.time - phaseStart();
    const Sensors& s = ctx.sensors;
    switch (phase_) {
      case kShift:
        if (inPhase >= s_.shiftTime + (steps_ > 0 ? s_.landTime : 0.0) &&
            s.com.x() - comTarget(ctx) > -s_.comTolerance && s.com.x() - comTarget(ctx) < s_.comToleranceAhead &&
            std::abs(s.comVelocity.x()) < 0.15) {
          phase_ = kSwing;
          setPhase("swing", ctx.time);
          swingStart_ = b_.ankle(ctx, other(front_));
          landing_ = b_.ankle(ctx, front_).x() + s_.stepLength;
        }
        break;
      case kSwing:
        if (inPhase > 0.8 * s_.swingTime && b_.footDown(ctx, other(front_))) {
          ++steps_;
          char line[120];
          std::snprintf(line, sizeof line, "step %d of %d: %+.3f m", steps_, wanted_,
                        b_.ankle(ctx, other(front_)).x() - b_.ankle(ctx, front_).x());
          ctx.world.log("trace", name(), line);
          front_ = other(front_);
          if (steps_ >= wanted_) {
            phase_ = kSettle;
            setPhase("settle", ctx.time);
            hip0_ = Biped::body(ctx, b_.pelvis).p;
            com0_ = s.com.x();
          } else {
            beginShift(ctx);
          }
        } else if (inPhase > s_.swingTime + 1.0) {
          return ControlStatus::Failed;
        }
        break;
      case kSettle: break;
    }
    const double t = ctx.time - phaseStart();
    const int fr = front_, bk = other(front_);
    // The feet where they are, on the ground: the IK targets press a just-landed foot down (5 mm)
    // instead of holding it where it touched.
    Vec3 af = b_.ankle(ctx, fr), ab = b_.ankle(ctx, bk);
    af.y() = ankleHeight_ - 0.005;
    ab.y() = ankleHeight_ - 0.005;

    // The pelvis: blended toward its target of the phase; upright after the first shift.
    // After a landing the shift waits `land_time` for the new stance to settle.
    const double delay = steps_ > 0 && phase_ == kShift ? s_.landTime : 0.0;
    const double u = smooth((t - delay) / s_.shiftTime);
    Vec3 hip = hip1_;
    if (phase_ == kShift) hip = hip0_ + (hip1_ - hip0_) * u;
    if (phase_ == kSettle) {
      Vec3 mid = hip0_;
      mid.x() = 0.5 * (af.x() + ab.x()) + s_.over;
      hip = hip0_ + (mid - hip0_) * u;
    }
    // Integral action on the pelvis target in the shifts: the ankle strategy alone leaves a
    // steady COM error when the pelvis target and the COM target disagree (the trunk coming
    // upright in the first shift, the feet creeping on friction 0.4-0.6): the robot then stood
    // still, the COM 5-7 cm ahead of its reference, and never lifted a foot. Only once the blend
    // is over: integrating the lag behind the moving reference wound up into an overshoot that
    // took the COM out of the support at friction 1.0.
    if (phase_ == kShift && u >= 1.0) {
      const double err = s.com.x() - lerp(com0_, comTarget(ctx), u);
      const double dt = std::min(0.05, std::max(0.0, ctx.time - lastTime_));
      hipCorrection_ = std::clamp(hipCorrection_ - s_.comIntegral * err * dt, -0.1, 0.1);
      hip.x() += hipCorrection_;
    }
    lastTime_ = ctx.time;
    const double up = steps_ == 0 && phase_ == kShift ? u : 1.0;
    const double pitch = lerp(pitch0_, 0.0, up);
    out.setTarget(ch(b_.waist), lerp(waist0_, 0.0, up));
    setLeg(out, fr, legIk(b_, af - hip, pitch));
    if (phase_ == kSwing) {
      const double w = smooth(t / s_.swingTime);
      Vec3 goal = swingStart_;
      goal.x() = lerp(swingStart_.x(), landing_, w);
      // After the swing the goal sinks below the sole, so that the foot is put down.
      goal.y() = lerp(swingStart_.y(), af.y(), w) + s_.liftHeight * std::sin(kPi * std::min(1.0, t / s_.swingTime)) +
                 (t < s_.swingTime ? 0.01 : -0.03 * std::min(1.0, (t - s_.swingTime) / 0.3));
      setLeg(out, bk, legIk(b_, goal - Biped::body(ctx, b_.pelvis).p, pitch));
    } else {
      setLeg(out, bk, legIk(b_, ab - hip, pitch));
    }

    // The ankle strategy toward the COM reference of the phase, through the feet on the ground.
    double ref = comTarget(ctx);
    if (phase_ == kShift) ref = lerp(com0_, ref, u);
    if (phase_ == kSettle) ref = lerp(com0_, 0.5 * (af.x() + ab.x()) + s_.comOffset, u);
    const double tau = -(s_.comK * (s.com.x() - ref) + s_.comB * s.comVelocity.x());
    const bool single = phase_ == kSwing;
    const int down = single ? 1 : std::max(1, (b_.footDown(ctx, kLeft) ? 1 : 0) + (b_.footDown(ctx, kRight) ? 1 : 0));
    for (int l = 0; l < 2; ++l)
      if ((single && l == fr) || (!single && b_.footDown(ctx, l)))
        addAnkleTorqueWithinFoot(ctx, out, b_.leg[l], tau / down, b_.heel, b_.toe, s_.copMargin);
    // The world-frame torso torque: the stance hip in single stance (minus the swing hip's
    // torque), both hips in double stance.
    const double torso = torsoTorque(pitch, b_.pitch(ctx), b_.pitchRate(ctx), 600, 60);
    if (single) {
      out.addTorque(ch(b_.leg[fr].hip), 0.5 * (torso - servoTorque(out, ctx, b_.leg[bk].hip)));
    } else {
      for (int l = 0; l < 2; ++l) out.addTorque(ch(b_.leg[l].hip), 0.5 * torso);
    }
    if (trace_.due(ctx.time)) {
      trace_(ctx.world, name(), ctx.time,
             "%s com %+.3f v %+.3f ref %+.3f front %+.3f back %+.3f hip %+.3f,%.3f target %+.3f,%.3f pitch %+.3f S %+.3f",
             kPhaseNames[phase_], s.com.x(), s.comVelocity.x(), ref, af.x(), ab.x(), Biped::body(ctx, b_.pelvis).p.x(),
             Biped::body(ctx, b_.pelvis).p.y(), hip.x(), hip.y(), b_.pitch(ctx), s.comSupportDistance);
    }
    return ControlStatus::Nominal;
  }

  void stop(const ControlContext&, ControlStatus) override { active_ = false; }

 private:
  static size_t ch(Dof d) { return static_cast<size_t>(d.ch); }

  int target(const ControlContext& ctx) const {
    const double n = ctx.goal.number(0, s_.steps);
    return std::isfinite(n) && n >= 1 ? static_cast<int>(std::lround(n)) : s_.steps;
  }

  // A new shift: the pelvis from where it is to over the front foot.
  void beginShift(const ControlContext& ctx) {
    phase_ = kShift;
    setPhase("shift", ctx.time);
    const Vec3 af = b_.ankle(ctx, front_), ab = b_.ankle(ctx, other(front_));
    hip0_ = Biped::body(ctx, b_.pelvis).p;
    com0_ = ctx.sensors.com.x();
    hip1_ = hip0_;
    // Pelvis and COM targets agree: the pelvis goes where it puts the COM `com_offset` ahead of
    // the front ankle, keeping the COM's present offset from the pelvis (plus `over`).
    hip1_.x() = af.x() + s_.comOffset - (ctx.sensors.com.x() - hip0_.x()) + s_.over;
    hipCorrection_ = 0.0;
    lastTime_ = ctx.time;
    const double dx = hip1_.x() - ab.x();
    const double reach = b_.thigh + b_.shank - 0.06;  // the back knee stays bent
    hip1_.y() = std::min(af.y() + s_.height, ab.y() + std::sqrt(std::max(0.0, reach * reach - dx * dx)));
  }

  void setLeg(ControlOutput& out, int side, const LegAngles& a) const { setLegTargets(out, b_, side, a); }

  double comTarget(const ControlContext& ctx) const { return b_.ankle(ctx, front_).x() + s_.comOffset; }

  Biped b_;
  Settings s_{};
  Trace trace_;
  double hipCorrection_ = 0.0, lastTime_ = 0.0;  // m: the shift's integral correction of the pelvis target
  int stepsValue_ = -1, remainingValue_ = -1;

  bool active_ = false;
  int steps_ = 0, wanted_ = 4, front_ = kRight;
  Phase phase_ = kShift;
  double waist0_ = 0.0, pitch0_ = 0.0, ankleHeight_ = 0.07, com0_ = 0.0, landing_ = 0.0;
  Vec3 hip0_ = Vec3::Zero(), hip1_ = Vec3::Zero(), swingStart_ = Vec3::Zero();
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-walk", "0.1.0",
                STUNTMAN_TYPE(Actuator, "walk", Walk, kParams.decls,
                              "walk N: N slow, statically balanced steps (§4.2.12)"))
