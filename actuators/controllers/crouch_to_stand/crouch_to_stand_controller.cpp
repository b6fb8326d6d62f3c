// The `crouch_to_stand` controller (§4.2.10 of The Virtual Stuntman): from a crouch — any
// balanced posture with the feet on the ground (sit-to-crouch, kneel-to-crouch, double-stance-to-
// crouch and a forward protective step hand over such states) — to an upright stance. It is a
// continuous controller ("C" in Fig. 5): the control is tightly coupled with the COM sensors.
//
// Method (sagittal_biped.hpp for angles and signs):
//   rise     every leg and trunk DOF goes from its angle at take-over q_i(0) to upright along a
//            min-jerk blend, q_i*(t) = (1 − s(t)) q_i(0), s = smooth(t / T), with
//            (to `final_knee`, `final_hip` for the legs: slightly soft), with
//            T = max(min_duration, max_i |q_i(0)| / rise_rate) — the deeper the crouch, the slower;
//   balance  the ankles hold the COM over the feet by the ankle strategy in COM form
//                τ_body = −(m g d + k_x (d − d_ref) + b_x ḋ),
//            d the COM's horizontal offset from the mean ankle, d_ref = `com_offset` (middle of the
//            feet, toward the balance controller's 0.06 rad lean at the end), shared by the ankles
//            as direct torques (their servos keep only a damper); and the hips shift the trunk
//            against the same error, Δq_hip = k_h (d − d_ref) + b_h ḋ (a COM too far forward
//            extends the hips: the trunk goes back);
//   settle   after T the targets stay upright and the ankles keep balancing until O holds.
// Hand-over (ours): the controller before it leaves every joint under its own law — in a crouch
// off a seat the hips hold the trunk by a direct torque and the ankles by a stiff servo plus a
// catch — and switching all of that at once to the laws above steps the joint torques: the light
// feet pitch, the toes or heels unload and S shrinks under c within one control step (E fails
// 5 ms in). So for the first `handover_time` every channel's torque is blended linearly from the
// previous controller's last command, frozen (target, gains, direct torque), to this one's,
//     τ = (1 − w) [kp0 (q0* − q) − kd0 q̇ + τ0] + w [kp1 (q1* − q) − kd1 q̇ + τ1],  w = smooth(t / T_h),
// written as one PD command (kp = (1 − w) kp0 + w kp1, likewise kd, kp q* the blended kp q*), so
// the supervisor's servo evaluates it at every integrator stage.
// Asymmetric legs (a forward protective step) are straightened each on its own.
#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  double riseRate, minDuration, comOffset, comK, comB, hipK, hipB, finalKnee, finalHip, legStiffness, armStiffness,
      copMargin, trace, ankleDamping, handoverTime, ankleInversionStiffness;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"rise_rate", &Settings::riseRate, "0.9", "rad/s", 0.05, 10.0, "how fast the largest joint angle unfolds"},
    {"min_duration", &Settings::minDuration, "1.2", "s", 0.1, 20.0, "shortest rise"},
    {"com_offset", &Settings::comOffset, "0.07", "m", -0.2, 0.3, "COM target ahead of the ankles, d_ref"},
    {"com_stiffness", &Settings::comK, "500", "N", 0.0, 1e5, "k_x of the ankle strategy, N*m per m"},
    {"com_damping", &Settings::comB, "250", "N*s", 0.0, 1e5, "b_x of the ankle strategy, N*m per m/s"},
    {"hip_gain", &Settings::hipK, "2.0", "rad/m", 0.0, 100.0, "k_h: hip extension per m of COM error"},
    {"hip_damping", &Settings::hipB, "0.5", "rad*s/m", 0.0, 100.0, "b_h: hip extension per m/s of COM velocity"},
    {"final_knee", &Settings::finalKnee, "0.08", "rad", -0.05, 0.5,
     "knee flexion at the end (slightly soft: E's 0.03 rad straightness bound stays clear)"},
    {"final_hip", &Settings::finalHip, "-0.04", "rad", -0.5, 0.3, "hip angle at the end"},
    {"leg_stiffness", &Settings::legStiffness, "1.0", "", 0.0, 10.0, "× the model's gains on hips, knees, waist"},
    {"arm_stiffness", &Settings::armStiffness, "0.5", "", 0.0, 10.0, "× the model's gains on the arms"},
    {"cop_margin", &Settings::copMargin, "-1", "m", -1.0, 0.1,
     "the ankle strategy keeps each foot's centre of pressure this far inside heel and toe (-1: unclamped)"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the COM error and targets every this many s (0: off)"},
    {"ankle_damping", &Settings::ankleDamping, "0.3", "", 0.0, 10.0, "× the model's kd as the ankle servos' damper"},
    {"ankle_inversion_stiffness", &Settings::ankleInversionStiffness, "1.0", "", 0.0, 10.0,
     "× the model's gains on a 3D ankle's inversion DOF (the robot has none)"},
    {"handover_time", &Settings::handoverTime, "0.3", "s", 0.0, 5.0,
     "time over which the joint torques blend from the previous controller's last command (0: switch at once)"},
});

