// The `protective_step` controller (§4.2.9 of The Virtual Stuntman, the two-dimensional version):
// a balance-restoring step forward or backward when a push has disturbed the stance beyond the
// balance controller. "The length of the step that the character takes is parameterized with
// respect to the velocity of the center of mass at the time that the controller takes over", and
// "when the character is pushed backwards, the final phase of the controller makes the
// character's torso lean forward to facilitate a potential transition to another controller".
// Five poses (Fig. 5: 5, T & S), sequenced in code because the swing target depends on sensors
// (a forward step has three more, below):
//
//   lift    swing knee and hip fold to clear the foot (T: `lift_time`). Backward, the swing thigh
//           stays a little forward (`back_lift_thigh`) while the knee folds deeper
//           (`back_lift_knee`) and the stance knee stays nearly straight (`back_stance_knee`): a thigh
//           driven back while its foot still bears weight lifts the stance foot instead
//   swing   the swing thigh goes to the world angle that puts the ankle at the step target
//               x_foot = x_c + ẋ_c · gain · √(h/g) ± margin
//           (the capture point x_c + ẋ_c √(h/g) of the linear inverted pendulum, Pratt et al.
//           2006, scaled by `step_gain`, plus a margin that puts the heel or toe beyond it); the
//           target is re-read every step from ċ, so the step length grows with the speed at
//           take-over and with what the swing adds; the knee straightens to reach the ground
//           (S: the swing foot lands after 70 % of the step; T: `swing_timeout` fails). The
//           step is at most `max_step` forward and `back_max_step` backward: the foot lands up to
//           ~0.2 m beyond the target, and a wider stance is beyond double-stance-to-crouch
//   absorb  double stance: every leg joint holds its angle at landing, stiff — the legs form an
//           A-frame that stops the body — and the ankles damp what is left (T: `absorb_time`);
//           the hips and knees at `leg_stiffness` × their gains (`fwd_leg_stiffness` forward)
//   hold    as absorb, the COM velocity dies out (S: |ċ| < `still_speed`; backward also both
//           feet down: the body tends to come to rest on the stepping foot with the other in the
//           air, and the ankles add a spring `back_com_stiffness` toward the middle of the ankles
//           that rolls it back onto both feet). With `fwd_feet_down`, forward likewise: the
//           ankle torque only through the feet on the ground (damping `fwd_com_damping`, spring
//           `fwd_com_stiffness`), for the body tends to pivot on the front foot with the rear
//           one in the air. Forward with `close_step`: S is both feet down and |ċ| <
//           `close_start_speed` (waiting for stillness, the body rocks between the feet), and the
//           hips already pitch the pelvis forward by `pelvis_lean` (as the lean: the body rocks
//           back onto the rear foot, and an upright target tips the trunk back, out of E)
//   lean    the hips flex by `pelvis_lean` and the waist bends by `lean`: the trunk leans forward
//           (held; O ends it). The last phase of a backward step (and of a forward one without
//           `close_step`): double-stance-to-crouch gathers the feet next (§5.1)
// A forward step ends as the paper's does (§5.1: "a forward protective-step behavior, followed by
// the crouch-to-stand"): with `close_step`, the trailing foot is brought up beside the leading
// one, as a person closes the stance after a forward stumble, and the step ends in a slight
// crouch with the legs together that crouch-to-stand (§4.2.10) takes over. Three more phases,
// after the hold, the law of double-stance-to-crouch (§4.2.11) applied to the stance the step
// left (planar_biped/gather.hpp, its parameters prefixed `close_`):
//   shift   the pelvis travels on a min-jerk blend to `close_over` m ahead of the front ankle,
//           no higher than the back leg reaches (`close_max_height` above the front ankle; in a
//           wide stance the back heel rises up to `close_heel_raise`, the foot pivoting on its
//           toe), pelvis pitch and waist blend to the forward lean (`close_lean_pitch`,
//           `close_lean_waist`); the ankles carry the COM to `close_com_offset` ahead of the front
//           ankle by the ankle strategy, shared by the feet's loads. T: `close_shift_time`, then
//           S: the COM within `close_com_tolerance` of it and slower than 0.15 m/s (T: 0.5 s more
//           and it goes on regardless: a wide stance, the back leg at its reach, holds the COM
//           a little short of the target, though over the front foot)
//   close   the back foot lifts on an arc (`close_lift_height`) to beside the front foot in
//           `close_swing_time`; the front ankle holds the COM over its foot, the front hip the
//           pelvis (τ_stance = τ_torso − τ_swing). S: the foot down after 80 % of the swing;
//           T: the swing time + 1 s fails
//   crouch  both legs blend (`close_settle_time`) from the landing to the same IK pose under the
//           pelvis, `close_settle_over` m ahead of the mean ankle: a symmetric crouch with the
//           trunk leaning forward, the ankles balancing the COM over the feet (held; O ends it).
//           A pelvis the wide stance left low rises to `close_crouch_height` above the ankles in
//           `close_rise_time`: a slight crouch (a deep one is beyond crouch-to-stand's balance)
// The trailing leg steps (the rear foot forward, the front foot backward; feet together:
// `swing_leg`).
// During lift and swing the stance hip holds the pelvis upright in the world frame (SIMBICON's
// torso law, sagittal_biped.hpp), its torque clamped to `stance_hip_limit`: at a take-over with
// the weight on the heels or toes the stance foot is barely loaded, and the swing hip's full
// reaction would kick it away (a split). The supervisor ends the controller when O holds; the
// value `protective_step.settled_time` (how long both feet have been down with |ċ| < 0.1 m/s)
// lets O wait for a settled stance rather than the turn of a rocking body.
#include "../planar_biped/gather.hpp"
#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

