// The `prone_to_kneel` controller (§4.2.6 of The Virtual Stuntman, Faloutsos et al. 2001, the
// two-dimensional model, Fig. 9: "ProneToKneel 6 T & S"): from lying face down, rise to a kneel on
// knees and tucked toes (one that kneel_to_crouch accepts). A pose controller whose poses and
// time/sensor transitions are data, in assets/controllers/robot/prone_to_kneel.yaml (its header
// tells the motion: a fold into a child's pose, then the trunk raised over the heels), with
// feedback added here (a state "can depend on feedback", §4):
//   values   p2k.pitch (pelvis pitch θp in (−3π/2, π/2], rad: lying face down is −π/2, upright
//            0), p2k.pitch_rate (rad/s), p2k.trunk (thorax world pitch, same range, rad) and
//            p2k.com_behind (how far the COM is behind the mean knee, m: > 0 is over the heels),
//            for the transitions;
//   blend    (states in `blend_states`) the state's PD targets and gains blend in from the
//            commands of the step before over `blend_times` (min-jerk): a step in the arms'
//            gains lifts the hands off the ground, one in the hips' throws the trunk;
//   push     (states in `push_states`) the arms press each hand on the ground with the force
//            (`push_ahead`, −`push_down`): shoulder and elbow torques J^T f, blended from the
//            previous state's force over `push_time`; pushing the ground toward the head pushes
//            the body back over the heels;
//   knees    (states in `knee_states`, the knees limp in their poses) a one-sided PD holds the
//            knees at `knee_targets` by extension, with at most `knee_flex` of flexion: a larger
//            flexion torque lifts the light shanks about the knees (the thighs do not go back);
//            in a state of blend_states the target blends in from the previous state's;
//   torso    (states in `torso_states`) SIMBICON's torso law through both hips holds the pelvis
//            pitch at `torso_pitch`, or per state at `torso_pitches` (knees and toes are the
//            base); its flexing part fades out over the last 0.15 rad of the hip's range.
// Joint torques only: PD targets and gains from the poses, added shoulder, elbow, hip and knee
// torques; nothing acts on the root.
#include "stuntman/biped/sagittal_biped.hpp"
#include "../planar_biped/pose_feedback.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  std::vector<std::string> torsoNames, blendNames, pushNames, kneeNames;
  double torsoPitch, torsoK, torsoD, pushTime, kneeKp, kneeKd, kneeFlex, trace;
  std::vector<double> torsoPitches, blendTimes, pushDown, pushAhead, kneeTargets;
  bool geom;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"torso_states", &Settings::torsoNames, "[kneel, settle]", "states in which the torso law holds the pelvis pitch"},
    {"torso_pitch", &Settings::torsoPitch, "0.1", "rad", -1.5, 1.5,
     "pelvis pitch held by the torso law (> 0: facing up)"},
    {"torso_pitches", &Settings::torsoPitches, "[]", "rad",
     "per state of torso_states, the pelvis pitch held there (empty: torso_pitch in all)"},
    {"torso_stiffness", &Settings::torsoK, "600", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", &Settings::torsoD, "80", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"blend_states", &Settings::blendNames, "[]",
     "states whose PD targets and gains blend in from the previous state's"},
    {"blend_times", &Settings::blendTimes, "[]", "s", "per state of blend_states, the min-jerk blend time"},
    {"push_states", &Settings::pushNames, "[]",
     "states in which the arms push on the ground with a set force (shoulder and elbow torques J^T f)"},
    {"push_down", &Settings::pushDown, "[]", "N",
     "per state of push_states, each hand's downward force on the ground (< 0: the hand is drawn up)"},
    {"push_ahead", &Settings::pushAhead, "[]", "N",
     "per state of push_states, each hand's force on the ground toward the head (pushes the body back)"},
    {"push_time", &Settings::pushTime, "0.3", "s", 0.01, 5.0,
     "min-jerk blend to that force from the previous state's, from the state's start"},
    {"knee_states", &Settings::kneeNames, "[]",
     "states in which the knees (limp in the pose) get a one-sided PD: extension, and at most knee_flex of flexion"},
    {"knee_targets", &Settings::kneeTargets, "[]", "rad", "per state of knee_states, the knee angle held"},
    {"knee_kp", &Settings::kneeKp, "700", "N*m/rad", 0.0, 1e5, "that PD's stiffness"},
    {"knee_kd", &Settings::kneeKd, "40", "N*m*s/rad", 0.0, 1e4, "that PD's damping"},
    {"knee_flex", &Settings::kneeFlex, "8", "N*m", 0.0, 300.0,
     "the most flexion torque it gives (more lifts the shanks)"},
    {"trace_geometry", &Settings::geom, "false",
     "with trace, also log the stick figure's joint points (x,y m) and the left leg's and arm's torques"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the state's measurements every this many s (0: off)"},
});