class CrouchToStand : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    declarePhases({"rise", "settle"});
    offsetValue_ = declareValue("crouch_to_stand.com_offset");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    b_.resolve(ctx.model, channels);
    body_ = BodyModel::fromModel(ctx.model, channels);
    // The hand-over's buffers, sized once (the step loop does not allocate).
    from_.assign(channels.size(), Command{});
    own_.assign(channels.size(), Command{});
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    trace_.start(s_.trace);
    // The previous controller's last command (its direct torques are not cleared until our step).
    for (size_t i = 0; i < out.size() && i < from_.size(); ++i) from_[i] = Command::of(out[i]);
    // The posture at take-over, and the rise time it needs.
    double largest = 0.0;
    for (int s = 0; s < 2; ++s) {
      hip0_[s] = Biped::q(ctx, b_.leg[s].hip);
      knee0_[s] = Biped::q(ctx, b_.leg[s].knee);
      largest = std::max({largest, std::abs(hip0_[s]), std::abs(knee0_[s])});
    }
    waist0_ = Biped::q(ctx, b_.waist);
    back0_ = Biped::q(ctx, b_.back);
    largest = std::max({largest, std::abs(waist0_), std::abs(back0_)});
    duration_ = std::max(s_.minDuration, largest / s_.riseRate);
    // Gains: legs and trunk firm, arms softer at rest, ankles torque-driven with a damper.
    for (size_t i = 0; i < out.size(); ++i)
      out.scaleGains(i, s_.armStiffness), out.setTarget(i, out.defaults(i).target);
    for (int s = 0; s < 2; ++s) {
      out.scaleGains(static_cast<size_t>(b_.leg[s].hip.ch), s_.legStiffness);
      out.scaleGains(static_cast<size_t>(b_.leg[s].knee.ch), s_.legStiffness);
      const size_t a = static_cast<size_t>(b_.leg[s].ankle.ch);
      out.setGains(a, 0.0, s_.ankleDamping * out.defaults(a).kd);
    }
    out.scaleGains(static_cast<size_t>(b_.waist.ch), s_.legStiffness);
    if (b_.back.ok()) out.scaleGains(static_cast<size_t>(b_.back.ch), s_.legStiffness);
    // A 3D body's other leg and trunk DOFs (hip abduction and twist, waist bend and twist) hold
    // their rest angles as firmly as the legs (the robot has none).
    auto firm = [&](const JointChannels& j) {
      for (int i = 1; i < j.count; ++i) out.scaleGains(static_cast<size_t>(j[i].ch), s_.legStiffness);
    };
    for (const LegModel& leg : body_.leg) {
      firm(leg.hip);
      // The ankle's inversion is held at `ankle_inversion_stiffness` × the model's gains: those suit
      // a light foot in the air, and a loaded foot on them rolls onto its edge while the legs
      // straighten (the base of support shrinks to that edge and the COM leaves it).
      for (int i = 1; i < leg.ankle.count; ++i) out.scaleGains(static_cast<size_t>(leg.ankle[i].ch), s_.ankleInversionStiffness);
    }
    firm(body_.waist);
    for (size_t i = 0; i < out.size() && i < own_.size(); ++i) own_[i] = Command::of(out[i]);
    setPhase("rise", ctx.time);
  }

  void updateValues(const ControlContext& ctx) override { setValue(offsetValue_, comError(ctx)); }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    // During the hand-over the channels hold a blend: first our own targets and gains again
    // (every step, so that the first step after the blend has exactly ours).
    const bool blending = ctx.controllerTime < s_.handoverTime && own_.size() == out.size();
    if (own_.size() == out.size())
      for (size_t i = 0; i < out.size(); ++i) own_[i].apply(out[i]);
    const double s = smooth(ctx.controllerTime / duration_);
    if (ctx.controllerTime >= duration_) setPhase("settle", ctx.time);

    // Balance: the COM error over the feet.
    const double err = comError(ctx);
    const double errRate = ctx.sensors.comVelocity.dot(ctx.sensors.heading);
    const double hipShift = smooth(ctx.controllerTime / 0.3) * std::clamp(s_.hipK * err + s_.hipB * errRate, -0.4, 0.4);

    // Rise: every joint unfolds toward upright.
    for (int l = 0; l < 2; ++l) {
      out.setTarget(static_cast<size_t>(b_.leg[l].hip.ch), lerp(hip0_[l], s_.finalHip, s) + hipShift);
      out.setTarget(static_cast<size_t>(b_.leg[l].knee.ch), lerp(knee0_[l], s_.finalKnee, s));
    }
    out.setTarget(static_cast<size_t>(b_.waist.ch), (1.0 - s) * waist0_);
    if (b_.back.ok()) out.setTarget(static_cast<size_t>(b_.back.ch), (1.0 - s) * back0_);

    // The ankle strategy, shared by the feet on the ground.
    const double massAbove = b_.mass - b_.footMass;
    const double tau = ankleStrategy(massAbove, err + s_.comOffset, s_.comOffset, errRate, s_.comK, s_.comB);
    const int down = (b_.footDown(ctx, kLeft) ? 1 : 0) + (b_.footDown(ctx, kRight) ? 1 : 0);
    for (int l = 0; l < 2; ++l)
      if (down == 0 || b_.footDown(ctx, l))
        addAnkleTorqueWithinFoot(ctx, out, b_.leg[l], tau / std::max(1, down), b_.heel, b_.toe, s_.copMargin);
    if (trace_.due(ctx.time)) {
      trace_(ctx.world, name(), ctx.time,
             "s %.2f  d-d_ref %+.3f  ddot %+.3f  ankle tau %+.1f  hip shift %+.3f  pitch %+.3f  support %+.3f "
             "%d (%d points)",
             s, err, errRate, tau, hipShift, b_.pitch(ctx), ctx.sensors.comSupportDistance,
             ctx.sensors.comInSupport ? 1 : 0, ctx.sensors.contact(BodyGroup::Feet).points);
    }
    if (blending) blendFromPrevious(smooth(ctx.controllerTime / s_.handoverTime), out);
    return ControlStatus::Nominal;
  }

 private:
  // One channel's command as a law τ = kp (target − q) − kd q̇ + torque (a servo off: kp = kd = 0).
  struct Command {
    double target = 0.0, kp = 0.0, kd = 0.0, torque = 0.0;
    static Command of(const DofCommand& d) {
      return d.servo ? Command{d.target, d.kp, d.kd, d.torque} : Command{d.target, 0.0, 0.0, d.torque};
    }
    // Our own target and gains back on the channel (the torque is the step's own).
    void apply(DofCommand& d) const {
      d.target = target, d.kp = kp, d.kd = kd;
      d.servo = true;
    }
  };

  // The hand-over blend (header comment): (1 − w) × the previous command + w × ours, as one law.
  void blendFromPrevious(double w, ControlOutput& out) const {
    for (size_t i = 0; i < out.size(); ++i) {
      const Command& a = from_[i];
      const Command b = Command::of(out[i]);
      DofCommand& d = out[i];
      d.kp = (1.0 - w) * a.kp + w * b.kp;
      d.kd = (1.0 - w) * a.kd + w * b.kd;
      const double kpTarget = (1.0 - w) * a.kp * a.target + w * b.kp * b.target;
      d.target = d.kp > 1e-12 ? kpTarget / d.kp : b.target;
      d.torque = (1.0 - w) * a.torque + w * b.torque;
      d.servo = true;
    }
  }

  // d − d_ref: the COM ahead of the mean ankle of the feet on the ground along the heading (the
  // planar robot's +x), minus the target.
  double comError(const ControlContext& ctx) const {
    const Vec3& f = ctx.sensors.heading;
    double x = 0.0;
    int n = 0;
    for (int l = 0; l < 2; ++l)
      if (b_.footDown(ctx, l)) x += b_.ankle(ctx, l).dot(f), ++n;
    if (n == 0) x = 0.5 * (b_.ankle(ctx, kLeft).dot(f) + b_.ankle(ctx, kRight).dot(f)), n = 1;
    return ctx.sensors.com.dot(f) - x / n - s_.comOffset;
  }

  Biped b_;
  BodyModel body_;
  Settings s_{};
  int offsetValue_ = -1;
  Trace trace_;
  double hip0_[2]{}, knee0_[2]{}, waist0_ = 0.0, back0_ = 0.0, duration_ = 1.0;
  std::vector<Command> from_, own_;  // per channel: the previous controller's last command, ours
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-crouch-to-stand", "0.1.0",
                STUNTMAN_TYPE(Actuator, "crouch_to_stand", CrouchToStand, kParams.decls,
                              "rises from a balanced crouch to an upright stance (Faloutsos et al. 2001, §4.2.10)"))
