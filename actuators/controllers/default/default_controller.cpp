// The `default` controller (§4.1 of The Virtual Stuntman): what the supervisor runs when no
// specialist controller bids. "In the absence of a better understanding of the situation, the
// most sensible thing to do is to keep the character in a comfortable position":
//   upright  (the pelvis leans less than `lying_slant` from vertical): hold the rest pose with
//            moderate stiffness (`upright_stiffness` × the model's gains), arms loose
//            (`arm_stiffness`);
//   lying    (leaning more): a relaxed pose (`relaxed_pose`, default the rest pose) with low
//            stiffness (`lying_stiffness`); with `lying_hold`, the DOFs the relaxed pose does not
//            list keep the angles they had when the character began to lie: limbs stay where
//            they landed instead of being dragged over the ground toward the rest pose (the
//            skeleton's, whose arms reach out in a fall: pulled back at low gains against the
//            ground's friction they crept for seconds after the impact).
//   tumbling (lying not yet on the back — v^f_y < `tumble_facing` — and the pelvis turning
//            faster than `tumble_rate`, with the forward roll angle θ still short of
//            `open_angle`): curl up (`tumble_pose`, stiffness `tumble_stiffness`) — chin in, knees
//            to the chest — until the rotation stays below half that rate for a second;
//   opening  (the roll has carried the pelvis past `open_angle`, beyond head-down: the character
//            lies on its shoulders with its legs over its head): open out (`open_pose`,
//            stiffness `open_stiffness`) — hips and knees extend, so the legs swing on over the
//            head and the COM passes the shoulders: the roll ends on the back, stretched, instead
//            of rocking curled like a ball on the upper back (or stalling there) — until the
//            character is on its back (v^f_y above `tumble_facing`) or the rotation has stayed
//            slow for a second; then lying.
// Tumbling and opening are what let a plunge end in a roll "over his head" (§4.3.2: "if such a
// controller does not exist then the default controller takes over and the character rolls over
// his head"): a body that lands rotating and stays stretched stops on its face; a curled one keeps
// rolling, and opening once past head-down lays it on its back.
// The forward roll angle θ is the pelvis pitch read from v^f and v^u: θ = atan2(−v^f_y, v^u_y)
// (0 upright, π/2 prone, π head-down, 3π/2 supine after a forward roll), unwrapped from step to
// step so that a roll past π keeps counting. Tumbling and opening are off unless `tumble_rate` > 0
// (assets/scenes/robot_sequence.yaml sets it for the dive down the stairs).
// The lean is read from the up vector v^u of the pelvis: lying when v^u_y < cos(lying_slant),
// upright again above cos(lying_slant) + `hysteresis` (no chatter at the threshold).
#include "stuntman/controller.hpp"
#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace stuntman;

struct Settings {
  double lyingSlant, hysteresis, uprightStiffness, armStiffness, lyingStiffness;
  std::vector<std::string> arms;
  YAML::Node relaxedPose;
  bool lyingHold;
  double tumbleRate, tumbleFacing, tumbleStiffness;
  YAML::Node tumblePose;
  double openAngle, openStiffness;
  YAML::Node openPose;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"lying_slant", &Settings::lyingSlant, "0.8", "rad", 0.0, 3.2,
     "leaning more than this from vertical counts as lying (0.8 rad: v^u_y < 0.7, the paper's uprightness bound)"},
    {"hysteresis", &Settings::hysteresis, "0.05", "", 0.0, 1.0, "v^u_y margin before lying becomes upright again"},
    {"upright_stiffness", &Settings::uprightStiffness, "0.6", "", 0.0, 10.0,
     "× the model's gains while upright (moderate)"},
    {"arm_stiffness", &Settings::armStiffness, "0.1", "", 0.0, 10.0,
     "× the model's gains on the arms while upright (loose)"},
    {"lying_stiffness", &Settings::lyingStiffness, "0.1", "", 0.0, 10.0, "× the model's gains while lying (relaxed)"},
    {"arms", &Settings::arms, "[shoulder_l, shoulder_r, elbow_l, elbow_r, wrist_l, wrist_r]",
     "the arm joints (those the model lacks are skipped)"},
    {"relaxed_pose", &Settings::relaxedPose, "{}", "rad",
     "targets while lying, {DOF, joint or role: angle}; unlisted DOFs go to their rest angle"},
    {"lying_hold", &Settings::lyingHold, "false",
     "while lying, the DOFs relaxed_pose does not list hold the angles they had when lying began (false: rest)"},
    {"tumble_rate", &Settings::tumbleRate, "0", "rad/s", 0.0, 100.0,
     "pelvis angular speed above which a lying character curls up (0: never)"},
    {"tumble_facing", &Settings::tumbleFacing, "0.9", "", -1.0, 1.0,
     "v^f_y above which the character is on its back and does not curl (the roll is over)"},
    {"tumble_stiffness", &Settings::tumbleStiffness, "0.5", "", 0.0, 10.0, "× the model's gains while tumbling"},
    {"tumble_pose", &Settings::tumblePose, "{}", "rad",
     "targets while tumbling, {DOF, joint or role: angle}; unlisted DOFs go to their rest angle"},
    {"open_angle", &Settings::openAngle, "3.5", "rad", 0.0, 10.0,
     "forward roll angle θ past which a tumbling character opens out (π: head-down)"},
    {"open_stiffness", &Settings::openStiffness, "0.5", "", 0.0, 10.0, "× the model's gains while opening"},
    {"open_pose", &Settings::openPose, "{}", "rad",
     "targets while opening, {DOF, joint or role: angle}; unlisted DOFs go to their rest angle"},
});

