// The `sit_to_crouch` controller (§4.2.3 of The Virtual Stuntman, Faloutsos et al. 2001): from
// sitting on a chair, lean forward until the character is in a balanced crouch, "so as to ensure a
// more balanced final posture" for the crouch-to-stand controller that follows (§5.1). Voluntary
// (goal `lean`), with time and sensor transitions (Fig. 5: "SitToCrouch 1 T & S"; the robot's
// version has three poses, all data in assets/controllers/robot/sit_to_crouch.yaml):
//   lean    on the seat: the pelvis tilts forward, the trunk follows, the feet are drawn back
//           under the knees and the arms reach forward, level — c travels forward over the feet;
//   lift    once c is well inside S, slow and the feet flat: the knees extend a little and the
//           hips leave the seat (seat-off);
//   crouch  hold the crouch until O (projection(c) ∈ S_s, off the seat, still) holds; 4 s in all.
//
// What the data cannot say (feedback on top of the poses, §4: "each state ... can depend on
// feedback parameters"):
//  * The pelvis tilt is closed-loop, in the world frame. An open-loop hip target tips the pelvis
//    by whatever the thighs allow: from the seat stand_to_sit leaves, full hip flexion throws the
//    legs up and lands the robot on its hands with the pelvis far forward. Instead the hips hold
//    the pelvis's world pitch θp (sagittal_biped.hpp) with the torso law of SIMBICON (Yin, Loken,
//    van de Panne 2007), their own servos reduced to a damper:
//        τ_hips = K_t (θp* − θp) − D_t θ̇p,    split equally (`tilt_stiffness`, `tilt_damping`),
//    the part −D_t q̇_hip of the damping by the hip servos' kd (see adjust()).
//    The reference θp* eases (min-jerk, over `lean_time`) from its value at each state's entry to
//    a forward tilt of `lean_tilt` in the first state and `lift_tilt` in the later ones; off the
//    seat (from the second state on) the trunk also balances the centre of mass, the hip
//    strategy as in crouch_to_stand:
//        tilt* = clamp(lift_tilt + k_h (d_0 − d) − b_h ḋ, 0, max_tilt)    (`hip_gain`, `hip_damping`),
//    a c behind the middle of the feet tilting the trunk further forward, within E's v^u_y > 0.7.
//  * Once projection(c) ∈ S, the ankles catch the centre of mass over the middle of the feet
//    instead of letting the forward swing carry it past the toes,
//        τ_body = −(K (d − d_0) + D ḋ),  split equally over the ankles (an ankle torque pitches the
//    body above it forwards, sagittal_biped.hpp: τ_body < 0 plantarflexes, pushing c back), where d
//    is the horizontal offset of c from the mean ankle along the heading, d_0 the middle of the
//    foot (`catch_offset`), K = `catch_stiffness`, D = `catch_damping`. While the hips still touch
//    the seat the feet carry little weight and only the backward half acts (τ_body ≤ 0): a torque
//    pulling c forward would slide the feet forward instead. Each ankle's total torque (servo and
//    catch) stays within what its foot can hold flat, −N (toe − m) ≤ τ ≤ N (−heel − m), N the
//    foot's normal load, m = `cop_margin`: beyond, the heel or the toes lift and S collapses.
// On activation every channel first returns to the model's rest targets and gains.
//
// Frames and units: world frame, y up, pitch counter-clockwise about +z (a forward tilt is a
// negative θp); m, m/s, rad, N*m.
#include "stuntman/biped/sagittal_biped.hpp"
#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"
#include "stuntman/trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;

