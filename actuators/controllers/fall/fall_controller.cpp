// The `fall` controller (§4.2.2 of The Virtual Stuntman, Faloutsos et al. 2001): when the centre
// of mass has left the support polygon and no step can save the stance, fall "in a way that
// minimizes the damage": the arms reach toward the ground on the side of the fall and absorb the
// impact, the head is kept away from the ground. Direction-aware: the fall direction is read
// once, at take-over, from the sagittal COM velocity ċ · heading (or, barely moving, from the side
// of the feet the COM leans to). Three poses (Fig. 5: "Fall 3 T & S"), sequenced in code because
// each has a forward and a backward version:
//
//   brace   forward: shoulders flexed (arms forward and down, −`reach_shoulder`), elbows a little
//           bent, hips and knees flexed, neck extended (head up); backward: shoulders extended
//           behind (`back_shoulder`), knees and hips flexed (sit toward the ground), chin tucked.
//           S: a hand touches the ground;  T: `brace_timeout` s (to absorb anyway)
//   absorb  the arms yield: shoulder and elbow gains × `absorb_stiffness` — a spring that takes
//           the impact over the length of the arm rather than a post that jars
//           T: `absorb_time` s
//   rest    everything relaxes (gains × `rest_stiffness`) toward the pose of absorb; O ends it.
//
// Values for the YAML conditions (assets/controllers/robot/fall.yaml):
//   fall.forward   1 when falling forward (fixed at take-over; before it, the current direction)
//   fall.touched   1 once any body of the character touched the ground since take-over
// Frames: world, y up, the planar robot faces +x; DOF signs of docs/model_format.md (hip and
// shoulder flexion negative, knee and elbow flexion positive, waist forward bend positive).
#include "../planar_biped/planar_biped.hpp"

#include "stuntman/plugin.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

const ParamDecl kParams[] = {
    {"reach_shoulder", STUNTMAN_PARAM_DOUBLE, "1.6", "rad", 0.0, 3.1, "forward fall: shoulder flexion (arms forward)"},
    {"back_shoulder", STUNTMAN_PARAM_DOUBLE, "0.8", "rad", 0.0, 0.87, "backward fall: shoulder extension (arms behind)"},
    {"reach_elbow", STUNTMAN_PARAM_DOUBLE, "0.25", "rad", 0.0, 2.5, "elbow flexion while reaching"},
    {"forward_hip", STUNTMAN_PARAM_DOUBLE, "-0.5", "rad", -2.0, 0.3, "forward fall: hip angle"},
    {"forward_knee", STUNTMAN_PARAM_DOUBLE, "0.5", "rad", 0.0, 2.5, "forward fall: knee flexion"},
    {"backward_hip", STUNTMAN_PARAM_DOUBLE, "-0.9", "rad", -2.0, 0.3, "backward fall: hip angle"},
    {"backward_knee", STUNTMAN_PARAM_DOUBLE, "1.2", "rad", 0.0, 2.5, "backward fall: knee flexion"},
    {"brace_timeout", STUNTMAN_PARAM_DOUBLE, "1.5", "s", 0.1, 5.0, "brace: absorb after this time even without hand contact"},
    {"absorb_time", STUNTMAN_PARAM_DOUBLE, "0.6", "s", 0.0, 5.0, "absorb: time before resting"},
    {"absorb_stiffness", STUNTMAN_PARAM_DOUBLE, "0.5", "", 0.0, 10.0, "× the model's arm gains at impact"},
    {"rest_stiffness", STUNTMAN_PARAM_DOUBLE, "0.2", "", 0.0, 10.0, "× the model's gains at rest"},
};

enum Phase { kBrace, kAbsorb, kRest };
const char* const kPhaseNames[] = {"brace", "absorb", "rest"};