class DefaultController : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    // The poses are mappings {DOF, joint or role: angle} (or empty).
    for (const char* pose : {"relaxed_pose", "tumble_pose", "open_pose"}) {
      const YAML::Node n = p.node(pose);
      if (!n.IsMap() && !n.IsNull()) throw SceneError(p.where(pose), "expected a mapping {DOF, joint or role: angle}");
    }
    declarePhases({"upright", "lying", "tumbling", "opening"});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    isArm_.assign(channels.size(), false);
    for (const std::string& arm : s_.arms) {
      try {
        for (int c : channels.select(arm, &ctx.sensorConfig)) isArm_[static_cast<size_t>(c)] = true;
      } catch (const Error&) {
        // A model without this arm joint: nothing to loosen.
      }
    }
    relaxedTarget_ = poseTargets(ctx, channels, s_.relaxedPose, "relaxed_pose", &relaxedListed_);
    tumbleTarget_ = poseTargets(ctx, channels, s_.tumblePose, "tumble_pose");
    openTarget_ = poseTargets(ctx, channels, s_.openPose, "open_pose");
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    lying_ = ctx.sensors.up.y() < std::cos(s_.lyingSlant);
    // θ in (−1, 2π − 1]: a forward dive hands over anywhere between upright and past head-down.
    theta_ = rawRollAngle(ctx);
    if (theta_ < -1.0) theta_ += 2.0 * kPi;
    roll_ = Roll::None;
    slowSince_ = ctx.time;
    releasedAt_ = ctx.time - kTumbleRelease;
    if (s_.tumbleRate > 0.0 && lying_ && ctx.sensors.facing.y() < s_.tumbleFacing && pelvisRate(ctx) > s_.tumbleRate)
      roll_ = theta_ < s_.openAngle ? Roll::Tuck : Roll::Open;
    apply(ctx, out);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double upY = ctx.sensors.up.y(), threshold = std::cos(s_.lyingSlant);
    const bool lying = lying_ ? upY < threshold + s_.hysteresis : upY < threshold;
    Roll roll = Roll::None;
    if (s_.tumbleRate > 0.0) {
      // Unwrap θ: the change over one control step is small, so take it modulo 2π.
      const double d = rawRollAngle(ctx) - std::remainder(theta_, 2.0 * kPi);
      theta_ += std::remainder(d, 2.0 * kPi);
      const double rate = pelvisRate(ctx);
      const bool onBack = ctx.sensors.facing.y() >= s_.tumbleFacing;
      // Impacts make the rate flicker about the threshold: a curl or an opening is let go only
      // after the rotation has stayed below half the rate for `kTumbleRelease` s; and a curl just
      // let go does not start again at once (unfolding limbs swing the pelvis).
      if (roll_ == Roll::None || rate > 0.5 * s_.tumbleRate) slowSince_ = ctx.time;
      const bool slow = ctx.time - slowSince_ >= kTumbleRelease;
      roll = roll_;
      switch (roll_) {
        case Roll::None:
          // Curling starts only while lying; once curled the roll may pass through upright
          // pelvis orientations (sitting up mid-roll): it ends on the rotation and θ alone.
          if (lying && !onBack && rate > s_.tumbleRate && ctx.time - releasedAt_ >= kTumbleRelease)
            roll = theta_ < s_.openAngle ? Roll::Tuck : Roll::Open;
          break;
        case Roll::Tuck:
          if (theta_ >= s_.openAngle) roll = Roll::Open;
          else if (slow || onBack) roll = Roll::None;
          break;
        case Roll::Open:
          if (slow || onBack) roll = Roll::None;
          break;
      }
      if (roll == Roll::None && roll_ != Roll::None) releasedAt_ = ctx.time;
    }
    if (lying != lying_ || roll != roll_ || phase().empty()) {
      lying_ = lying;
      roll_ = roll;
      apply(ctx, out);
    }
    return ControlStatus::Nominal;
  }

 private:
  // θ = atan2(−v^f_y, v^u_y) in (−π, π]: the pelvis pitch, forward positive.
  static double rawRollAngle(const ControlContext& ctx) {
    return std::atan2(-ctx.sensors.facing.y(), ctx.sensors.up.y());
  }

  static double pelvisRate(const ControlContext& ctx) {
    const auto b = static_cast<size_t>(ctx.sensorConfig.pelvisBody);
    return b < ctx.system.bodies.size() ? ctx.system.bodies[b].omega.norm() : 0.0;
  }

  // Targets of a {DOF, joint or role: angle} mapping; unlisted channels keep their defaults.
  std::vector<double> poseTargets(const ControlContext& ctx, const ControlOutput& channels, const YAML::Node& pose,
                                  const char* param, std::vector<bool>* listed = nullptr) const {
    std::vector<double> target(channels.size());
    if (listed) listed->assign(channels.size(), false);
    for (size_t i = 0; i < channels.size(); ++i) target[i] = channels.defaults(i).target;
    if (!pose.IsMap()) return target;
    for (const auto& kv : pose) {
      std::vector<int> cs;
      try {
        cs = channels.select(kv.first.Scalar(), &ctx.sensorConfig);
      } catch (const Error& e) {
        throw SceneError(params().where(param), e.message());
      }
      for (int c : cs) {
        target[static_cast<size_t>(c)] = kv.second.as<double>();
        if (listed) (*listed)[static_cast<size_t>(c)] = true;
      }
    }
    return target;
  }

  void apply(const ControlContext& ctx, ControlOutput& out) {
    for (size_t i = 0; i < out.size(); ++i) {
      if (roll_ == Roll::Tuck) {
        out.setTarget(i, tumbleTarget_[i]);
        out.scaleGains(i, s_.tumbleStiffness);
      } else if (roll_ == Roll::Open) {
        out.setTarget(i, openTarget_[i]);
        out.scaleGains(i, s_.openStiffness);
      } else if (lying_) {
        out.setTarget(i, s_.lyingHold && !relaxedListed_[i] ? ctx.system.q[out[i].q] : relaxedTarget_[i]);
        out.scaleGains(i, s_.lyingStiffness);
      } else {
        out.setTarget(i, out.defaults(i).target);
        out.scaleGains(i, isArm_[i] ? s_.armStiffness : s_.uprightStiffness);
      }
    }
    setPhase(roll_ == Roll::Tuck ? "tumbling" : roll_ == Roll::Open ? "opening" : lying_ ? "lying" : "upright",
             ctx.time);
  }

  Settings s_{};
  static constexpr double kTumbleRelease = 1.0;  // s
  static constexpr double kPi = 3.14159265358979323846;
  enum class Roll { None, Tuck, Open };
  Roll roll_ = Roll::None;
  double theta_ = 0.0, slowSince_ = 0.0, releasedAt_ = 0.0;
  std::vector<bool> isArm_, relaxedListed_;
  std::vector<double> relaxedTarget_, tumbleTarget_, openTarget_;
  bool lying_ = false;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-default", "0.1.0",
                STUNTMAN_TYPE(Actuator, "default", DefaultController, kParams.decls,
                              "the default controller (§4.1): moderate upright stance, or relaxed when lying"))