constexpr double kForearm = 0.457;  // robot.yaml: elbow to fingertips, m

// An angle in (−3π/2, π/2]: lying face down is −π/2, pitched on over the head < −π.
double unwrapProne(double a) {
  return a > 0.5 * kPi ? a - 2.0 * kPi : a;
}

class ProneToKneelController : public PoseController {
 public:
  ProneToKneelController() {
    pitchValue_ = declareValue("p2k.pitch");
    rateValue_ = declareValue("p2k.pitch_rate");
    trunkValue_ = declareValue("p2k.trunk");
    behindValue_ = declareValue("p2k.com_behind");
  }

  void configure(const Params& p) override { s_ = kParams.read(p); }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    b_.resolve(ctx.model, channels);
    const std::string& file = spec().file;
    thorax_ = ctx.model.bodyIndex("thorax");
    thigh_ = ctx.model.bodyIndex("thigh_l");
    abdomen_ = ctx.model.bodyIndex("abdomen");
    head_ = ctx.model.bodyIndex("head");
    if (thorax_ < 0 || thigh_ < 0 || abdomen_ < 0 || head_ < 0)
      throw Error("prone_to_kneel: the model lacks a thorax, abdomen, head or thigh_l");
    for (int l = 0; l < 2; ++l) {
      upperArm_[l] = ctx.model.bodyIndex(l == 0 ? "upper_arm_l" : "upper_arm_r");
      forearm_[l] = ctx.model.bodyIndex(l == 0 ? "forearm_l" : "forearm_r");
      shank_[l] = ctx.model.bodyIndex(l == 0 ? "shank_l" : "shank_r");
      if (upperArm_[l] < 0 || forearm_[l] < 0 || shank_[l] < 0 || !b_.shoulder[l].ok() || !b_.elbow[l].ok())
        throw Error("prone_to_kneel: the model lacks an upper arm, forearm, shank, shoulder or elbow");
    }
    torsoStates_ = stateIds(machine(), s_.torsoNames, "prone_to_kneel", file);
    if (!s_.torsoPitches.empty() && s_.torsoPitches.size() != torsoStates_.size())
      throw Error("prone_to_kneel: torso_pitches needs one pitch per state of torso_states in " + file);
    blendStates_ = stateIds(machine(), s_.blendNames, "prone_to_kneel", file);
    if (s_.blendTimes.size() != blendStates_.size())
      throw Error("prone_to_kneel: blend_times needs one time per state of blend_states in " + file);
    pushStates_ = stateIds(machine(), s_.pushNames, "prone_to_kneel", file);
    if (s_.pushDown.size() != pushStates_.size() || s_.pushAhead.size() != pushStates_.size())
      throw Error("prone_to_kneel: push_down and push_ahead need one force per state of push_states in " + file);
    kneeStates_ = stateIds(machine(), s_.kneeNames, "prone_to_kneel", file);
    if (s_.kneeTargets.size() != kneeStates_.size())
      throw Error("prone_to_kneel: knee_targets needs one angle per state of knee_states in " + file);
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
    trace_.start(s_.trace);
    out.resetToDefaults();
    lastState_ = -1;
    knee_ = knee0_ = std::nan("");
    push_[0] = push_[1] = push0_[0] = push0_[1] = 0.0;
    applied_.clear();
    PoseController::start(ctx, out);
  }

 protected:
  void adjust(const ControlContext& ctx, int state, ControlOutput& out) override {
    const Sensors& s = ctx.sensors;
    // The blend: on entry to a state of blend_states, its targets and gains (set by the pose)
    // are the goal, and the commands of the previous step the start.
    const bool entered = state != lastState_;
    lastState_ = state;
    if (entered) {
      goal_.assign(out.size(), DofCommand{});
      for (size_t c = 0; c < out.size(); ++c) goal_[c] = out[c];
      if (applied_.size() != out.size()) applied_ = goal_;
      from_ = applied_;
    }
    const double t = ctx.time - machine().enteredAt();
    const int blend = stateIndex(blendStates_, state);
    if (blend >= 0) {
      const double u = smooth(t / s_.blendTimes[static_cast<size_t>(blend)]);
      for (size_t c = 0; c < out.size(); ++c) {
        if (!goal_[c].servo || !from_[c].servo) continue;
        out.set(c, lerp(from_[c].target, goal_[c].target, u), lerp(from_[c].kp, goal_[c].kp, u),
                lerp(from_[c].kd, goal_[c].kd, u));
      }
    }
    const double pitch = unwrapProne(b_.pitch(ctx));
    // The torso law: the pelvis pitch through both hips (knees and toes are the base).
    const int torso = stateIndex(torsoStates_, state);
    if (torso >= 0) {
      const double goal = s_.torsoPitches.empty() ? s_.torsoPitch : s_.torsoPitches[static_cast<size_t>(torso)];
      addHipTorso(ctx, b_, torsoTorque(goal, pitch, b_.pitchRate(ctx), s_.torsoK, s_.torsoD), out);
    }
    // The arms push: the shoulder and elbow torques that make each hand press force f on the
    // ground (static J^T f: the joints' z-torques on the child are (r_hand − p_joint) × f, and
    // robot.yaml's shoulder axis is −z, the elbow's +z). The force blends in from the one of the
    // step before (zero outside push_states).
    const int pushAt = stateIndex(pushStates_, state);
    if (entered) push0_[0] = push_[0], push0_[1] = push_[1];
    push_[0] = push_[1] = 0.0;
    if (pushAt >= 0) {
      const size_t k = static_cast<size_t>(pushAt);
      const double u = smooth(t / s_.pushTime), fx = lerp(push0_[0], s_.pushAhead[k], u),
                   fy = -lerp(push0_[1], s_.pushDown[k], u);
      push_[0] = fx, push_[1] = -fy;
      for (int l = 0; l < 2; ++l) {
        const BodyState& fore = Biped::body(ctx, forearm_[l]);
        const Vec3 hand = fore.p + fore.R * Vec3(0.0, -kForearm, 0.0), sh = Biped::body(ctx, upperArm_[l]).p;
        auto moment = [&](const Vec3& p) { return (hand.x() - p.x()) * fy - (hand.y() - p.y()) * fx; };
        out.addTorque(static_cast<size_t>(b_.shoulder[l].ch), -moment(sh));
        out.addTorque(static_cast<size_t>(b_.elbow[l].ch), moment(fore.p));
      }
    }
    // The knees hold the kneel by extension only: a flexion torque above the shank and foot's
    // weight lifts the shanks about the knees instead of pulling the thighs back.
    // In a state of blend_states, the target blends in from the previous state's.
    const int kneeAt = stateIndex(kneeStates_, state);
    if (entered) knee0_ = knee_;
    if (kneeAt >= 0) {
      double goal = s_.kneeTargets[static_cast<size_t>(kneeAt)];
      if (blend >= 0 && !std::isnan(knee0_))
        goal = lerp(knee0_, goal, smooth(t / s_.blendTimes[static_cast<size_t>(blend)]));
      knee_ = goal;
      for (int l = 0; l < 2; ++l) {
        const Dof k = b_.leg[l].knee;
        const double tau = s_.kneeKp * (goal - Biped::q(ctx, k)) - s_.kneeKd * Biped::qd(ctx, k);
        out.addTorque(static_cast<size_t>(k.ch), std::min(tau, s_.kneeFlex));
      }
    } else {
      knee_ = std::nan("");
    }
    if (trace_.due(ctx.time)) {
      trace_(ctx.world, name(), ctx.time,
             "%s pitch %+.2f rate %+.2f trunk %+.2f hip %+.2f knee %+.2f ankle %+.2f waist %+.2f sh %+.2f com "
             "%+.3f,%.3f behind %+.3f v %.2f feet %d knees %d hip %d hands %d head %d",
             machine().currentName().c_str(), pitch, b_.pitchRate(ctx), unwrapProne(angleOf(ctx, thorax_)),
             Biped::q(ctx, b_.leg[0].hip), Biped::q(ctx, b_.leg[0].knee), Biped::q(ctx, b_.leg[0].ankle),
             Biped::q(ctx, b_.waist), Biped::q(ctx, b_.shoulder[0]), s.com.x(), s.com.y(), comBehindKnees(ctx),
             s.comSpeed, s.contact(BodyGroup::Feet).active ? 1 : 0, s.contact(BodyGroup::Knees).active ? 1 : 0,
             s.contact(BodyGroup::Hip).active ? 1 : 0, s.contact(BodyGroup::Hands).active ? 1 : 0,
             s.contact(BodyGroup::Head).active ? 1 : 0);
      if (s_.geom) logGeometry(ctx, out);
    }
    applied_.resize(out.size());
    for (size_t c = 0; c < out.size(); ++c) applied_[c] = out[c];
  }

 private:
  // The stick figure for plots ("geom" log lines): time, then x,y of the left toe, ankle, knee,
  // hip, waist, back, neck, head top, shoulder, elbow, fingertips and the COM; then "tau" and the
  // commanded torques (before the torque limits) of the left hip, knee, shoulder and elbow.
  void logGeometry(const ControlContext& ctx, const ControlOutput& out) const {
    std::string g;
    char buf[64];
    std::string taus = " tau";
    for (Dof d : {b_.leg[0].hip, b_.leg[0].knee, b_.shoulder[0], b_.elbow[0]}) {
      const DofCommand& c = out[static_cast<size_t>(d.ch)];
      const double tau = (c.servo ? c.kp * (c.target - Biped::q(ctx, d)) - c.kd * Biped::qd(ctx, d) : 0.0) + c.torque;
      std::snprintf(buf, sizeof buf, " %.0f", tau);
      taus += buf;
    }
    auto add = [&](const Vec3& p) {
      std::snprintf(buf, sizeof buf, " %.3f,%.3f", p.x(), p.y());
      g += buf;
    };
    const BodyState& foot = Biped::body(ctx, b_.leg[0].foot);
    add(foot.p + foot.R * Vec3(0.219, -0.07, 0.0));
    add(foot.p);
    add(Biped::body(ctx, shank_[0]).p);
    add(Biped::body(ctx, thigh_).p);
    add(Biped::body(ctx, abdomen_).p);
    add(Biped::body(ctx, thorax_).p);
    const BodyState& head = Biped::body(ctx, head_);
    add(head.p);
    add(head.p + head.R * Vec3(0.01, 0.187, 0.0));
    add(Biped::body(ctx, upperArm_[0]).p);
    const BodyState& fore = Biped::body(ctx, forearm_[0]);
    add(fore.p);
    add(fore.p + fore.R * Vec3(0.0, -kForearm, 0.0));
    add(ctx.sensors.com);
    std::snprintf(buf, sizeof buf, "%.3f", ctx.time);
    ctx.world.log("geom", name(), std::string(buf) + g + taus);
  }

  // The COM behind the mean knee (the shanks' frame origins), m, along the facing direction: the
  // head is toward +x when lying face down, so behind is −x.
  double comBehindKnees(const ControlContext& ctx) const {
    const double knee = 0.5 * (Biped::body(ctx, shank_[0]).p.x() + Biped::body(ctx, shank_[1]).p.x());
    return knee - ctx.sensors.com.x();
  }

  Biped b_;
  int thorax_ = -1, thigh_ = -1, abdomen_ = -1, head_ = -1;
  int upperArm_[2] = {-1, -1}, forearm_[2] = {-1, -1}, shank_[2] = {-1, -1};
  int pitchValue_ = -1, rateValue_ = -1, trunkValue_ = -1, behindValue_ = -1;
  // torso law
  Settings s_{};
  std::vector<int> torsoStates_;
  // blend: the commands the state's pose set (goal), those of the step before its entry (from)
  std::vector<int> blendStates_;
  std::vector<DofCommand> goal_, from_, applied_;
  int lastState_ = -1;
  // push: each hand's force (ahead, down) now and at the state's entry
  std::vector<int> pushStates_;
  double push_[2] = {0.0, 0.0}, push0_[2] = {0.0, 0.0};
  // knees
  std::vector<int> kneeStates_;
  double knee_ = std::nan(""), knee0_ = std::nan("");
  // trace
  Trace trace_;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-prone-to-kneel", "0.1.0",
                STUNTMAN_TYPE(Actuator, "prone_to_kneel", ProneToKneelController, kParams.decls,
                              "rise from lying face down to kneeling (Faloutsos et al. 2001, §4.2.6)"))
