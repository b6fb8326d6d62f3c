// The `supine_to_kneel` controller (§4.2.4 of The Virtual Stuntman, Faloutsos et al. 2001, the
// two-dimensional model): from lying on the back, rise to a kneeling position. A pose controller
// (Fig. 5: "SupineToKneel 10 T & S") whose poses and time/sensor transitions are data, in
// assets/controllers/robot/supine_to_kneel.yaml, with feedback added here (a state "can depend on
// feedback", §4). The robot rocks up (the YAML file's header): the rock's switching points are
// the pelvis and thorax pitch below, the squat uses the ankle strategy and the kneel the torso law.
//   values   s2k.pitch (pelvis pitch θp in (−π/2, 3π/2], rad: lying on the back is π/2),
//            s2k.pitch_rate (rad/s), s2k.com_ahead (COM ahead of the mean ankle, m) and s2k.trunk
//            (thorax world pitch, rad), for the transitions;
//   balance  (states in `balance_states`) the ankles hold the COM `com_ahead` m ahead of the
//            ankles by the ankle strategy in COM form (planar_biped.hpp), τ = −(k (d − d_ref) + b ḋ),
//            shared by the feet on the ground;
//   torso    (states in `torso_states`) SIMBICON's torso law through both hips holds the pelvis
//            pitch at `torso_pitch` (the knees and toes, or the feet, are the base); in
//            `sit_states` it sits the pelvis up to `sit_pitch`, its torque bounded by `sit_torque`
//            (the straight legs are the base: more lifts them); its flexing part fades out over
//            the last 0.15 rad of the hip's range (the scene does not enforce joint limits);
//   arms     (states in `arm_states`) the upper arms servo to the world angle `arm_angle`;
//   legs     (states in `draw_states`) leg IK draws the ankles along the ground to `draw_to` ahead
//            of the hip joints; (states in `plant_states`) it holds them where they were at entry
//            while the arms turn to `press_arm` (a press on the hands).
// Joint torques only: PD targets and gains from the poses, added ankle and hip torques.
#include "../planar_biped/planar_biped.hpp"

#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