class Fall : public Controller {
 public:
  void configure(const Params& p) override {
    reachShoulder_ = p.getDouble("reach_shoulder");
    backShoulder_ = p.getDouble("back_shoulder");
    reachElbow_ = p.getDouble("reach_elbow");
    forwardHip_ = p.getDouble("forward_hip");
    forwardKnee_ = p.getDouble("forward_knee");
    backwardHip_ = p.getDouble("backward_hip");
    backwardKnee_ = p.getDouble("backward_knee");
    braceTimeout_ = p.getDouble("brace_timeout");
    absorbTime_ = p.getDouble("absorb_time");
    absorbStiffness_ = p.getDouble("absorb_stiffness");
    restStiffness_ = p.getDouble("rest_stiffness");
    declarePhases({kPhaseNames, kPhaseNames + 3});
    forwardValue_ = declareValue("fall.forward");
    touchedValue_ = declareValue("fall.touched");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void updateValues(const ControlContext& ctx) override {
    if (!active_) forward_ = direction(ctx) > 0;
    // Any ground contact other than the feet counts as the expected contact (E: within 3 s).
    const Sensors& s = ctx.sensors;
    if (active_ && (s.contact(BodyGroup::Hands).active || s.contact(BodyGroup::Hip).active ||
                    s.contact(BodyGroup::Head).active || s.contact(BodyGroup::Knees).active ||
                    s.contact(BodyGroup::Back).active))
      touched_ = true;
    setValue(forwardValue_, forward_ ? 1.0 : 0.0);
    setValue(touchedValue_, touched_ ? 1.0 : 0.0);
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    active_ = true;
    touched_ = false;
    forward_ = direction(ctx) > 0;
    out.resetToDefaults();
    enter(kBrace, ctx, out);
    char line[120];
    std::snprintf(line, sizeof line, "falling %s: sagittal COM velocity %+.3f m/s", forward_ ? "forward" : "backward",
                  ctx.sensors.comSagittalVelocity);
    ctx.world.log("trace", name(), line);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double inPhase = ctx.time - phaseStart();
    switch (phase_) {
      case kBrace:
        if (ctx.sensors.contact(BodyGroup::Hands).active || inPhase > braceTimeout_) enter(kAbsorb, ctx, out);
        break;
      case kAbsorb:
        if (inPhase > absorbTime_) enter(kRest, ctx, out);
        break;
      case kRest: break;
    }
    return ControlStatus::Nominal;
  }

  void stop(const ControlContext&, ControlStatus) override { active_ = false; }

 private:
  double direction(const ControlContext& ctx) const {
    const Sensors& s = ctx.sensors;
    if (std::abs(s.comSagittalVelocity) > 0.05) return s.comSagittalVelocity;
    // Barely moving: the side of the feet the COM leans to (the middle of the feet is ~7 cm
    // ahead of the ankles).
    const double mid = 0.5 * (b_.ankle(ctx, kLeft).x() + b_.ankle(ctx, kRight).x()) + 0.07;
    return (s.com - Vec3(mid, 0, 0)).dot(s.heading);
  }

  void enter(Phase p, const ControlContext& ctx, ControlOutput& out) {
    phase_ = p;
    setPhase(kPhaseNames[p], ctx.time);
    auto ch = [](Dof d) { return static_cast<size_t>(d.ch); };
    switch (p) {
      case kBrace:
        for (int s = 0; s < 2; ++s) {
          if (b_.shoulder[s].ok()) out.setTarget(ch(b_.shoulder[s]), forward_ ? -reachShoulder_ : backShoulder_);
          if (b_.elbow[s].ok()) out.setTarget(ch(b_.elbow[s]), reachElbow_);
          out.setTarget(ch(b_.leg[s].hip), forward_ ? forwardHip_ : backwardHip_);
          out.setTarget(ch(b_.leg[s].knee), forward_ ? forwardKnee_ : backwardKnee_);
          out.setTarget(ch(b_.leg[s].ankle), 0.0);
          out.scaleGains(ch(b_.leg[s].ankle), 0.3);
          if (b_.shoulder[s].ok()) out.scaleGains(ch(b_.shoulder[s]), 1.5);
          if (b_.elbow[s].ok()) out.scaleGains(ch(b_.elbow[s]), 1.5);
        }
        // Head away from the ground: up (extended) forward, chin tucked backward.
        if (b_.neck.ok()) out.setTarget(ch(b_.neck), forward_ ? -0.5 : 0.6);
        out.setTarget(ch(b_.waist), forward_ ? 0.2 : 0.5);
        break;
      case kAbsorb:
        for (int s = 0; s < 2; ++s) {
          if (b_.shoulder[s].ok()) out.scaleGains(ch(b_.shoulder[s]), absorbStiffness_);
          if (b_.elbow[s].ok()) out.scaleGains(ch(b_.elbow[s]), absorbStiffness_);
        }
        break;
      case kRest:
        for (size_t i = 0; i < out.size(); ++i) out.scaleGains(i, restStiffness_);
        break;
    }
  }

  Biped b_;
  double reachShoulder_ = 1.6, backShoulder_ = 0.8, reachElbow_ = 0.25, forwardHip_ = -0.5, forwardKnee_ = 0.5,
         backwardHip_ = -0.9, backwardKnee_ = 1.2, braceTimeout_ = 1.5, absorbTime_ = 0.6, absorbStiffness_ = 0.5,
         restStiffness_ = 0.2;
  int forwardValue_ = -1, touchedValue_ = -1;
  Phase phase_ = kBrace;
  bool active_ = false, forward_ = true, touched_ = false;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-fall", "0.1.0",
                STUNTMAN_TYPE(Actuator, "fall", Fall, kParams,
                              "a protective fall forward or backward, the arms absorbing the impact (§4.2.2)"))
