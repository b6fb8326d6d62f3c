// Small controllers for the supervisor's tests. Their P, E, O and bids come from the YAML files
// in data/; their behaviour from parameters:
//   test_scripted  fails or succeeds after a time, or walks `arg1` steps of `step_period` s (one
//                  phase per step) and then succeeds; logs its start with the goal it was given;
//                  declares the value `test.steps` (steps taken) for its conditions.
//   test_wrong_api reports another controller API version (the supervisor must refuse it).
#include "stuntman/controller.hpp"
#include "stuntman/plugin.hpp"

#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;

const ParamDecl kParams[] = {
    {"fail_after", STUNTMAN_PARAM_DOUBLE, "-1", "s", 1, 0, "step() reports failure this long after start (< 0: never)"},
    {"succeed_after", STUNTMAN_PARAM_DOUBLE, "-1", "s", 1, 0, "step() reports success this long after start (< 0: never)"},
    {"step_period", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 100.0,
     "> 0: take goal-argument-1 steps of this length (phases 'step_1', ...), then succeed"},
    {"target", STUNTMAN_PARAM_DOUBLE, "0", "rad", -10.0, 10.0, "PD target written to every channel"},
};

class TestScripted : public Controller {
 public:
  void configure(const Params& p) override {
    failAfter_ = p.getDouble("fail_after");
    succeedAfter_ = p.getDouble("succeed_after");
    stepPeriod_ = p.getDouble("step_period");
    target_ = p.getDouble("target");
    stepsValue_ = declareValue("test.steps");
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    steps_ = static_cast<int>(std::lround(ctx.goal.number(0, -1.0)));
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s started: goal '%s', steps=%d", name().c_str(), ctx.goal.text().c_str(), steps_);
    ctx.world.log("test", name(), buf);
    for (size_t i = 0; i < out.size(); ++i) out.set(i, target_, 1.0, 0.1);
  }

  void updateValues(const ControlContext& ctx) override {
    setValue(stepsValue_, stepPeriod_ > 0 ? std::floor(ctx.controllerTime / stepPeriod_ + 1e-9) : 0.0);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput&) override {
    const double t = ctx.controllerTime;
    if (failAfter_ >= 0 && t >= failAfter_ - 1e-9) return ControlStatus::Failed;
    if (succeedAfter_ >= 0 && t >= succeedAfter_ - 1e-9) return ControlStatus::Succeeded;
    if (stepPeriod_ > 0) {
      const int taken = static_cast<int>(std::floor(t / stepPeriod_ + 1e-9));
      if (steps_ >= 0 && taken >= steps_) return ControlStatus::Succeeded;
      setPhase("step_" + std::to_string(taken + 1), ctx.time);
    }
    return ControlStatus::Nominal;
  }

  void stop(const ControlContext& ctx, ControlStatus status) override {
    ctx.world.log("test", name(), name() + " stopped: " + controlStatusName(status));
  }

 private:
  double failAfter_ = -1, succeedAfter_ = -1, stepPeriod_ = 0, target_ = 0;
  int steps_ = 0, stepsValue_ = -1;
};

class TestWrongApi : public TestScripted {
 public:
  uint32_t controllerApiVersion() const override { return STUNTMAN_CONTROLLER_API_VERSION + 100; }
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-test-controllers", "0.1.0",
                STUNTMAN_TYPE(Actuator, "test_scripted", TestScripted, kParams, "a scripted controller for tests"),
                STUNTMAN_TYPE(Actuator, "test_wrong_api", TestWrongApi, kParams, "a controller built for another API"))