struct Settings {
  double stiffness, damping, offset, leanTilt, liftTilt, hipGain, hipDamping, maxTilt, leanTime, tiltStiffness,
      tiltDamping, heel, toe, copMargin, settleSupport, trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"catch_stiffness", &Settings::stiffness, "1500", "N*m/m", 0.0, 1e5, "K of the ankle catch"},
    {"catch_damping", &Settings::damping, "600", "N*m*s/m", 0.0, 1e5, "D of the ankle catch"},
    {"catch_offset", &Settings::offset, "0.08", "m", -0.5, 0.5,
     "where the catch holds c: ahead of the ankles along the heading (the middle of the robot's foot)"},
    {"lean_tilt", &Settings::leanTilt, "0.5", "rad", -0.5, 1.5, "the pelvis's forward tilt (world) on the seat"},
    {"lift_tilt", &Settings::liftTilt, "0.45", "rad", -0.5, 1.5,
     "the pelvis's forward tilt (world) once the hips leave the seat"},
    {"hip_gain", &Settings::hipGain, "2.0", "rad/m", 0.0, 100.0,
     "extra forward tilt per m of c behind catch_offset, off the seat"},
    {"hip_damping", &Settings::hipDamping, "0.5", "rad*s/m", 0.0, 100.0, "its damping on the COM's forward speed"},
    {"max_tilt", &Settings::maxTilt, "0.75", "rad", 0.0, 1.5,
     "the largest tilt reference (E asks v^u_y > 0.7: below 0.795)"},
    {"lean_time", &Settings::leanTime, "1.2", "s", 0.05, 10.0, "time over which the tilt reference eases to lean_tilt"},
    {"tilt_stiffness", &Settings::tiltStiffness, "1800", "N*m/rad", 0.0, 1e5,
     "K_p of the torso law (both hips together)"},
    {"tilt_damping", &Settings::tiltDamping, "180", "N*m*s/rad", 0.0, 1e5, "K_d of the torso law (both hips together)"},
    {"heel", &Settings::heel, "-0.055", "m", -0.5, 0.0, "the heel's offset from the ankle along the heading"},
    {"toe", &Settings::toe, "0.219", "m", 0.0, 0.5, "the toe's offset from the ankle along the heading"},
    {"cop_margin", &Settings::copMargin, "0.03", "m", 0.0, 0.2,
     "the ankle torque keeps the centre of pressure this far inside heel and toe"},
    {"settle_support", &Settings::settleSupport, "0.2", "m", 0.0, 1.0,
     "support.length that counts as both feet flat for sit_to_crouch.settled"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the tilt law and the catch every this many s (0: off)"},
});

