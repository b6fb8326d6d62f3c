// The `default` controller (§4.1 of The Virtual Stuntman): what the supervisor runs when no
// specialist controller bids. "In the absence of a better understanding of the situation, the
// most sensible thing to do is to keep the character in a comfortable position":
//   upright  (the pelvis leans less than `lying_slant` from vertical): hold the rest pose with
//            moderate stiffness (`upright_stiffness` × the model's gains), arms loose
//            (`arm_stiffness`);
//   lying    (leaning more): a relaxed pose (`relaxed_pose`, default the rest pose) with low
//            stiffness (`lying_stiffness`).
// The lean is read from the up vector v^u of the pelvis: lying when v^u_y < cos(lying_slant),
// upright again above cos(lying_slant) + `hysteresis` (no chatter at the threshold).
#include "stuntman/controller.hpp"
#include "stuntman/plugin.hpp"

#include <cmath>

namespace {

using namespace stuntman;

const ParamDecl kParams[] = {
    {"lying_slant", STUNTMAN_PARAM_DOUBLE, "0.8", "rad", 0.0, 3.2,
     "leaning more than this from vertical counts as lying (0.8 rad: v^u_y < 0.7, the paper's uprightness bound)"},
    {"hysteresis", STUNTMAN_PARAM_DOUBLE, "0.05", "", 0.0, 1.0, "v^u_y margin before lying becomes upright again"},
    {"upright_stiffness", STUNTMAN_PARAM_DOUBLE, "0.6", "", 0.0, 10.0, "× the model's gains while upright (moderate)"},
    {"arm_stiffness", STUNTMAN_PARAM_DOUBLE, "0.1", "", 0.0, 10.0, "× the model's gains on the arms while upright (loose)"},
    {"lying_stiffness", STUNTMAN_PARAM_DOUBLE, "0.1", "", 0.0, 10.0, "× the model's gains while lying (relaxed)"},
    {"arms", STUNTMAN_PARAM_STRING_LIST, "[shoulder_l, shoulder_r, elbow_l, elbow_r, wrist_l, wrist_r]", "", 1, 0,
     "the arm joints (those the model lacks are skipped)"},
    {"relaxed_pose", STUNTMAN_PARAM_NODE, "{}", "rad", 1, 0,
     "targets while lying, {DOF, joint or role: angle}; unlisted DOFs go to their rest angle"},
};

class DefaultController : public Controller {
 public:
  void configure(const Params& p) override {
    lyingSlant_ = p.getDouble("lying_slant");
    hysteresis_ = p.getDouble("hysteresis");
    uprightStiffness_ = p.getDouble("upright_stiffness");
    armStiffness_ = p.getDouble("arm_stiffness");
    lyingStiffness_ = p.getDouble("lying_stiffness");
    armNames_ = p.getStrings("arms");
    relaxed_ = p.node("relaxed_pose");
    if (!relaxed_.IsMap() && !relaxed_.IsNull())
      throw SceneError(p.where("relaxed_pose"), "expected a mapping {DOF, joint or role: angle}");
    declarePhases({"upright", "lying"});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    isArm_.assign(channels.size(), false);
    for (const std::string& arm : armNames_) {
      try {
        for (int c : channels.select(arm, &ctx.sensorConfig)) isArm_[static_cast<size_t>(c)] = true;
      } catch (const Error&) {
        // A model without this arm joint: nothing to loosen.
      }
    }
    relaxedTarget_.resize(channels.size());
    for (size_t i = 0; i < channels.size(); ++i) relaxedTarget_[i] = channels.defaults(i).target;
    if (relaxed_.IsMap()) {
      for (const auto& kv : relaxed_) {
        std::vector<int> cs;
        try {
          cs = channels.select(kv.first.Scalar(), &ctx.sensorConfig);
        } catch (const Error& e) {
          throw SceneError(params().where("relaxed_pose"), e.message());
        }
        for (int c : cs) relaxedTarget_[static_cast<size_t>(c)] = kv.second.as<double>();
      }
    }
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    lying_ = ctx.sensors.up.y() < std::cos(lyingSlant_);
    apply(ctx, out);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double upY = ctx.sensors.up.y(), threshold = std::cos(lyingSlant_);
    const bool lying = lying_ ? upY < threshold + hysteresis_ : upY < threshold;
    if (lying != lying_ || phase().empty()) {
      lying_ = lying;
      apply(ctx, out);
    }
    return ControlStatus::Nominal;
  }

 private:
  void apply(const ControlContext& ctx, ControlOutput& out) {
    for (size_t i = 0; i < out.size(); ++i) {
      if (lying_) {
        out.setTarget(i, relaxedTarget_[i]);
        out.scaleGains(i, lyingStiffness_);
      } else {
        out.setTarget(i, out.defaults(i).target);
        out.scaleGains(i, isArm_[i] ? armStiffness_ : uprightStiffness_);
      }
    }
    setPhase(lying_ ? "lying" : "upright", ctx.time);
  }

  double lyingSlant_ = 0.8, hysteresis_ = 0.05, uprightStiffness_ = 0.6, armStiffness_ = 0.1, lyingStiffness_ = 0.1;
  std::vector<std::string> armNames_;
  YAML::Node relaxed_;
  std::vector<bool> isArm_;
  std::vector<double> relaxedTarget_;
  bool lying_ = false;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-default", "0.1.0",
                STUNTMAN_TYPE(Actuator, "default", DefaultController, kParams,
                              "the default controller (§4.1): moderate upright stance, or relaxed when lying"))
