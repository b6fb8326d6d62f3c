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
#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  double reachShoulder, backShoulder, reachElbow, forwardHip, forwardKnee, backwardHip, backwardKnee;
  double braceTimeout, absorbTime, absorbStiffness, restStiffness;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"reach_shoulder", &Settings::reachShoulder, "1.6", "rad", 0.0, 3.1,
     "forward fall: shoulder flexion (arms forward)"},
    {"back_shoulder", &Settings::backShoulder, "0.8", "rad", 0.0, 0.87,
     "backward fall: shoulder extension (arms behind)"},
    {"reach_elbow", &Settings::reachElbow, "0.25", "rad", 0.0, 2.5, "elbow flexion while reaching"},
    {"forward_hip", &Settings::forwardHip, "-0.5", "rad", -2.0, 0.3, "forward fall: hip angle"},
    {"forward_knee", &Settings::forwardKnee, "0.5", "rad", 0.0, 2.5, "forward fall: knee flexion"},
    {"backward_hip", &Settings::backwardHip, "-0.9", "rad", -2.0, 0.3, "backward fall: hip angle"},
    {"backward_knee", &Settings::backwardKnee, "1.2", "rad", 0.0, 2.5, "backward fall: knee flexion"},
    {"brace_timeout", &Settings::braceTimeout, "1.5", "s", 0.1, 5.0,
     "brace: absorb after this time even without hand contact"},
    {"absorb_time", &Settings::absorbTime, "0.6", "s", 0.0, 5.0, "absorb: time before resting"},
    {"absorb_stiffness", &Settings::absorbStiffness, "0.5", "", 0.0, 10.0, "× the model's arm gains at impact"},
    {"rest_stiffness", &Settings::restStiffness, "0.2", "", 0.0, 10.0, "× the model's gains at rest"},
});

enum Phase { kBrace, kAbsorb, kRest };
const char* const kPhaseNames[] = {"brace", "absorb", "rest"};

class Fall : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    declarePhases({kPhaseNames, kPhaseNames + 3});
    forwardValue_ = declareValue("fall.forward");
    touchedValue_ = declareValue("fall.touched");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override { b_.resolve(ctx.model, channels); }

  void updateValues(const ControlContext& ctx) override {
    if (!active_) forward_ = direction(ctx) > 0;
    // Any ground contact other than the feet counts as the expected contact (E: within 3 s).
    const Sensors& s = ctx.sensors;
    if (active_ &&
        (s.contact(BodyGroup::Hands).active || s.contact(BodyGroup::Hip).active || s.contact(BodyGroup::Head).active ||
         s.contact(BodyGroup::Knees).active || s.contact(BodyGroup::Back).active))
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
        if (ctx.sensors.contact(BodyGroup::Hands).active || inPhase > s_.braceTimeout) enter(kAbsorb, ctx, out);
        break;
      case kAbsorb:
        if (inPhase > s_.absorbTime) enter(kRest, ctx, out);
        break;
      case kRest:
        break;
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
          if (b_.shoulder[s].ok()) out.setTarget(ch(b_.shoulder[s]), forward_ ? -s_.reachShoulder : s_.backShoulder);
          if (b_.elbow[s].ok()) out.setTarget(ch(b_.elbow[s]), s_.reachElbow);
          out.setTarget(ch(b_.leg[s].hip), forward_ ? s_.forwardHip : s_.backwardHip);
          out.setTarget(ch(b_.leg[s].knee), forward_ ? s_.forwardKnee : s_.backwardKnee);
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
          if (b_.shoulder[s].ok()) out.scaleGains(ch(b_.shoulder[s]), s_.absorbStiffness);
          if (b_.elbow[s].ok()) out.scaleGains(ch(b_.elbow[s]), s_.absorbStiffness);
        }
        break;
      case kRest:
        for (size_t i = 0; i < out.size(); ++i) out.scaleGains(i, s_.restStiffness);
        break;
    }
  }

  Biped b_;
  Settings s_{};
  int forwardValue_ = -1, touchedValue_ = -1;
  Phase phase_ = kBrace;
  bool active_ = false, forward_ = true, touched_ = false;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-fall", "0.1.0",
                STUNTMAN_TYPE(Actuator, "fall", Fall, kParams.decls,
                              "a protective fall forward or backward, the arms absorbing the impact (§4.2.2)"))
