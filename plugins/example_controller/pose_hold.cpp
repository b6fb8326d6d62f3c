// An example controller a third party would write: it holds every DOF of its systems at the pose
// they had when the simulation started, with a PD servo on joint torques (as a muscle would), and
// registers a console verb to change the stiffness.
#include <stuntman/plugin.hpp>

#include <algorithm>

namespace {

using namespace stuntman;

class PoseHold : public Actuator {
 public:
  void configure(const Params& p) override {
    kp_ = p.getDouble("kp");
    kd_ = p.getDouble("kd");
    torqueLimit_ = p.getDouble("torque_limit");
  }

  void init(World& world) override {
    for (System* s : systems) targets_.push_back(s->q);
    world.commands().add({"stiffen", {{"kp", ArgType::Number}}, "set the pose-hold stiffness (N*m/rad)", name(),
                          [this](World&, const Command& c) { kp_ = c.number(0); }});
  }

  void shutdown(World& world) override { world.commands().remove(name()); }

  // PD torques from the stage state, at every integrator stage. Only the first nv position
  // coordinates are servoed one-to-one: this example is for systems whose q and v match.
  void exert(World&, Stage& stage) override {
    for (size_t i = 0; i < systems.size(); ++i) {
      SystemStage* st = stage.find(systems[i]);
      if (!st) continue;
      const auto n = std::min(st->tau->size(), targets_[i].size());
      for (Eigen::Index k = 0; k < n; ++k) {
        const double tau = kp_ * (targets_[i][k] - (*st->q)[k]) - kd_ * (*st->v)[k];
        (*st->tau)[k] += std::clamp(tau, -torqueLimit_, torqueLimit_);
      }
    }
  }

 private:
  std::vector<Eigen::VectorXd> targets_;
  double kp_ = 0, kd_ = 0, torqueLimit_ = 0;
};

const ParamDecl kParams[] = {
    {"kp", STUNTMAN_PARAM_DOUBLE, "300", "N*m/rad", 0.0, 1e6, "stiffness"},
    {"kd", STUNTMAN_PARAM_DOUBLE, "30", "N*m*s/rad", 0.0, 1e5, "damping"},
    {"torque_limit", STUNTMAN_PARAM_DOUBLE, "1000", "N*m", 0.0, 1e6, "largest torque per DOF"},
};

}  // namespace

STUNTMAN_PLUGIN("example-pose-hold", "1.0.0",
                STUNTMAN_TYPE(Actuator, "example_pose_hold", PoseHold, kParams,
                              "holds the starting pose with PD joint torques"))
