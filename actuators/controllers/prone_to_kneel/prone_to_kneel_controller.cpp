// The `prone_to_kneel` controller (§4.2.6 of The Virtual Stuntman, Faloutsos et al. 2001, the
// two-dimensional model, Fig. 9: "ProneToKneel 6 T & S"): from lying face down, rise to a kneel on
// knees and tucked toes (one that kneel_to_crouch accepts). A pose controller whose poses and
// time/sensor transitions are data, in assets/controllers/robot/prone_to_kneel.yaml (its header
// tells the motion), with feedback added here (a state "can depend on feedback", §4):
//   values   p2k.pitch (pelvis pitch θp in (−3π/2, π/2], rad: lying face down is −π/2, upright
//            0), p2k.pitch_rate (rad/s), p2k.trunk (thorax world pitch, same range, rad) and
//            p2k.com_behind (how far the COM is behind the mean knee, m: > 0 is over the heels),
//            for the transitions;
//   torso    (states in `torso_states`) SIMBICON's torso law through both hips holds the pelvis
//            pitch at `torso_pitch`, or per state at `torso_pitches` (knees and toes are the
//            base); its flexing part fades out over the last 0.15 rad of the hip's range;
//   arms     (states in `arm_states`) the upper arms servo to the world angle of `arm_angles`
//            (one per state; a segment's angle, 0 hanging straight down), blended from their
//            angle at entry over `arm_time`;
//   press    (states in `press_states`) the upper arms take the world angle that puts the straight
//            arms' fingertips `press_depth` below the ground, from the shoulders' height (E's
//            first phase needs the hands on the ground), ahead of or behind the shoulders.
// Joint torques only: PD targets and gains from the poses, added hip torques.
// STATUS: the motion does not reach O yet (the hips never get back over the heels); see the
// STATUS note in the YAML file.
#include "../planar_biped/planar_biped.hpp"
#include "../planar_biped/pose_feedback.hpp"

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
    {"torso_states", STUNTMAN_PARAM_STRING_LIST, "[kneel, settle]", "", 0, 0, "states in which the torso law holds the pelvis pitch"},
    {"torso_pitch", STUNTMAN_PARAM_DOUBLE, "0.1", "rad", -1.5, 1.5, "pelvis pitch held by the torso law (> 0: facing up)"},
    {"torso_pitches", STUNTMAN_PARAM_DOUBLE_LIST, "[]", "rad", -3.2, 1.5, "per state of torso_states, the pelvis pitch held there (empty: torso_pitch in all)"},
    {"torso_stiffness", STUNTMAN_PARAM_DOUBLE, "600", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", STUNTMAN_PARAM_DOUBLE, "80", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"arm_states", STUNTMAN_PARAM_STRING_LIST, "[]", "", 0, 0, "states in which the upper arms servo to a world angle"},
    {"arm_angles", STUNTMAN_PARAM_DOUBLE_LIST, "[]", "rad", -3.2, 3.2, "upper arms' world angle in each of those states"},
    {"arm_time", STUNTMAN_PARAM_DOUBLE, "0.3", "s", 0.01, 5.0, "min-jerk blend to that angle from the angle at entry"},
    {"press_states", STUNTMAN_PARAM_STRING_LIST, "[]", "", 0, 0, "states in which the arms keep the hands pressed on the ground"},
    {"press_depth", STUNTMAN_PARAM_DOUBLE, "0.25", "m", 0.0, 1.0, "hands' target below the ground in those states (the arms push)"},
    {"press_ahead", STUNTMAN_PARAM_BOOL, "false", "", 0, 0, "the pressing hands ahead of the shoulders (true) or behind them, toward the hips"},
    {"trace", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 10.0, "log the state's measurements every this many s (0: off)"},
};

constexpr double kArm = 0.3348 + 0.4572;  // robot.yaml: shoulder to fingertips, m

