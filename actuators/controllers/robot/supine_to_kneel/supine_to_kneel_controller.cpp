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
//            ankles by the ankle strategy in COM form (sagittal_biped.hpp), τ = −(k (d − d_ref) + b ḋ),
//            shared by the feet on the ground;
//   torso    (states in `torso_states`) SIMBICON's torso law through both hips holds the pelvis
//            pitch at `torso_pitch` (the knees and toes, or the feet, are the base); its flexing
//            part fades out over the last 0.15 rad of the hip's range (the scene does not enforce
//            joint limits; pose_feedback.hpp).
// Joint torques only: PD targets and gains from the poses, added ankle and hip torques.
#include "stuntman/biped/sagittal_biped.hpp"
#include "../planar_biped/pose_feedback.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"
#include "stuntman/trace.hpp"
#include "stuntman/world.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  std::vector<std::string> balanceNames, torsoNames;
  double comAhead, comK, comB, torsoPitch, torsoK, torsoD, trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"balance_states", &Settings::balanceNames, "[squat]", "states in which the ankles hold the COM over the feet"},
    {"com_ahead", &Settings::comAhead, "0.08", "m", -0.2, 0.3, "COM target ahead of the mean ankle in those states"},
    {"com_stiffness", &Settings::comK, "800", "N", 0.0, 1e5, "ankle strategy k, N*m per m"},
    {"com_damping", &Settings::comB, "200", "N*s", 0.0, 1e5, "ankle strategy b, N*m per m/s"},
    {"torso_states", &Settings::torsoNames, "[kneel, settle]", "states in which the torso law holds the pelvis pitch"},
    {"torso_pitch", &Settings::torsoPitch, "-0.2", "rad", -1.5, 1.5, "pelvis pitch held by the torso law"},
    {"torso_stiffness", &Settings::torsoK, "600", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", &Settings::torsoD, "80", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the state's measurements every this many s (0: off)"},
});

class SupineToKneelController : public PoseController {
 public:
  SupineToKneelController() {
    pitchValue_ = declareValue("s2k.pitch");
    rateValue_ = declareValue("s2k.pitch_rate");
    comValue_ = declareValue("s2k.com_ahead");
    trunkValue_ = declareValue("s2k.trunk");
  }

  void configure(const Params& p) override { s_ = kParams.read(p); }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    b_.resolve(ctx.model, channels);
    thorax_ = ctx.model.bodyIndex("thorax");
    if (thorax_ < 0) throw Error("supine_to_kneel: the model has no body 'thorax'");
    balanceStates_ = stateIds(machine(), s_.balanceNames, "supine_to_kneel", spec().file);
    torsoStates_ = stateIds(machine(), s_.torsoNames, "supine_to_kneel", spec().file);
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
    trace_.start(s_.trace);
    out.resetToDefaults();
    PoseController::start(ctx, out);
  }

 protected:
  void adjust(const ControlContext& ctx, int state, ControlOutput& out) override {
    const Sensors& s = ctx.sensors;
    const double ankleX = 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x());
    // The ankle strategy: the COM `com_ahead` ahead of the ankles, by the feet on the ground.
    if (hasState(balanceStates_, state)) {
      const double tau = -(s_.comK * (s.com.x() - ankleX - s_.comAhead) + s_.comB * s.comVelocity.x());
      for (int l = 0; l < 2; ++l)
        if (b_.footDown(ctx, l)) out.addTorque(static_cast<size_t>(b_.leg[l].ankle.ch), 0.5 * tau);
    }
    // The torso law: the pelvis pitch through both hips (the legs are the base).
    if (hasState(torsoStates_, state))
      addHipTorso(ctx, b_, torsoTorque(s_.torsoPitch, pitch(ctx), b_.pitchRate(ctx), s_.torsoK, s_.torsoD), out);
    if (trace_.due(ctx.time)) {
      trace_(ctx.world, name(), ctx.time,
             "%s pitch %+.2f rate %+.2f trunk %+.2f hip %+.2f knee %+.2f ankle %+.2f com %+.3f,%.3f ahead %+.3f "
             "v %.2f feet %d knees %d hip %d hands %d back %d",
             machine().currentName().c_str(), pitch(ctx), b_.pitchRate(ctx), angleOf(ctx, thorax_),
             Biped::q(ctx, b_.leg[0].hip), Biped::q(ctx, b_.leg[0].knee), Biped::q(ctx, b_.leg[0].ankle),
             s.com.x(), s.com.y(), s.com.x() - ankleX, s.comSpeed, s.contact(BodyGroup::Feet).active ? 1 : 0,
             s.contact(BodyGroup::Knees).active ? 1 : 0, s.contact(BodyGroup::Hip).active ? 1 : 0,
             s.contact(BodyGroup::Hands).active ? 1 : 0, s.contact(BodyGroup::Back).active ? 1 : 0);
    }
  }

 private:
  // The pelvis pitch in (−π/2, 3π/2]: lying on the back is π/2, rolled back over the head > π.
  double pitch(const ControlContext& ctx) const {
    const double p = b_.pitch(ctx);
    return p <= -0.5 * kPi ? p + 2.0 * kPi : p;
  }

  Biped b_;
  int thorax_ = -1, pitchValue_ = -1, rateValue_ = -1, comValue_ = -1, trunkValue_ = -1;
  Settings s_{};
  std::vector<int> balanceStates_, torsoStates_;
  Trace trace_;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-supine-to-kneel", "0.1.0",
                STUNTMAN_TYPE(Actuator, "supine_to_kneel", SupineToKneelController, kParams.decls,
                              "rise from lying on the back to kneeling (Faloutsos et al. 2001, §4.2.4)"))