// Its own settings, and the closing step's (gather.hpp) under the names `close_*`.
struct Settings : GatherSettings {
  std::string swingLeg;
  double stepGain, forwardMargin, backwardMargin, maxStep, backMaxStep, stanceHipLimit;
  bool fwdFeetDown;
  double fwdComDamping, fwdComStiffness, copMargin, fwdLegStiffness, landFraction, minStep, liftKnee, reachKnee,
      stanceKnee, liftTime, swingTimeout, absorbTime, stillSpeed, lean, pelvisLean, torsoKp, torsoKd,
      holdLegStiffness, ankleStiffness, comDamping, backLiftThigh, backLiftKnee, backStanceKnee, backComStiffness;
  bool closeStep;
  double closeStartSpeed, trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"swing_leg", &Settings::swingLeg, "left", "the stepping leg: left or right (planar: either)"},
    {"step_gain", &Settings::stepGain, "1.3", "", 0.0, 10.0, "× the capture-point offset ẋ √(h/g)"},
    {"forward_margin", &Settings::forwardMargin, "0.06", "m", -0.5, 0.5,
     "forward step: ankle ahead of the capture point"},
    {"backward_margin", &Settings::backwardMargin, "0.0", "m", -0.5, 0.5,
     "backward step: ankle behind the capture point (the heel is only 5.5 cm behind the ankle)"},
    {"max_step", &Settings::maxStep, "0.65", "m", 0.05, 2.0, "longest step (ankle from the stance ankle)"},
    {"back_max_step", &Settings::backMaxStep, "-1", "m", -1.0, 2.0, "longest backward step (−1: max_step)"},
    {"stance_hip_limit", &Settings::stanceHipLimit, "0", "N*m", 0.0, 1000.0,
     "largest stance-hip torque while stepping (0: no limit)"},
    {"fwd_feet_down", &Settings::fwdFeetDown, "false",
     "forward step, double stance: the ankle torque only through the feet on the ground, with a spring (true)"},
    {"fwd_com_damping", &Settings::fwdComDamping, "-1", "N*s", -1.0, 1e5,
     "forward step: com_damping (−1: com_damping)"},
    {"fwd_com_stiffness", &Settings::fwdComStiffness, "0", "N", 0.0, 1e5, "forward step: as back_com_stiffness"},
    {"cop_margin", &Settings::copMargin, "-1", "m", -1.0, 0.1,
     "double stance: the ankle torque keeps each foot's centre of pressure this far inside heel and toe (-1: unclamped)"},
    {"fwd_leg_stiffness", &Settings::fwdLegStiffness, "-1", "", -1.0, 10.0,
     "forward step: leg_stiffness (−1: leg_stiffness)"},
    {"land_fraction", &Settings::landFraction, "0.7", "", 0.0, 1.0,
     "the swing foot has landed when down beyond this fraction of the step"},
    {"min_step", &Settings::minStep, "0.15", "m", 0.0, 1.0, "shortest step"},
    {"lift_knee", &Settings::liftKnee, "0.9", "rad", 0.0, 2.5, "swing knee flexion while lifting"},
    {"reach_knee", &Settings::reachKnee, "0.1", "rad", 0.0, 2.5, "swing knee flexion before landing"},
    {"stance_knee", &Settings::stanceKnee, "0.25", "rad", 0.0, 2.5, "stance knee flexion during the step"},
    {"lift_time", &Settings::liftTime, "0.15", "s", 0.0, 2.0, "longest lift phase"},
    {"swing_timeout", &Settings::swingTimeout, "1.0", "s", 0.1, 5.0,
     "the step fails when the foot is not down by then"},
    {"absorb_time", &Settings::absorbTime, "0.3", "s", 0.0, 5.0, "stiff double stance after landing"},
    {"still_speed", &Settings::stillSpeed, "0.08", "m/s", 0.0, 5.0, "COM speed that ends the hold"},
    {"lean", &Settings::lean, "0.3", "rad", 0.0, 1.0, "waist bend forward of the last phase"},
    {"pelvis_lean", &Settings::pelvisLean, "0.12", "rad", 0.0, 1.0,
     "hip flexion of the last phase: the pelvis pitches forward (within E's v^f_y > −0.3)"},
    {"torso_kp", &Settings::torsoKp, "800", "N*m/rad", 0.0, 1e5, "world-frame pelvis stiffness"},
    {"torso_kd", &Settings::torsoKd, "80", "N*m*s/rad", 0.0, 1e5, "world-frame pelvis damping"},
    {"leg_stiffness", &Settings::holdLegStiffness, "1.5", "", 0.0, 10.0,
     "× the model's gains on the legs in double stance"},
    {"ankle_stiffness", &Settings::ankleStiffness, "0.4", "", 0.0, 10.0, "× the model's ankle gains"},
    {"com_damping", &Settings::comDamping, "150", "N*s", 0.0, 1e5,
     "ankle torque per m/s of COM velocity in double stance"},
    {"back_lift_thigh", &Settings::backLiftThigh, "0.1", "rad", -1.0, 1.0,
     "backward step: swing thigh's world angle while lifting"},
    {"back_lift_knee", &Settings::backLiftKnee, "1.3", "rad", 0.0, 2.5,
     "backward step: swing knee flexion while lifting"},
    {"back_stance_knee", &Settings::backStanceKnee, "0.0", "rad", 0.0, 2.5,
     "backward step: stance knee flexion (straight: the stance leg keeps the weight while the swing foot lifts)"},
    {"back_com_stiffness", &Settings::backComStiffness, "200", "N", 0.0, 1e5,
     "backward step, double stance: ankle torque per m of COM offset from the middle of the ankles"},
    {"close_step", &Settings::closeStep, "true",
     "forward step: the trailing foot brought up beside the leading one, ending in a crouch (true), or the trunk lean "
     "(false)"},
    {"close_start_speed", &Settings::closeStartSpeed, "0.2", "m/s", 0.0, 5.0,
     "the shift starts when both feet are down and |ċ| is below this"},
    {"close_over", &Settings::over, "-0.1", "m", -0.3, 0.3, "shift: pelvis target ahead of the front ankle"},
    {"close_max_height", &Settings::maxHeight, "0.8", "m", 0.4, 0.88, "shift: highest pelvis above the front ankle"},
    {"close_shift_time", &Settings::shiftTime, "1.5", "s", 0.1, 10.0, "duration of the COM shift onto the front foot"},
    {"close_com_tolerance", &Settings::comTolerance, "0.04", "m", 0.0, 0.5, "COM error that allows the closing step"},
    {"close_com_offset", &Settings::comOffset, "0.03", "m", -0.2, 0.3, "COM target ahead of the ankle(s)"},
    {"close_swing_time", &Settings::swingTime, "0.8", "s", 0.1, 5.0, "duration of the back foot's swing"},
    {"close_lift_height", &Settings::liftHeight, "0.08", "m", 0.0, 0.4, "apex of the swing above the ground"},
    {"close_com_stiffness", &Settings::comK, "1500", "N", 0.0, 1e5, "ankle strategy k_x, N*m per m"},
    {"close_com_damping", &Settings::comB, "400", "N*s", 0.0, 1e5, "ankle strategy b_x, N*m per m/s"},
    {"close_leg_stiffness", &Settings::legStiffness, "2.0", "", 0.0, 10.0, "× the model's gains on hips and knees"},
    {"close_lean_pitch", &Settings::leanPitch, "0.15", "rad", -0.2, 0.5,
     "pelvis pitched forward at the end of the shift"},
    {"close_lean_waist", &Settings::leanWaist, "0.3", "rad", -0.2, 0.8, "waist bend forward at the end of the shift"},
    {"close_heel_raise", &Settings::heelRaise, "0.4", "rad", 0.0, 1.0,
     "shift: the back heel may rise this much (wide stances)"},
    {"close_raise_below", &Settings::raiseBelow, "0.6", "m", 0.0, 10.0,
     "the heel rises only when, flat, the back leg would hold the pelvis lower than this above its ankle"},
    {"close_settle_over", &Settings::settleOver, "-0.03", "m", -0.2, 0.3,
     "crouch: pelvis target ahead of the mean ankle"},
    {"close_settle_time", &Settings::settleTime, "0.4", "s", 0.005, 5.0,
     "crouch: blend from the landing to the symmetric pose"},
    {"close_crouch_height", &Settings::crouchHeight, "0.72", "m", 0.3, 0.88,
     "crouch: the pelvis rises to this height above the mean ankle"},
    {"close_rise_time", &Settings::riseTime, "0.5", "s", 0.005, 5.0, "crouch: duration of that rise"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the COM, feet and pelvis every this many s (0: off)"},
});