// An angle in (−3π/2, π/2]: lying face down is −π/2, pitched on over the head < −π.
double unwrapProne(double a) { return a > 0.5 * kPi ? a - 2.0 * kPi : a; }

class ProneToKneelController : public PoseController {
 public:
  ProneToKneelController() {
    pitchValue_ = declareValue("p2k.pitch");
    rateValue_ = declareValue("p2k.pitch_rate");
    trunkValue_ = declareValue("p2k.trunk");
    behindValue_ = declareValue("p2k.com_behind");
  }

  void configure(const Params& p) override {
    torsoNames_ = p.getStrings("torso_states");
    torsoPitch_ = p.getDouble("torso_pitch");
    torsoPitches_ = p.getDoubles("torso_pitches");
    torsoK_ = p.getDouble("torso_stiffness");
    torsoD_ = p.getDouble("torso_damping");
    armNames_ = p.getStrings("arm_states");
    armAngles_ = p.getDoubles("arm_angles");
    armTime_ = p.getDouble("arm_time");
    pressNames_ = p.getStrings("press_states");
    pressDepth_ = p.getDouble("press_depth");
    pressAhead_ = p.getBool("press_ahead");
    trace_ = p.getDouble("trace");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    b_.resolve(ctx.model, channels);
    thorax_ = ctx.model.bodyIndex("thorax");
    if (thorax_ < 0) throw Error("prone_to_kneel: the model has no body 'thorax'");
    torsoStates_ = stateIds(machine(), torsoNames_, "prone_to_kneel", spec().file);
    if (!torsoPitches_.empty() && torsoPitches_.size() != torsoStates_.size()) throw Error("prone_to_kneel: torso_pitches needs one pitch per state of torso_states in " + spec().file);
    armStates_ = stateIds(machine(), armNames_, "prone_to_kneel", spec().file);
    pressStates_ = stateIds(machine(), pressNames_, "prone_to_kneel", spec().file);
    if (armAngles_.size() != armStates_.size()) throw Error("prone_to_kneel: arm_angles needs one angle per state of arm_states in " + spec().file);
    for (int l = 0; l < 2; ++l) {
      upperArm_[l] = ctx.model.bodyIndex(l == 0 ? "upper_arm_l" : "upper_arm_r");
      shank_[l] = ctx.model.bodyIndex(l == 0 ? "shank_l" : "shank_r");
      if (upperArm_[l] < 0 || shank_[l] < 0 || !b_.shoulder[l].ok()) throw Error("prone_to_kneel: the model lacks an upper arm, shank or shoulder");
    }
  }

