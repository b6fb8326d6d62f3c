// The skeleton's `skeleton_fall` controller (§4.2.2 of The Virtual Stuntman, Faloutsos et al.
// 2001): "Our implementation of the fall controller computes the direction of the fall and
// responds accordingly. It can therefore handle a variety of pushes" (Fig. 6: falls in different
// directions). "Its main action is to absorb the shock of the impact using mostly the hands."
//
// Direction: read once, at take-over, as the horizontal COM velocity (or, barely moving, the COM's
// offset from the centre of the support polygon); in the heading frame its sagittal and lateral
// parts say whether the fall is forward, backward or to a side (`side_cone`: beyond it from the
// sagittal axis it is a side fall). Three poses (Fig. 5: "Fall 3 T & S"):
//   brace   each wrist reaches, by arm IK (biped toolkit, limb_ik.hpp), for a point `reach`
//           × the arm's length from its shoulder toward the fall, `reach_down` below the
//           horizontal — recomputed every control step from the trunk's pose, so the hands keep
//           pointing at the ground ahead of the fall as the body turns; the elbows point out and
//           away from the fall. Knees and hips flex (more falling backward: sit toward the
//           ground); the head is kept from the ground: up falling forward, chin tucked falling
//           backward, bent away from the ground falling sideways.
//           S: a hand touches the ground; T: `brace_timeout` s.
//   absorb  the arms yield: shoulder and elbow gains × `absorb_stiffness` (a spring over the
//           arm's length, not a post). T: `absorb_time` s.
//   rest    every gain × `rest_stiffness`, toward the pose of absorb; O ends the controller.
// Values for assets/controllers/skeleton/fall.yaml: fall.forward, fall.backward (1 for a fall
// of that kind, fixed at take-over; before it, the current direction), fall.touched (any
// body but the feet touched the ground since take-over) and fall.head_first (the head touched the
// ground before either hand: E fails on it — the hands must take the impact).
// Frames: world, y up; the heading frame of heading_frame.hpp; angles in rad, DOF signs of
// docs/model_format.md (hip flexion negative, knee flexion positive, neck extension negative).
#include "stuntman/biped/heading_frame.hpp"
#include "stuntman/biped/limb_ik.hpp"
#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/trace.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  double sideCone, reach, reachDown, armStiffness;
  double forwardHip, forwardKnee, backwardHip, backwardKnee, sideHip, sideKnee;
  double forwardWaist, backwardWaist, neckUp, neckTuck, neckAway, ankleStiffness;
  double braceTimeout, absorbTime, absorbStiffness, restStiffness, trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"side_cone", &Settings::sideCone, "0.9", "rad", 0.0, 1.571,
     "a fall more than this from the sagittal axis is a side fall"},
    {"reach", &Settings::reach, "0.9", "", 0.3, 1.0, "wrist target distance from the shoulder / the arm's length"},
    {"reach_down", &Settings::reachDown, "0.6", "rad", -0.5, 1.571, "wrist target below the horizontal"},
    {"arm_stiffness", &Settings::armStiffness, "1.5", "", 0.0, 10.0, "× the model's arm gains while reaching"},
    {"forward_hip", &Settings::forwardHip, "-0.5", "rad", -2.0, 0.3, "forward fall: hip flexion"},
    {"forward_knee", &Settings::forwardKnee, "0.5", "rad", 0.0, 2.2, "forward fall: knee flexion"},
    {"backward_hip", &Settings::backwardHip, "-0.9", "rad", -2.0, 0.3, "backward fall: hip flexion"},
    {"backward_knee", &Settings::backwardKnee, "1.2", "rad", 0.0, 2.2, "backward fall: knee flexion"},
    {"side_hip", &Settings::sideHip, "-0.4", "rad", -2.0, 0.3, "side fall: hip flexion"},
    {"side_knee", &Settings::sideKnee, "0.6", "rad", 0.0, 2.2, "side fall: knee flexion"},
    {"forward_waist", &Settings::forwardWaist, "0.2", "rad", -0.5, 1.2, "forward fall: waist flexion"},
    {"backward_waist", &Settings::backwardWaist, "0.5", "rad", -0.5, 1.2, "backward fall: waist flexion (curl)"},
    {"neck_up", &Settings::neckUp, "0.5", "rad", 0.0, 1.0, "forward fall: neck extension (head up)"},
    {"neck_tuck", &Settings::neckTuck, "0.6", "rad", 0.0, 1.0, "backward fall: neck flexion (chin in)"},
    {"neck_away", &Settings::neckAway, "0.5", "rad", 0.0, 0.73, "side fall: neck bend away from the ground"},
    {"ankle_stiffness", &Settings::ankleStiffness, "0.3", "", 0.0, 10.0, "× the model's ankle gains"},
    {"brace_timeout", &Settings::braceTimeout, "1.5", "s", 0.1, 5.0, "absorb after this even without hand contact"},
    {"absorb_time", &Settings::absorbTime, "0.6", "s", 0.0, 5.0, "absorb: time before resting"},
    {"absorb_stiffness", &Settings::absorbStiffness, "0.5", "", 0.0, 10.0, "× the model's arm gains at impact"},
    {"rest_stiffness", &Settings::restStiffness, "0.2", "", 0.0, 10.0, "× the model's gains at rest"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the direction and the hands every this many s (0: off)"},
});