class SitToCrouchController : public PoseController {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    settledValue_ = declareValue("sit_to_crouch.settled");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    try {
      robot_.resolve(ctx.model, channels);
    } catch (const Error& e) {
      throw SceneError(params().where("lean_tilt"), e.message());
    }
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    trace_.start(s_.trace);
    out.resetToDefaults();
    PoseController::start(ctx, out);
    refState_ = -1;
    pitchRef_ = robot_.pitch(ctx);
    settledSince_ = ctx.time;
  }

  // sit_to_crouch.settled (s): how long c has stayed in S_s with both feet flat (S at least
  // `settle_support` long), without a break — O asks for a crouch that holds, not an instant.
  void updateValues(const ControlContext& ctx) override {
    const Sensors& s = ctx.sensors;
    const Vec2 heading(s.heading.x(), s.heading.z());
    const bool flat = s.comInShrunk && s.support.extent(heading) > s_.settleSupport;
    if (!flat) settledSince_ = ctx.time;
    setValue(settledValue_, ctx.time - settledSince_);
  }

 protected:
  void adjust(const ControlContext& ctx, int state, ControlOutput& out) override {
    const Sensors& s = ctx.sensors;
    if (ctx.system.bodies.size() != ctx.model.bodies.size()) return;
    // The tilt reference θp*: from its value at each state's entry to the state's tilt (the first
    // state's `lean_tilt`, then `lift_tilt`), eased over `lean_time`.
    if (state != refState_) {
      refState_ = state;
      refStart_ = pitchRef_;
      refTime_ = ctx.time;
    }
    const double tiltGoal = state == 0 ? s_.leanTilt : s_.liftTilt;
    pitchRef_ = biped::lerp(refStart_, -tiltGoal, biped::smooth((ctx.time - refTime_) / s_.leanTime));
    // Off the seat the trunk also balances: c behind the middle of the feet tilts it further
    // forward (the hip strategy, as in crouch_to_stand), within E's tilt.
    const Vec3 ankle = 0.5 * (robot_.ankle(ctx, biped::kLeft) + robot_.ankle(ctx, biped::kRight));
    const double d = (s.com - ankle).dot(s.heading), dDot = s.comVelocity.dot(s.heading);
    double pitchRef = pitchRef_;
    if (state > 0)
      pitchRef = -std::clamp(-pitchRef_ + s_.hipGain * (s_.offset - d) - s_.hipDamping * dDot, 0.0, s_.maxTilt);
    const double pitchRate = robot_.pitchRate(ctx);
    const double tauTorso =
        biped::torsoTorque(pitchRef, robot_.pitch(ctx), pitchRate, s_.tiltStiffness, s_.tiltDamping);
    // The damping, split: θ̇p = q̇_hip + θ̇_thigh. The hip servo (evaluated at every integrator
    // stage) damps q̇_hip and only the thigh's slow rate is a direct torque. As one direct torque,
    // held over the 5 ms control step, D θ̇p on the light pelvis is past the sampled damper's
    // stability bound: the pelvis chattered at ±3.5 rad/s, step to step, through the lift and
    // crouch (the trunk's mean tilt overshooting E's 0.7, the feet unloading at the hand-over).
    for (const biped::Leg& leg : robot_.leg) {
      const double hipRate = biped::Biped::qd(ctx, leg.hip);
      out.setGains(static_cast<size_t>(leg.hip.ch), 0.0, 0.5 * s_.tiltDamping);
      out.addTorque(static_cast<size_t>(leg.hip.ch), 0.5 * (tauTorso + s_.tiltDamping * hipRate));
    }
    if (trace_.due(ctx.time)) {
      trace_(ctx.world, name(), ctx.time,
             "state %d  d %+.3f  ddot %+.3f  pitch %+.3f (ref %+.3f)  rate %+.2f  hips tau %+.1f  support %+.3f "
             "(%d points)  hip seat %d",
             state, d, dDot, robot_.pitch(ctx), pitchRef, pitchRate, tauTorso, s.comSupportDistance,
             s.contact(BodyGroup::Feet).points, s.touch[static_cast<int>(BodyGroup::Hip)].active ? 1 : 0);
    }
    if (!s.comInSupport) return;
    // The catch, on d and ḋ (the COM from the mean ankle along the heading; the feet are still).
    double tauBody = -(s_.stiffness * (d - s_.offset) + s_.damping * dDot);
    // On the seat the feet carry little weight: a torque pulling c forward would only slide them.
    if (s.touch[static_cast<int>(BodyGroup::Hip)].active) tauBody = std::min(0.0, tauBody);
    // An ankle torque τ pitches the body above it forwards by τ (sagittal_biped.hpp): a negative
    // one plantarflexes, pushing the body back. The foot holds only what keeps its centre of
    // pressure between heel and toe (−N (toe − m) ≤ τ ≤ N (−heel − m), N its normal load, m the
    // margin): beyond, the heel or the toes lift, S collapses to the other end and c leaves it.
    for (const biped::Leg& leg : robot_.leg)
      biped::addAnkleTorqueWithinFoot(ctx, out, leg, 0.5 * tauBody, s_.heel, s_.toe, s_.copMargin);
  }

 private:
  Settings s_{};
  Trace trace_;
  int settledValue_ = -1;
  double settledSince_ = 0.0;  // s
  biped::Biped robot_;
  int refState_ = -1;                                       // the state whose reference is being eased
  double pitchRef_ = 0.0, refStart_ = 0.0, refTime_ = 0.0;  // rad, rad, s
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-sit-to-crouch", "0.1.0",
                STUNTMAN_TYPE(Actuator, "sit_to_crouch", SitToCrouchController, kParams.decls,
                              "lean forward from sitting into a balanced crouch (Faloutsos et al. 2001, §4.2.3)"))