  void updateValues(const ControlContext& ctx) override {
    setValue(pitchValue_, unwrapProne(b_.pitch(ctx)));
    setValue(rateValue_, b_.pitchRate(ctx));
    setValue(trunkValue_, unwrapProne(angleOf(ctx, thorax_)));
    setValue(behindValue_, comBehindKnees(ctx));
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
    const double pitch = unwrapProne(b_.pitch(ctx));
    // The torso law: the pelvis pitch through both hips (knees and toes are the base).
    const auto torsoAt = std::find(torsoStates_.begin(), torsoStates_.end(), state);
    if (torsoAt != torsoStates_.end()) {
      const double goal = torsoPitches_.empty() ? torsoPitch_ : torsoPitches_[static_cast<size_t>(torsoAt - torsoStates_.begin())];
      addHipTorso(ctx, b_, torsoTorque(goal, pitch, b_.pitchRate(ctx), torsoK_, torsoD_), out);
    }
    // The upper arms to a world angle (whatever the trunk's pitch), blended from where they are.
    const double t = ctx.time - machine().enteredAt();
    const auto armAt = std::find(armStates_.begin(), armStates_.end(), state);
    if (armAt != armStates_.end()) {
      if (armState_ != state) armState_ = state, arm0_ = angleOf(ctx, upperArm_[0]);
      const double goal = armAngles_[static_cast<size_t>(armAt - armStates_.begin())];
      const double arm = lerp(arm0_, goal, smooth(t / armTime_)), thorax = angleOf(ctx, thorax_);
      for (int l = 0; l < 2; ++l) out.setTarget(static_cast<size_t>(b_.shoulder[l].ch), std::clamp(std::remainder(thorax - arm, 2.0 * kPi), -3.14, 0.87));
    } else {
      armState_ = -1;
    }
    // The hands pressed on the ground: the upper arm's world angle that puts the straight arm's
    // fingertips `press_depth` below the ground, from the shoulder's height.
    if (hasState(pressStates_, state)) {
      const double shoulderY = Biped::body(ctx, upperArm_[0]).p.y();
      const double reach = std::acos(std::clamp((shoulderY + pressDepth_) / kArm, -1.0, 1.0));
      const double arm = pressAhead_ ? reach : -reach, thorax = angleOf(ctx, thorax_);
      for (int l = 0; l < 2; ++l) out.setTarget(static_cast<size_t>(b_.shoulder[l].ch), std::clamp(std::remainder(thorax - arm, 2.0 * kPi), -3.14, 0.87));
    }
    if (trace_ > 0.0 && ctx.time >= nextTrace_) {
      nextTrace_ = ctx.time + trace_;
      char line[320];
      std::snprintf(line, sizeof line,
                    "%s pitch %+.2f rate %+.2f trunk %+.2f hip %+.2f knee %+.2f ankle %+.2f waist %+.2f sh %+.2f com %+.3f,%.3f behind %+.3f v %.2f feet %d knees %d hip %d hands %d head %d",
                    machine().currentName().c_str(), pitch, b_.pitchRate(ctx), unwrapProne(angleOf(ctx, thorax_)), Biped::q(ctx, b_.leg[0].hip), Biped::q(ctx, b_.leg[0].knee),
                    Biped::q(ctx, b_.leg[0].ankle), Biped::q(ctx, b_.waist), Biped::q(ctx, b_.shoulder[0]), s.com.x(), s.com.y(), comBehindKnees(ctx), s.comSpeed,
                    s.contact(BodyGroup::Feet).active ? 1 : 0, s.contact(BodyGroup::Knees).active ? 1 : 0, s.contact(BodyGroup::Hip).active ? 1 : 0,
                    s.contact(BodyGroup::Hands).active ? 1 : 0, s.contact(BodyGroup::Head).active ? 1 : 0);
      ctx.world.log("trace", name(), line);
    }
  }

 private:
  // The COM behind the mean knee (the shanks' frame origins), m, along the facing direction: the
  // head is toward +x when lying face down, so behind is −x.
  double comBehindKnees(const ControlContext& ctx) const {
    const double knee = 0.5 * (Biped::body(ctx, shank_[0]).p.x() + Biped::body(ctx, shank_[1]).p.x());
    return knee - ctx.sensors.com.x();
  }

  Biped b_;
  int thorax_ = -1, pitchValue_ = -1, rateValue_ = -1, trunkValue_ = -1, behindValue_ = -1;
  int upperArm_[2] = {-1, -1}, shank_[2] = {-1, -1}, armState_ = -1;
  std::vector<std::string> torsoNames_, armNames_;
  std::vector<double> armAngles_, torsoPitches_;
  std::vector<std::string> pressNames_;
  std::vector<int> pressStates_;
  double pressDepth_ = 0.25;
  bool pressAhead_ = false;
  std::vector<int> torsoStates_, armStates_;
  double torsoPitch_ = 0.1, torsoK_ = 600, torsoD_ = 80, arm0_ = 0.0, armTime_ = 0.3, trace_ = 0.0, nextTrace_ = 0.0;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-prone-to-kneel", "0.1.0",
                STUNTMAN_TYPE(Actuator, "prone_to_kneel", ProneToKneelController, kParams,
                              "rise from lying face down to kneeling (Faloutsos et al. 2001, §4.2.6)"))