enum Phase { kLift, kSwing, kAbsorb, kHold, kLean, kShift, kClose, kCrouch };
const char* const kPhaseNames[] = {"lift", "swing", "absorb", "hold", "lean", "shift", "close", "crouch"};

class ProtectiveStep : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    if (s_.swingLeg != "left" && s_.swingLeg != "right")
      throw SceneError(p.where("swing_leg"), "expected left or right, found '" + s_.swingLeg + "'");
    preferred_ = swing_ = s_.swingLeg == "left" ? kLeft : kRight;
    // The closing step: the parameters `close_*`; not parameters here: the ankle torque shared by
    // the feet's loads, the low pelvis rising in the crouch, and the back toe taken on the ground
    // (the body rocks between the feet, the back foot may be up).
    s_.loadShare = true;
    s_.rise = true;
    s_.backToeOnFrontSole = true;
    gather_.settings = s_;
    declarePhases({kPhaseNames, kPhaseNames + 8});
    forwardValue_ = declareValue("protective_step.forward");
    leanValue_ = declareValue("protective_step.trunk_lean");
    stepValue_ = declareValue("protective_step.step_length");
    speedValue_ = declareValue("protective_step.takeover_speed");
    settledValue_ = declareValue("protective_step.settled_time");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void updateValues(const ControlContext& ctx) override {
    // Before activation: the direction the COM is going (or leaning).
    if (!active_) forward_ = direction(ctx) > 0;
    setValue(forwardValue_, forward_ ? 1.0 : 0.0);
    // O's "trunk leaning forward": v^u_y · v^f_y < 0.
    setValue(leanValue_, ctx.sensors.up.y() * ctx.sensors.facing.y());
    setValue(stepValue_, stepLength_);
    setValue(speedValue_, takeoverSpeed_);
    // How long both feet have been down with the COM slow (|ċ| < 0.1 m/s): O waits for a settled
    // stance, not the turn of a rocking body.
    const bool settled = active_ && b_.footDown(ctx, kLeft) && b_.footDown(ctx, kRight) && ctx.sensors.comSpeed < 0.1;
    if (!settled) settledSince_ = ctx.time;
    setValue(settledValue_, ctx.time - settledSince_);
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    trace_.start(s_.trace);
    active_ = true;
    forward_ = direction(ctx) > 0;
    // The trailing leg steps: the rear foot forward, the front foot backward (feet together: the
    // `swing_leg`).
    {
      const double ahead = b_.ankle(ctx, kLeft).x() - b_.ankle(ctx, kRight).x();
      swing_ = std::abs(ahead) < 0.05 ? preferred_ : (ahead < 0) == forward_ ? kLeft : kRight;
    }
    takeoverSpeed_ = ctx.sensors.comVelocity.x();
    stepLength_ = 0.0;
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, out.defaults(i).target), out.scaleGains(i, 0.6);
    // Arms out a little toward the fall, for show and for balance.
    for (int s = 0; s < 2; ++s)
      if (b_.shoulder[s].ok()) out.setTarget(static_cast<size_t>(b_.shoulder[s].ch), forward_ ? -0.5 : 0.3);
    enter(kLift, ctx, out);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double inPhase = ctx.time - phaseStart();
    const int sw = swing_, st = other(swing_);
    switch (phase_) {
      case kLift:
        if (inPhase >= s_.liftTime) enter(kSwing, ctx, out);
        break;
      case kSwing:
        // Landed: the swing foot down after most of the step (or late in the swing).
        if (b_.footDown(ctx, sw) &&
            ((forward_ ? 1 : -1) * (b_.ankle(ctx, sw).x() - b_.ankle(ctx, st).x()) > s_.landFraction * stepLength_ ||
                                     inPhase > 0.4)) {
          enter(kAbsorb, ctx, out);
          char line[160];
          std::snprintf(line, sizeof line, "landed: step %.3f m (target %.3f m), take-over COM velocity %+.3f m/s",
                        b_.ankle(ctx, sw).x() - b_.ankle(ctx, st).x(), (forward_ ? 1 : -1) * stepLength_, takeoverSpeed_);
          ctx.world.log("trace", name(), line);
        } else if (inPhase > s_.swingTimeout) {
          return ControlStatus::Failed;
        }
        break;
      case kAbsorb:
        if (inPhase >= s_.absorbTime) enter(kHold, ctx, out);
        break;
      case kHold:
        // Still, and (backward: the body may pivot on the stepping foot) both feet down. Forward
        // with the closing step: both feet down and slower than `close_start_speed` (the shift's
        // ankle strategy takes the rest; waiting longer, the body rocks on the front foot).
        if (forward_ && s_.closeStep) {
          if ((ctx.sensors.comSpeed < s_.closeStartSpeed && b_.footDown(ctx, kLeft) && b_.footDown(ctx, kRight)) ||
              inPhase > 2.0)
            enter(kShift, ctx, out);
        } else if ((ctx.sensors.comSpeed < s_.stillSpeed &&
                    (forward_ || (b_.footDown(ctx, kLeft) && b_.footDown(ctx, kRight)))) ||
                   inPhase > 2.0) {
          enter(kLean, ctx, out);
        }
        break;
      case kLean: break;
      case kShift:
        // The COM over the front foot and slow: the back foot may lift.
        if (gather_.comOverFront(ctx, b_, inPhase) || inPhase > gather_.settings.shiftTime + 0.5)
          enter(kClose, ctx, out);
        break;
      case kClose:
        if (gather_.swingLanded(ctx, b_, inPhase)) enter(kCrouch, ctx, out);
        else if (gather_.swingTimedOut(inPhase)) return ControlStatus::Failed;
        break;
      case kCrouch: break;
    }
    if (phase_ >= kShift) {
      // The time in the phase now (a phase entered in this step starts at 0); the front foot is
      // the one that stepped.
      const Gather::Stage stage =
          phase_ == kShift ? Gather::kShift : phase_ == kClose ? Gather::kSwing : Gather::kSettle;
      gather_.apply(ctx, out, b_, stage, ctx.time - phaseStart());
      traceLine(ctx);
      return ControlStatus::Nominal;
    }

    if (phase_ == kLift || phase_ == kSwing) {
      // The step target, from the capture point (header comment).
      const Sensors& s = ctx.sensors;
      // The pendulum's height above the stance sole (robot.yaml: the sole 0.0702 m below the
      // ankle), not above y = 0: on the sequence's floor 0.85 m below the platform the world
      // height gave h = 0.3 and steps 45 % short, and the COM ran past the back foot.
      const double h = std::max(0.3, s.com.y() - (b_.ankle(ctx, st).y() - b_.soleDepth));
      const double stanceX = b_.ankle(ctx, st).x();
      const double cp = s.com.x() + s_.stepGain * s.comVelocity.x() * std::sqrt(h / kG);
      double target = forward_ ? cp + s_.forwardMargin : cp - s_.backwardMargin;
      const double dir = forward_ ? 1.0 : -1.0;
      const double longest = forward_ || s_.backMaxStep < 0.0 ? s_.maxStep : s_.backMaxStep;
      const double length = std::clamp(dir * (target - stanceX), s_.minStep, std::max(s_.minStep, longest));
      target = stanceX + dir * length;
      stepLength_ = length;
      // The swing thigh's world angle that puts the ankle there (two-link leg, knee k).
      const double k = phase_ == kLift ? (forward_ ? s_.liftKnee : s_.backLiftKnee) : s_.reachKnee;
      const double pitch = b_.pitch(ctx);
      const Vec3 hip = hipPosition(ctx);
      const double lt = b_.thigh, ls = b_.shank;
      const double R = std::hypot(lt + ls * std::cos(k), ls * std::sin(k));
      const double delta = std::atan2(ls * std::sin(k), lt + ls * std::cos(k));
      double phi = delta + std::asin(std::clamp((target - hip.x()) / R, -0.95, 0.95));
      // Lift first, mostly up. Backward, the thigh stays a little forward while the knee folds:
      // a thigh driven back with the foot still loaded pushes the body forward and lifts the
      // stance foot instead.
      if (phase_ == kLift) phi = forward_ ? 0.5 * phi + 0.15 : s_.backLiftThigh;
      out.setTarget(static_cast<size_t>(b_.leg[sw].hip.ch), pitch - phi);
      out.setTarget(static_cast<size_t>(b_.leg[sw].knee.ch), k);
      // The swing foot parallel to the ground: ankle = hip + knee − θp for a flat sole, a little toes-up.
      out.setTarget(static_cast<size_t>(b_.leg[sw].ankle.ch), (pitch - phi) + k - pitch + 0.1);
      // The stance hip holds the pelvis upright in the world (τ_stance = τ_torso − τ_swing).
      const double torso = torsoTorque(0.0, pitch, b_.pitchRate(ctx), s_.torsoKp, s_.torsoKd);
      const size_t sh = static_cast<size_t>(b_.leg[st].hip.ch);
      out.limp(sh);
      // Clamped (`stance_hip_limit`): with the weight on the heels or toes the stance foot is
      // barely loaded, and the swing hip's full reaction would kick it away.
      const double stanceTau = torso - servoTorque(out, ctx, b_.leg[sw].hip);
      out.addTorque(
          sh, s_.stanceHipLimit > 0.0 ? std::clamp(stanceTau, -s_.stanceHipLimit, s_.stanceHipLimit) : stanceTau);
    } else {
      // Double stance: the ankles damp the COM velocity, and both hips add the world-frame torso
      // torque toward the pelvis pitch of the phase (upright; forward in lean).
      // Backward, the COM comes to rest over the back foot with the front foot in the air: a
      // spring toward the middle of the ankles (`back_com_stiffness`) rolls it back gently onto
      // both feet, through the ankles of the feet on the ground.
      double tau =
          -(forward_ && s_.fwdComDamping >= 0.0 ? s_.fwdComDamping : s_.comDamping) * ctx.sensors.comVelocity.x();
      int down = 2;
      if (!forward_ || s_.fwdFeetDown) {
        const double mid = 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x());
        tau -= (forward_ ? s_.fwdComStiffness : s_.backComStiffness) * (ctx.sensors.com.x() - mid);
        down = std::max(1, (b_.footDown(ctx, kLeft) ? 1 : 0) + (b_.footDown(ctx, kRight) ? 1 : 0));
      }
      // Forward before the closing step, the hold already pitches the pelvis forward (as the lean):
      // the body rocks back onto the back foot, and an upright target would tip the trunk back.
      const double pitchTarget =
          phase_ == kLean || (phase_ == kHold && forward_ && s_.closeStep) ? -s_.pelvisLean : 0.0;
      const double torso = torsoTorque(pitchTarget, b_.pitch(ctx), b_.pitchRate(ctx), s_.torsoKp, s_.torsoKd);
      for (int l = 0; l < 2; ++l) {
        if ((forward_ && !s_.fwdFeetDown) || down == 2 || b_.footDown(ctx, l))
          addAnkleTorqueWithinFoot(ctx, out, b_.leg[l], tau / down, b_.heel, b_.toe, s_.copMargin);
        out.addTorque(static_cast<size_t>(b_.leg[l].hip.ch), 0.5 * torso);
      }
    }
    traceLine(ctx);
    return ControlStatus::Nominal;
  }

  void stop(const ControlContext&, ControlStatus) override { active_ = false; }

 private:
  double direction(const ControlContext& ctx) const {
    const Sensors& s = ctx.sensors;
    const double v = s.comVelocity.x();
    if (std::abs(v) > 0.05) return v;
    // Barely moving: the side of the feet the COM leans to.
    const double mid = 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x()) + 0.07;
    return s.com.x() - mid;
  }

  void traceLine(const ControlContext& ctx) {
    if (!trace_.due(ctx.time)) return;
    const int sw = swing_, st = other(swing_);
    trace_(ctx.world, name(), ctx.time,
           "%s com %+.3f v %+.3f swing %+.3f,%.3f%s stance %+.3f,%.3f%s pelvis %+.3f,%.3f pitch %+.3f S %+.3f step %.3f",
           kPhaseNames[phase_], ctx.sensors.com.x(), ctx.sensors.comVelocity.x(), b_.ankle(ctx, sw).x(), b_.ankle(ctx, sw).y(),
           b_.footDown(ctx, sw) ? "*" : " ", b_.ankle(ctx, st).x(), b_.ankle(ctx, st).y(), b_.footDown(ctx, st) ? "*" : " ",
           hipPosition(ctx).x(), hipPosition(ctx).y(), b_.pitch(ctx), ctx.sensors.comSupportDistance, stepLength_);
  }

  Vec3 hipPosition(const ControlContext& ctx) const {
    return Biped::body(ctx, b_.pelvis).p;  // the pelvis frame sits at the midpoint of the hip joints
  }

  void enter(Phase p, const ControlContext& ctx, ControlOutput& out) {
    phase_ = p;
    setPhase(kPhaseNames[p], ctx.time);
    const int sw = swing_, st = other(swing_);
    auto ch = [](Dof d) { return static_cast<size_t>(d.ch); };
    switch (p) {
      case kLift:
        out.scaleGains(ch(b_.leg[sw].hip), 1.0);
        out.scaleGains(ch(b_.leg[sw].knee), 1.0);
        out.scaleGains(ch(b_.leg[sw].ankle), 0.5);
        out.setTarget(ch(b_.leg[st].knee), forward_ ? s_.stanceKnee : s_.backStanceKnee);
        out.scaleGains(ch(b_.leg[st].knee), 1.2);
        out.setTarget(ch(b_.leg[st].ankle), Biped::q(ctx, b_.leg[st].ankle));
        out.scaleGains(ch(b_.leg[st].ankle), s_.ankleStiffness);
        out.setTarget(ch(b_.waist), 0.0);
        out.scaleGains(ch(b_.waist), 1.0);
        break;
      case kSwing: break;
      case kAbsorb:
      case kHold:
        // Hold every leg joint where it is: the two legs and the ground make a stiff frame.
        for (int l = 0; l < 2; ++l) {
          for (Dof d : {b_.leg[l].hip, b_.leg[l].knee}) {
            out.setTarget(ch(d), Biped::q(ctx, d));
            out.scaleGains(ch(d), forward_ && s_.fwdLegStiffness >= 0.0 ? s_.fwdLegStiffness : s_.holdLegStiffness);
          }
          out.setTarget(ch(b_.leg[l].ankle), Biped::q(ctx, b_.leg[l].ankle));
          out.scaleGains(ch(b_.leg[l].ankle), s_.ankleStiffness);
          landingHip_[l] = Biped::q(ctx, b_.leg[l].hip);
        }
        break;
      case kLean:
        // Trunk forward: both hips flex by `lean` (the thighs stay: the pelvis pitches forward)
        // and the waist bends.
        for (int l = 0; l < 2; ++l) out.setTarget(ch(b_.leg[l].hip), landingHip_[l] - s_.pelvisLean);
        out.setTarget(ch(b_.waist), s_.lean);
        break;
      case kShift: gather_.start(ctx, out, b_, sw); break;
      case kClose: gather_.startSwing(ctx, b_); break;
      case kCrouch: gather_.startSettle(ctx, b_); break;
    }
  }

  Biped b_;
  Settings s_{};
  int swing_ = kLeft, preferred_ = kLeft;
  Trace trace_;
  int forwardValue_ = -1, leanValue_ = -1, stepValue_ = -1, speedValue_ = -1, settledValue_ = -1;
  double settledSince_ = 0.0;
  Gather gather_;  // the closing step

  Phase phase_ = kLift;
  bool active_ = false, forward_ = true;
  double takeoverSpeed_ = 0.0, stepLength_ = 0.0, landingHip_[2]{};
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-protective-step", "0.1.0",
                STUNTMAN_TYPE(Actuator, "protective_step", ProtectiveStep, kParams.decls,
                              "a balance-restoring step forward or backward, scaled by the COM velocity (§4.2.9)"))
