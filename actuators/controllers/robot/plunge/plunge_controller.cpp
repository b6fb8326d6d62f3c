// The `plunge` controller (§4.3.2 of The Virtual Stuntman, Faloutsos et al. 2001): "the character
// can be instructed to lunge forward and upward at an angle specified by the user. When the hands
// contact the ground or 2 seconds after the last pose becomes active, the controller assumes
// success." Voluntary (goal `dive [ANGLE]`), a pose controller of six poses with time and sensor
// transitions (Fig. 5: "Plunge 6 T & S" for the robot); poses, P, E and O in
// assets/controllers/robot/plunge.yaml.
//
// The dive angle α (degrees above the horizontal, the goal's first argument, else the parameter
// `angle`) sets the take-off: the character tips forward about its ankles until the lean λ of its
// centre of mass from vertical reaches the take-off lean λ_0 = 90° − α, then extends hips, knees
// and ankles, so that the push along the body axis throws it forward and upward at about α.
// What the data cannot say is computed here and declared as condition values:
//   plunge.lean          λ, rad: the angle from vertical of the line from the mean foot (ankle)
//                        position to the COM, positive forward along the heading;
//   plunge.takeoff_lean  λ_0 = π/2 − α, rad (clamped to [0.1, 1.3]);
//   plunge.lean_excess   λ − λ_0, rad (the condition language has no arithmetic);
//   plunge.airtime       s since the flight phases began (0 before);
//   plunge.vertical_acceleration  c̈_v, m/s², the change of ċ_v between control steps (the shared
//                        `com.vertical_acceleration` reads the system's COM accelerations, which
//                        the simulator may leave at zero);
// and on activation every channel first returns to the model's rest targets and gains.
//
// Frames and units: world frame, y up; angles in rad inside, the user's α in degrees.
#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace stuntman;

struct Settings {
  double defaultAngleDeg;
  std::vector<std::string> footNames;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"angle", &Settings::defaultAngleDeg, "40", "deg", 5.0, 85.0,
     "dive angle above the horizontal when `dive` has no argument"},
    {"feet", &Settings::footNames, "[foot_l, foot_r]", "the foot bodies whose frames (ankles) pivot the lean"},
});

constexpr double kPi = 3.14159265358979323846;

class PlungeController : public PoseController {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    leanValue_ = declareValue("plunge.lean");
    takeoffValue_ = declareValue("plunge.takeoff_lean");
    excessValue_ = declareValue("plunge.lean_excess");
    airtimeValue_ = declareValue("plunge.airtime");
    accelValue_ = declareValue("plunge.vertical_acceleration");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    feet_.clear();
    for (const std::string& n : s_.footNames) {
      const int b = ctx.model.bodyIndex(n);
      if (b < 0) throw SceneError(params().where("feet"), "no body '" + n + "' in model '" + ctx.model.name + "'");
      feet_.push_back(b);
    }
    flight_ = machine().find("flight");
  }

  void updateValues(const ControlContext& ctx) override {
    // λ: the COM's lean from vertical about the mean ankle, forward positive.
    double lean = 0.0;
    const std::vector<BodyState>& bodies = ctx.system.bodies;
    if (!feet_.empty() && bodies.size() == ctx.model.bodies.size()) {
      Vec3 ankle = Vec3::Zero();
      for (int b : feet_) ankle += bodies[static_cast<size_t>(b)].p;
      ankle /= static_cast<double>(feet_.size());
      const Vec3 d = ctx.sensors.com - ankle;
      lean = std::atan2(d.dot(ctx.sensors.heading), std::max(1e-6, d.y()));
    }
    setValue(leanValue_, lean);
    // λ_0 from the user's angle (degrees above the horizontal).
    double angleDeg = ctx.goal.number(0, s_.defaultAngleDeg);
    if (!std::isfinite(angleDeg)) angleDeg = s_.defaultAngleDeg;
    const double takeoff = std::clamp(kPi / 2.0 - angleDeg * kPi / 180.0, 0.1, 1.3);
    setValue(takeoffValue_, takeoff);
    setValue(excessValue_, lean - takeoff);
    // c̈_v by a finite difference of ċ_v, once per control step.
    if (ctx.time > lastTime_ + 1e-9) {
      if (lastTime_ > -1e8) setValue(accelValue_, (ctx.sensors.comVelocity.y() - lastVy_) / (ctx.time - lastTime_));
      lastTime_ = ctx.time;
      lastVy_ = ctx.sensors.comVelocity.y();
    }
    // Time in the air, counted from entering the flight phases.
    const int s = machine().current();
    if (flight_ >= 0 && s >= flight_) {
      if (takeoffTime_ < 0) takeoffTime_ = ctx.time;
      setValue(airtimeValue_, ctx.time - takeoffTime_);
    } else {
      takeoffTime_ = -1.0;
      setValue(airtimeValue_, 0.0);
    }
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    takeoffTime_ = -1.0;
    out.resetToDefaults();
    PoseController::start(ctx, out);
  }

 private:
  Settings s_{};
  std::vector<int> feet_;
  int leanValue_ = -1, takeoffValue_ = -1, excessValue_ = -1, airtimeValue_ = -1, accelValue_ = -1;
  int flight_ = -1;
  double takeoffTime_ = -1.0, lastTime_ = -1e9, lastVy_ = 0.0;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-plunge", "0.1.0",
                STUNTMAN_TYPE(Actuator, "plunge", PlungeController, kParams.decls,
                              "dive forward and upward at the user's angle (Faloutsos et al. 2001, §4.3.2)"))