const ParamDecl kParams[] = {
    {"balance_states", STUNTMAN_PARAM_STRING_LIST, "[squat]", "", 0, 0, "states in which the ankles hold the COM over the feet"},
    {"com_ahead", STUNTMAN_PARAM_DOUBLE, "0.08", "m", -0.2, 0.3, "COM target ahead of the mean ankle in those states"},
    {"com_stiffness", STUNTMAN_PARAM_DOUBLE, "800", "N", 0.0, 1e5, "ankle strategy k, N*m per m"},
    {"com_damping", STUNTMAN_PARAM_DOUBLE, "200", "N*s", 0.0, 1e5, "ankle strategy b, N*m per m/s"},
    {"torso_states", STUNTMAN_PARAM_STRING_LIST, "[kneel, settle]", "", 0, 0, "states in which the torso law holds the pelvis pitch"},
    {"torso_pitch", STUNTMAN_PARAM_DOUBLE, "-0.2", "rad", -1.5, 1.5, "pelvis pitch held by the torso law"},
    {"torso_stiffness", STUNTMAN_PARAM_DOUBLE, "600", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", STUNTMAN_PARAM_DOUBLE, "80", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"sit_states", STUNTMAN_PARAM_STRING_LIST, "[sit]", "", 0, 0, "states in which the torso law sits the pelvis up"},
    {"sit_pitch", STUNTMAN_PARAM_DOUBLE, "0.4", "rad", -1.5, 1.5, "pelvis pitch the torso law sits up to"},
    {"sit_torque", STUNTMAN_PARAM_DOUBLE, "1000", "N*m", 0.0, 1e4, "bound on the sitting torso law's torque (both hips): below what the legs' weight anchors"},
    {"arm_states", STUNTMAN_PARAM_STRING_LIST, "[press]", "", 0, 0, "states in which the upper arms servo to a world angle"},
    {"arm_angle", STUNTMAN_PARAM_DOUBLE, "-0.4", "rad", -3.2, 3.2, "upper arms' world angle in those states (0 straight down, < 0 back)"},
    {"arm_time", STUNTMAN_PARAM_DOUBLE, "0.8", "s", 0.05, 5.0, "min-jerk blend to that angle from the angle at entry"},
    {"draw_states", STUNTMAN_PARAM_STRING_LIST, "[]", "", 0, 0, "states in which the ankles are drawn along the ground toward the hips (leg IK)"},
    {"draw_to", STUNTMAN_PARAM_DOUBLE, "0.15", "m", -0.3, 1.0, "ankles' final distance ahead of the hip joints"},
    {"draw_time", STUNTMAN_PARAM_DOUBLE, "1.0", "s", 0.05, 5.0, "min-jerk blend of the draw"},
    {"plant_states", STUNTMAN_PARAM_STRING_LIST, "[]", "", 0, 0, "states in which the ankles stay where they are at entry (leg IK) and the arms press"},
    {"press_arm", STUNTMAN_PARAM_DOUBLE, "0.0", "rad", -3.2, 3.2, "upper arms' world angle the press ends at"},
    {"press_time", STUNTMAN_PARAM_DOUBLE, "1.0", "s", 0.05, 5.0, "min-jerk blend of the press"},
    {"trace", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 10.0, "log the state's measurements every this many s (0: off)"},
};

constexpr double kAnkleHeight = 0.0702;  // robot.yaml: the ankle above a flat sole, m

// legIk (planar_biped.hpp) with a folded leg's shorter reach (0.06 m) and the knee within 2.95.
LegAngles foldedLegIk(Vec3 d, double pitch) {
  const double L = std::clamp(std::hypot(d.x(), d.y()), 0.06, kThigh + kShank - 1e-3);
  const double c = std::clamp((kThigh * kThigh + kShank * kShank - L * L) / (2 * kThigh * kShank), -1.0, 1.0);
  LegAngles a;
  a.knee = std::min(2.95, kPi - std::acos(c));
  const double phi = std::atan2(d.x(), -d.y()) + std::atan2(kShank * std::sin(a.knee), kThigh + kShank * std::cos(a.knee));
  a.hip = std::clamp(pitch - phi, -2.09, 0.35);
  a.ankle = a.hip + a.knee - pitch;
  return a;
}

double angleOf(const ControlContext& c, int body) {
  const Mat3& R = Biped::body(c, body).R;
  return std::atan2(R(1, 0), R(0, 0));
}

class SupineToKneelController : public PoseController {
 public:
  SupineToKneelController() {
    pitchValue_ = declareValue("s2k.pitch");
    rateValue_ = declareValue("s2k.pitch_rate");
    comValue_ = declareValue("s2k.com_ahead");
    trunkValue_ = declareValue("s2k.trunk");
  }

  void configure(const Params& p) override {
    balanceNames_ = p.getStrings("balance_states");
    torsoNames_ = p.getStrings("torso_states");
    sitNames_ = p.getStrings("sit_states");
    sitPitch_ = p.getDouble("sit_pitch");
    sitTorque_ = p.getDouble("sit_torque");
    armNames_ = p.getStrings("arm_states");
    drawNames_ = p.getStrings("draw_states");
    plantNames_ = p.getStrings("plant_states");
    drawTo_ = p.getDouble("draw_to");
    drawTime_ = p.getDouble("draw_time");
    pressArm_ = p.getDouble("press_arm");
    pressTime_ = p.getDouble("press_time");
    armAngle_ = p.getDouble("arm_angle");
    armTime_ = p.getDouble("arm_time");
    comAhead_ = p.getDouble("com_ahead");
    comK_ = p.getDouble("com_stiffness");
    comB_ = p.getDouble("com_damping");
    torsoPitch_ = p.getDouble("torso_pitch");
    torsoK_ = p.getDouble("torso_stiffness");
    torsoD_ = p.getDouble("torso_damping");
    trace_ = p.getDouble("trace");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    b_.resolve(ctx.model, channels);
    thorax_ = ctx.model.bodyIndex("thorax");
    if (thorax_ < 0) throw Error("supine_to_kneel: the model has no body 'thorax'");
    auto states = [&](const std::vector<std::string>& names) {
      std::vector<int> ids;
      for (const std::string& n : names) {
        const int s = machine().find(n);
        if (s < 0) throw Error("supine_to_kneel: no state '" + n + "' in " + spec().file);
        ids.push_back(s);
      }
      return ids;
    };
    balanceStates_ = states(balanceNames_);
    torsoStates_ = states(torsoNames_);
    sitStates_ = states(sitNames_);
    armStates_ = states(armNames_);
    drawStates_ = states(drawNames_);
    plantStates_ = states(plantNames_);
    for (int l = 0; l < 2; ++l) {
      upperArm_[l] = ctx.model.bodyIndex(l == 0 ? "upper_arm_l" : "upper_arm_r");
      if (upperArm_[l] < 0 || !b_.shoulder[l].ok()) throw Error("supine_to_kneel: the model lacks an upper arm or shoulder");
    }
  }

  void updateValues(const ControlContext& ctx) override {
    setValue(pitchValue_, pitch(ctx));
    setValue(rateValue_, b_.pitchRate(ctx));
    setValue(comValue_, ctx.sensors.com.x() - 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x()));
    setValue(trunkValue_, angleOf(ctx, thorax_));
  }

  // Every channel returns to the model's rest targets and gains before the first pose, so that
  // nothing of the previous controller (the default controller's relaxed gains) leaks into it.
  void start(const ControlContext& ctx, ControlOutput& out) override {
    out.resetToDefaults();
    PoseController::start(ctx, out);
  }

 protected:
  void adjust(const ControlContext& ctx, int state, ControlOutput& out) override {
    const Sensors& s = ctx.sensors;
    const double ankleX = 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x());
    // The ankle strategy: the COM `com_ahead` ahead of the ankles, by the feet on the ground.
    if (std::find(balanceStates_.begin(), balanceStates_.end(), state) != balanceStates_.end()) {
      const double tau = -(comK_ * (s.com.x() - ankleX - comAhead_) + comB_ * s.comVelocity.x());
      for (int l = 0; l < 2; ++l)
        if (b_.footDown(ctx, l)) out.addTorque(static_cast<size_t>(b_.leg[l].ankle.ch), 0.5 * tau);
    }
    // The torso law: the pelvis pitch through both hips (the legs are the base).
    const bool sit = std::find(sitStates_.begin(), sitStates_.end(), state) != sitStates_.end();
    if (sit || std::find(torsoStates_.begin(), torsoStates_.end(), state) != torsoStates_.end()) {
      double torso = torsoTorque(sit ? sitPitch_ : torsoPitch_, pitch(ctx), b_.pitchRate(ctx), torsoK_, torsoD_);
      if (sit) torso = std::clamp(torso, -sitTorque_, sitTorque_);
      for (int l = 0; l < 2; ++l) {
        // Never past the hip's range (robot.yaml: flexion to −2.09 rad): the flexing part of the
        // torque fades out over the last 0.15 rad.
        const double q = Biped::q(ctx, b_.leg[l].hip), room = std::clamp((q + 2.09) / 0.15, 0.0, 1.0);
        const double tau = 0.5 * torso;
        out.addTorque(static_cast<size_t>(b_.leg[l].hip.ch), tau < 0.0 ? tau * room : tau);
      }
    }
    // The legs by IK: the ankles drawn along the ground toward the hip joints (draw), or held
    // where they were at entry (plant), the soles flat as far as the ankles allow.
    const bool draw = has(drawStates_, state), plant = has(plantStates_, state);
    const double t = ctx.time - machine().enteredAt();
    if (draw || plant) {
      if (legState_ != state) {
        legState_ = state;
        for (int l = 0; l < 2; ++l) ankle0_[l] = b_.ankle(ctx, l);
      }
      const Vec3 hip = Biped::body(ctx, b_.pelvis).p;
      for (int l = 0; l < 2; ++l) {
        Vec3 goal = ankle0_[l];
        if (draw) goal.x() = lerp(ankle0_[l].x(), hip.x() + drawTo_, smooth(t / drawTime_));
        goal.y() = std::min(goal.y(), kAnkleHeight) - 0.01;
        LegAngles a = foldedLegIk(goal - hip, b_.pitch(ctx));
        a.ankle = std::clamp(a.ankle, -0.87, 0.4);
        setLegTargets(out, b_, l, a);
      }
    } else {
      legState_ = -1;
    }
    // The upper arms to a world angle (whatever the trunk's pitch), blended from where they are.
    const bool arms = has(armStates_, state);
    if (arms || plant) {
      if (armState_ != state) armState_ = state, arm0_ = angleOf(ctx, upperArm_[0]);
      const double u = smooth(t / (arms ? armTime_ : pressTime_));
      const double arm = lerp(arm0_, arms ? armAngle_ : pressArm_, u), thorax = angleOf(ctx, thorax_);
      for (int l = 0; l < 2; ++l) out.setTarget(static_cast<size_t>(b_.shoulder[l].ch), std::clamp(thorax - arm, -3.14, 0.87));
    } else {
      armState_ = -1;
    }
    if (trace_ > 0.0 && ctx.time >= nextTrace_) {
      nextTrace_ = ctx.time + trace_;
      char line[300];
      std::snprintf(line, sizeof line,
                    "%s pitch %+.2f rate %+.2f trunk %+.2f hip %+.2f knee %+.2f ankle %+.2f com %+.3f,%.3f ahead %+.3f v %.2f feet %d knees %d hip %d hands %d back %d",
                    machine().currentName().c_str(), pitch(ctx), b_.pitchRate(ctx), angleOf(ctx, thorax_), Biped::q(ctx, b_.leg[0].hip),
                    Biped::q(ctx, b_.leg[0].knee), Biped::q(ctx, b_.leg[0].ankle), s.com.x(), s.com.y(), s.com.x() - ankleX, s.comSpeed,
                    s.contact(BodyGroup::Feet).active ? 1 : 0, s.contact(BodyGroup::Knees).active ? 1 : 0, s.contact(BodyGroup::Hip).active ? 1 : 0,
                    s.contact(BodyGroup::Hands).active ? 1 : 0, s.contact(BodyGroup::Back).active ? 1 : 0);
      ctx.world.log("trace", name(), line);
    }
  }

 private:
  static bool has(const std::vector<int>& states, int s) { return std::find(states.begin(), states.end(), s) != states.end(); }

  // The pelvis pitch in (−π/2, 3π/2]: lying on the back is π/2, rolled back over the head > π.
  double pitch(const ControlContext& ctx) const {
    const double p = b_.pitch(ctx);
    return p <= -0.5 * kPi ? p + 2.0 * kPi : p;
  }

  Biped b_;
  int thorax_ = -1, pitchValue_ = -1, rateValue_ = -1, comValue_ = -1, trunkValue_ = -1;
  std::vector<std::string> balanceNames_, torsoNames_, sitNames_, armNames_, drawNames_, plantNames_;
  std::vector<int> balanceStates_, torsoStates_, sitStates_, armStates_, drawStates_, plantStates_;
  int legState_ = -1;
  Vec3 ankle0_[2] = {Vec3::Zero(), Vec3::Zero()};
  double drawTo_ = 0.15, drawTime_ = 1.0, pressArm_ = 0.0, pressTime_ = 1.0;
  int upperArm_[2] = {-1, -1}, armState_ = -1;
  double arm0_ = 0.0, armAngle_ = -0.4, armTime_ = 0.8;
  double comAhead_ = 0.08, comK_ = 800, comB_ = 200, torsoPitch_ = -0.2, sitPitch_ = 0.4, sitTorque_ = 1000, torsoK_ = 600, torsoD_ = 80, trace_ = 0.0, nextTrace_ = 0.0;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-supine-to-kneel", "0.1.0",
                STUNTMAN_TYPE(Actuator, "supine_to_kneel", SupineToKneelController, kParams,
                              "rise from lying on the back to kneeling (Faloutsos et al. 2001, §4.2.4)"))