enum Phase { kBrace, kAbsorb, kRest };
const char* const kPhaseNames[] = {"brace", "absorb", "rest"};
enum class Kind { Forward, Backward, Side };

class SkeletonFall : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    declarePhases({kPhaseNames, kPhaseNames + 3});
    forwardValue_ = declareValue("fall.forward");
    backwardValue_ = declareValue("fall.backward");
    touchedValue_ = declareValue("fall.touched");
    headFirstValue_ = declareValue("fall.head_first");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    body_ = BodyModel::fromModel(ctx.model, channels);
    for (const ArmModel& arm : body_.arm)
      if (!arm.ok()) throw Error("skeleton_fall: the model '" + ctx.model.name + "' has no shoulder and elbow joints");
  }

  void updateValues(const ControlContext& ctx) override {
    if (!active_) direction(ctx);
    const Sensors& s = ctx.sensors;
    if (active_ &&
        (s.contact(BodyGroup::Hands).active || s.contact(BodyGroup::Hip).active || s.contact(BodyGroup::Head).active ||
         s.contact(BodyGroup::Knees).active || s.contact(BodyGroup::Back).active))
      touched_ = true;
    if (active_ && s.contact(BodyGroup::Hands).active) handsDown_ = true;
    if (active_ && s.contact(BodyGroup::Head).active && !handsDown_) headFirst_ = true;
    setValue(headFirstValue_, headFirst_ ? 1.0 : 0.0);
    setValue(forwardValue_, kind_ == Kind::Forward ? 1.0 : 0.0);
    setValue(backwardValue_, kind_ == Kind::Backward ? 1.0 : 0.0);
    setValue(touchedValue_, touched_ ? 1.0 : 0.0);
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    active_ = true;
    touched_ = handsDown_ = headFirst_ = false;
    direction(ctx);
    trace_.start(s_.trace);
    out.resetToDefaults();
    enter(kBrace, ctx, out);
    char line[160];
    std::snprintf(line, sizeof line, "falling %s: direction (%.2f, %.2f) in the heading frame, COM speed %.2f m/s",
                  kind_ == Kind::Forward    ? "forward"
                  : kind_ == Kind::Backward ? "backward"
                                            : "sideways",
                  sagittal_, lateral_, ctx.sensors.comHorizontalSpeed);
    ctx.world.log("trace", name(), line);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double inPhase = ctx.time - phaseStart();
    switch (phase_) {
      case kBrace:
        reach(ctx, out);
        if (ctx.sensors.contact(BodyGroup::Hands).active || inPhase > s_.braceTimeout) enter(kAbsorb, ctx, out);
        break;
      case kAbsorb:
        if (inPhase > s_.absorbTime) enter(kRest, ctx, out);
        break;
      case kRest:
        break;
    }
    trace_(ctx.world, name(), ctx.time, "%s: hands %d head %d hip %d, COM speed %.2f", kPhaseNames[phase_],
           ctx.sensors.contact(BodyGroup::Hands).active ? 1 : 0, ctx.sensors.contact(BodyGroup::Head).active ? 1 : 0,
           ctx.sensors.contact(BodyGroup::Hip).active ? 1 : 0, ctx.sensors.comSpeed);
    return ControlStatus::Nominal;
  }

  void stop(const ControlContext&, ControlStatus) override { active_ = false; }

 private:
  // The fall's direction in the world (unit, horizontal) and its kind.
  void direction(const ControlContext& ctx) {
    const Sensors& s = ctx.sensors;
    Vec3 d(s.comVelocity.x(), 0.0, s.comVelocity.z());
    if (d.norm() < 0.05) {
      const Vec2 c = s.support.centre();
      d = Vec3(s.com.x() - c.x(), 0.0, s.com.z() - c.y());
    }
    if (d.norm() < 1e-6) d = -s.heading;  // no clue at all: backward, the paper's Fig. 1
    fall_ = d.normalized();
    sagittal_ = fall_.dot(s.heading);
    lateral_ = fall_.dot(s.lateral);
    const double angle = std::atan2(std::abs(lateral_), std::abs(sagittal_));
    kind_ = angle > s_.sideCone ? Kind::Side : sagittal_ > 0 ? Kind::Forward : Kind::Backward;
  }

  // Brace: the wrists toward the ground ahead of the fall, from the trunk's pose now.
  void reach(const ControlContext& ctx, ControlOutput& out) {
    const auto& bodies = ctx.system.bodies;
    const Vec3 toward = std::cos(s_.reachDown) * fall_ - std::sin(s_.reachDown) * Vec3::UnitY();
    for (int side = 0; side < kSides; ++side) {
      const ArmModel& arm = body_.arm[static_cast<size_t>(side)];
      const BodyState& trunk = bodies[static_cast<size_t>(arm.trunk)];
      const Vec3 shoulder = trunk.toWorld(arm.shoulderOffset);
      const double length = arm.upperArmLength + arm.forearmLength;
      const Vec3 outward = (side == 0 ? -1.0 : 1.0) * ctx.sensors.lateral;
      const ArmAngles a = solveArm(ctx.model, arm, trunk, shoulder + s_.reach * length * toward, outward - 0.5 * fall_);
      setArmTargets(out, arm, a);
    }
  }

  void enter(Phase p, const ControlContext& ctx, ControlOutput& out) {
    phase_ = p;
    setPhase(kPhaseNames[p], ctx.time);
    auto ch = [](const Channel& c) { return static_cast<size_t>(c.ch); };
    switch (p) {
      case kBrace: {
        const double hip = kind_ == Kind::Forward    ? s_.forwardHip
                           : kind_ == Kind::Backward ? s_.backwardHip
                                                     : s_.sideHip;
        const double knee = kind_ == Kind::Forward    ? s_.forwardKnee
                            : kind_ == Kind::Backward ? s_.backwardKnee
                                                      : s_.sideKnee;
        for (const LegModel& leg : body_.leg) {
          out.setTarget(ch(leg.hip[0]), hip);
          out.setTarget(ch(leg.knee[0]), knee);
          for (int i = 0; i < leg.ankle.count; ++i) out.scaleGains(ch(leg.ankle[i]), s_.ankleStiffness);
        }
        for (const ArmModel& arm : body_.arm) {
          for (int i = 0; i < arm.shoulder.count; ++i) out.scaleGains(ch(arm.shoulder[i]), s_.armStiffness);
          out.scaleGains(ch(arm.elbow[0]), s_.armStiffness);
        }
        if (body_.waist.ok())
          out.setTarget(ch(body_.waist[0]), kind_ == Kind::Backward ? s_.backwardWaist : s_.forwardWaist);
        if (body_.neck.ok()) {
          out.setTarget(ch(body_.neck[0]), kind_ == Kind::Forward    ? -s_.neckUp
                                           : kind_ == Kind::Backward ? s_.neckTuck
                                                                     : 0.0);
          // Bend away from the ground: a fall to the right (lateral > 0) bends the head left.
          if (body_.neck.count > 1 && kind_ == Kind::Side)
            out.setTarget(ch(body_.neck[1]), lateral_ > 0 ? -s_.neckAway : s_.neckAway);
        }
        break;
      }
      case kAbsorb:
        for (const ArmModel& arm : body_.arm) {
          for (int i = 0; i < arm.shoulder.count; ++i) out.scaleGains(ch(arm.shoulder[i]), s_.absorbStiffness);
          out.scaleGains(ch(arm.elbow[0]), s_.absorbStiffness);
        }
        break;
      case kRest:
        for (size_t i = 0; i < out.size(); ++i) out.scaleGains(i, s_.restStiffness);
        break;
    }
  }

  Settings s_{};
  BodyModel body_;
  Trace trace_;
  int forwardValue_ = -1, backwardValue_ = -1, touchedValue_ = -1, headFirstValue_ = -1;
  Phase phase_ = kBrace;
  Kind kind_ = Kind::Backward;
  Vec3 fall_ = -Vec3::UnitX();
  double sagittal_ = 0.0, lateral_ = 0.0;
  bool active_ = false, touched_ = false, handsDown_ = false, headFirst_ = false;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-skeleton-fall", "0.1.0",
                STUNTMAN_TYPE(Actuator, "skeleton_fall", SkeletonFall, kParams.decls,
                              "a protective fall in any direction, the arms reaching toward it (§4.2.2)"))
