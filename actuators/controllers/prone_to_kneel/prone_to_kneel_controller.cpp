// The `prone_to_kneel` controller (§4.2.6 of The Virtual Stuntman, Faloutsos et al. 2001, the
// two-dimensional model, Fig. 9): from lying face down, hands on the ground, draw the knees under
// the hips, go back over the heels and raise the trunk into a kneel on knees and tucked toes
// (one that kneel_to_crouch accepts). P, E and O are data, in
// assets/controllers/robot/prone_to_kneel.yaml.
//
// Method. Each phase sets world-frame segment angles (planar_biped.hpp: counter-clockwise pitch,
// a segment's angle is that of its body frame, 0 hanging straight down) and turns them into PD
// targets from the measured angles of the neighbouring segments, so every target is feedback:
//   arm      shoulder* = φ_thorax − φ_arm*            (the arm's world angle, whatever the trunk)
//   thigh    knee* = φ_thigh* − φ_shank               (the shank lies on the ground: its base)
//   pelvis   hip* = θp* − φ_thigh, plus the torso law τ = k (θp* − θp) − d θ̇p on the hips
// Phases (hands, knees, drop and back are E's first phase, `rise` its second, `kneel` its third):
//   hands    the arms press their fingertips on the ground beside the hips (`hands_time`); while
//            the first phase lasts they keep doing so, the upper arm's world angle chosen from
//            the shoulder's height (E: hands or hip on the ground)
//   knees    the hips flex to `knees_hip` while the knees keep the shanks flat on the ground; S:
//            knees down, hip up, thighs past `knees_thigh` (or 1 s more); stuck hips-high on
//            the tucked toes with the knees up (still): drop
//   drop     hips and knees flex fast (`drop_knee`): the knees swing under the pelvis; S: knees
//            down
//   back     the hips go back and down over the heels (the thigh's world angle through the knee,
//            the pelvis to `back_pitch` through the hip and the torso law); S: v^u_y > 0.72
//   rise     the pelvis servoes to `kneel_pitch` (facing slightly up: O's v^f_y > 0), the arms
//            hang; S: the pelvis past 0 and the kneeling posture < 0.5 rad
//   kneel    hold, softer; O ends it.
// STATUS: does not reach O yet. The hips' reaction pitches pelvis and trunk over the chest (a
// pike, hips high, head down) instead of drawing the knees under the hips (holding the pelvis
// with the waist instead rolls the robot forward over its head); after `drop` the knee servo
// flips the light shanks up rather than taking the hips back over the heels; and the arms (100
// and 80 N*m shoulders and elbows) are too weak to push the chest up or the body back.
// Joint torques only: PD targets, gains and added hip torques.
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
    {"hands_time", STUNTMAN_PARAM_DOUBLE, "0.5", "s", 0.1, 5.0, "duration of placing the hands"},

    {"knees_hip", STUNTMAN_PARAM_DOUBLE, "-1.9", "rad", -2.09, 0.0, "hip flexion with the knees under the pelvis"},
    {"knees_thigh", STUNTMAN_PARAM_DOUBLE, "-0.4", "rad", -1.5, 1.0, "thighs' world angle that ends the draw of the knees"},
    {"back_pitch", STUNTMAN_PARAM_DOUBLE, "-0.6", "rad", -1.5, 0.5, "pelvis pitch at the end of the push back"},
    {"knees_time", STUNTMAN_PARAM_DOUBLE, "1.0", "s", 0.1, 5.0, "duration of the thighs' swing under the hips"},
    {"drop_knee", STUNTMAN_PARAM_DOUBLE, "1.8", "rad", 0.0, 3.0, "knee flexion the knees swing under the pelvis with"},
    {"back_time", STUNTMAN_PARAM_DOUBLE, "1.2", "s", 0.1, 5.0, "duration of the hips' travel back over the heels"},
    {"rise_time", STUNTMAN_PARAM_DOUBLE, "1.0", "s", 0.1, 5.0, "duration of the trunk's rise"},
    {"kneel_pitch", STUNTMAN_PARAM_DOUBLE, "0.12", "rad", -0.5, 0.5, "pelvis pitch in the kneel (> 0: facing up)"},
    {"kneel_knee", STUNTMAN_PARAM_DOUBLE, "2.7", "rad", 2.0, 3.0, "knee flexion in the kneel"},
    {"kneel_ankle", STUNTMAN_PARAM_DOUBLE, "0.4", "rad", -0.87, 0.4, "ankle flexion in the kneel (tucked toes)"},
    {"torso_stiffness", STUNTMAN_PARAM_DOUBLE, "600", "N*m", 0.0, 1e5, "torso law k, N*m per rad"},
    {"torso_damping", STUNTMAN_PARAM_DOUBLE, "80", "N*m*s", 0.0, 1e5, "torso law d, N*m per rad/s"},
    {"trace", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 10.0, "log the phase's measurements every this many s (0: off)"},
};

enum Phase { kHands, kKnees, kDrop, kBack, kRise, kKneel };
const char* const kPhaseNames[] = {"hands", "knees", "drop", "back", "rise", "kneel"};

// World pitch of a body's frame (its segment angle), rad.
double angleOf(const ControlContext& c, int body) {
  const Mat3& R = Biped::body(c, body).R;
  return std::atan2(R(1, 0), R(0, 0));
}

constexpr double kArm = 0.3348 + 0.4572;  // robot.yaml: shoulder to fingertips, m
constexpr double kFingerPress = 0.25;     // m: fingertip target below the ground (the arms push)
constexpr double kShankFlat = -1.5;  // rad: a shank lying on the ground, knee ahead

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }



class ProneToKneel : public Controller {
 public:
  void configure(const Params& p) override {
    handsTime_ = p.getDouble("hands_time");
    kneesHip_ = p.getDouble("knees_hip");
    kneesThigh_ = p.getDouble("knees_thigh");
    backPitch_ = p.getDouble("back_pitch");
    dropKnee_ = p.getDouble("drop_knee");
    kneesTime_ = p.getDouble("knees_time");
    backTime_ = p.getDouble("back_time");
    riseTime_ = p.getDouble("rise_time");
    kneelPitch_ = p.getDouble("kneel_pitch");
    kneelKnee_ = p.getDouble("kneel_knee");
    kneelAnkle_ = p.getDouble("kneel_ankle");
    torsoK_ = p.getDouble("torso_stiffness");
    torsoD_ = p.getDouble("torso_damping");
    trace_ = p.getDouble("trace");
    declarePhases({kPhaseNames, kPhaseNames + 6});
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    b_.resolve(ctx.model, channels);
    thorax_ = ctx.model.bodyIndex("thorax");
    const char* sides[2] = {"l", "r"};
    for (int s = 0; s < 2; ++s) {
      thigh_[s] = ctx.model.bodyIndex(std::string("thigh_") + sides[s]);
      shank_[s] = ctx.model.bodyIndex(std::string("shank_") + sides[s]);
      upperArm_[s] = ctx.model.bodyIndex(std::string("upper_arm_") + sides[s]);
      forearm_[s] = ctx.model.bodyIndex(std::string("forearm_") + sides[s]);
      if (thigh_[s] < 0 || shank_[s] < 0 || upperArm_[s] < 0 || forearm_[s] < 0) throw Error("prone_to_kneel: the model lacks a leg or arm body");
    }
    if (thorax_ < 0) throw Error("prone_to_kneel: the model has no body 'thorax'");
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    out.resetToDefaults();
    for (size_t i = 0; i < out.size(); ++i) out.setTarget(i, ctx.system.q[out[i].q]);
    enter(kHands, ctx);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    const double t = ctx.time - phaseStart();
    const Sensors& s = ctx.sensors;
    const double pitch = b_.pitch(ctx), thorax = angleOf(ctx, thorax_);
    const double shoulderY = shoulderHeight(ctx);
    const bool knees = s.contact(BodyGroup::Knees).active, hip = s.contact(BodyGroup::Hip).active;
    double thigh = 0.0, shank = 0.0;
    for (int l = 0; l < 2; ++l) thigh += 0.5 * angleOf(ctx, thigh_[l]), shank += 0.5 * angleOf(ctx, shank_[l]);

    // Transitions: time (T) and sensors (S).
    switch (phase_) {
      case kHands:
        if (t >= handsTime_) enter(kKnees, ctx);
        break;
      case kKnees:
        if (t >= kneesTime_ && knees && !hip && (thigh > kneesThigh_ || t >= kneesTime_ + 1.0)) enter(kBack, ctx);
        else if (t >= kneesTime_ + 0.5 && !knees && !hip && s.comSpeed < 0.05) enter(kDrop, ctx);
        break;
      case kDrop:
        if (knees && t >= 0.2) enter(kBack, ctx);
        break;
      case kBack:
        if (t >= 0.5 * backTime_ && knees && s.up.y() > 0.72 && thigh > 0.6) enter(kRise, ctx);
        break;
      case kRise:
        if (t >= riseTime_ && pitch > 0.02 && kneelPosture(ctx) < 0.5) enter(kKneel, ctx);
        break;
      case kKneel: break;
    }

    const double u = phaseTime(ctx);
    double pitchTarget = pitch, thighTarget = thigh, hipTarget = hip0_, kneeTarget = knee0_, waist = 0.0, ankle = -0.5;
    bool legsWorld = false, shankFlat = false, torso = false;
    switch (phase_) {
      case kHands:
        // The arms press their fingertips on the ground beside the hips; the knees bend a little.
        kneeTarget = lerp(knee0_, 0.3, smooth(u / handsTime_));
        break;
      case kKnees: {
        // The hips flex fully with the shanks kept flat on the ground (knees and tucked toes):
        // the pelvis rises and the knees come under it; the trunk pivots on the chest.
        const double w = smooth(u / kneesTime_);
        hipTarget = lerp(hip0_, kneesHip_, w);
        shankFlat = true;
        ankle = lerp(-0.5, kneelAnkle_, w);
        break;
      }
      case kDrop:
        // Hips high on the toes and the head (the knees off the ground): hips and knees flex
        // fast, the knees swing forward under the pelvis and land.
        hipTarget = -2.05;
        kneeTarget = dropKnee_;
        ankle = kneelAnkle_;
        break;
      case kBack: {
        // The hips go back and down over the heels: the thighs turn forward about the knees
        // (the shanks are the base) and the pelvis pitches up, held by the torso law.
        const double w = smooth(u / backTime_);
        thighTarget = lerp(thigh0_, kneelKnee_ + shank, w);
        pitchTarget = lerp(pitch0_, backPitch_, w);
        waist = lerp(waist0_, 0.4, w);
        ankle = kneelAnkle_;
        legsWorld = torso = true;
        break;
      }
      case kRise:
      case kKneel: {
        // The trunk rises over the knees to `kneel_pitch`.
        const double w = phase_ == kKneel ? 1.0 : smooth(u / riseTime_);
        thighTarget = kneelKnee_ + shank;
        pitchTarget = lerp(pitch0_, kneelPitch_, w);
        waist = lerp(waist0_, 0.0, w);
        ankle = kneelAnkle_;
        legsWorld = torso = true;
        break;
      }
    }

    // Arms: while E's first phase needs them (hands or hip on the ground), the fingertips stay on
    // the ground: the upper arm's world angle is chosen for the shoulder's height; then they hang.
    double armTarget = lerp(arm0_, 0.1, smooth(u / riseTime_)), elbow = 0.3;
    if (phase_ <= kBack) {
      armTarget = -std::acos(std::clamp((shoulderY + kFingerPress) / kArm, -1.0, 1.0));
      elbow = 0.05;
    }
    for (int l = 0; l < 2; ++l) {
      out.setTarget(ch(b_.shoulder[l]), std::clamp(wrap(thorax - armTarget), -3.14, 0.87));
      out.setTarget(ch(b_.elbow[l]), elbow);
    }
    out.setTarget(ch(b_.waist), waist);
    if (b_.back.ok()) out.setTarget(ch(b_.back), 0.0);
    if (b_.neck.ok()) out.setTarget(ch(b_.neck), phase_ <= kKnees ? -0.4 : 0.0);
    // Legs: joint targets, or world angles — the thigh through the knee (the shank is the base),
    // the pelvis through the hip — plus the torso law once the knees carry the body.
    for (int l = 0; l < 2; ++l) {
      const double sh = angleOf(ctx, shank_[l]), th = angleOf(ctx, thigh_[l]);
      double knee = kneeTarget, hipT = hipTarget;
      if (shankFlat) knee = std::clamp(wrap(th - kShankFlat), -0.05, 2.95);
      if (legsWorld) {
        knee = std::clamp(wrap(thighTarget - sh), -0.05, 2.95);
        hipT = std::clamp(wrap(pitchTarget - th), -2.09, 0.35);
      }
      out.setTarget(ch(b_.leg[l].knee), knee);
      out.setTarget(ch(b_.leg[l].hip), hipT);
      out.setTarget(ch(b_.leg[l].ankle), ankle);
      if (torso) out.addTorque(ch(b_.leg[l].hip), 0.5 * torsoTorque(pitchTarget, pitch, b_.pitchRate(ctx), torsoK_, torsoD_));
    }
    if (phase_ == kKneel)
      for (size_t i = 0; i < out.size(); ++i) out.scaleGains(i, 0.8);
    if (phase_ == kDrop)
      for (int l = 0; l < 2; ++l) out.scaleGains(ch(b_.leg[l].hip), 1.5), out.scaleGains(ch(b_.leg[l].knee), 1.5);

    if (trace_ > 0.0 && ctx.time >= nextTrace_) {
      nextTrace_ = ctx.time + trace_;
      char line[320];
      std::snprintf(line, sizeof line,
                    "%s sh %+.2f el %+.2f arm %+.2f pitch %+.2f thorax %+.2f thigh %+.2f shank %+.2f shY %.2f com %+.3f,%.3f v %.2f hands %d knees %d hip %d feet %d post %.2f",
                    kPhaseNames[phase_], Biped::q(ctx, b_.shoulder[0]), Biped::q(ctx, b_.elbow[0]), angleOf(ctx, upperArm_[0]), pitch, thorax, thigh, shank, shoulderY, s.com.x(), s.com.y(), s.comSpeed,
                    s.contact(BodyGroup::Hands).active ? 1 : 0, knees ? 1 : 0, hip ? 1 : 0, s.contact(BodyGroup::Feet).active ? 1 : 0,
                    kneelPosture(ctx));
      ctx.world.log("trace", name(), line);
    }
    return ControlStatus::Nominal;
  }

 private:
  static size_t ch(Dof d) { return static_cast<size_t>(d.ch); }

  double phaseTime(const ControlContext& ctx) const { return ctx.time - phaseStart(); }

  // Height of the shoulder joints above the ground, m.
  double shoulderHeight(const ControlContext& ctx) const { return Biped::body(ctx, upperArm_[0]).p.y(); }

  // The paper's kneeling measure (1/n) Σ |q_i − q0_i| over hips and knees, q0 = [−1.43, 2.92].
  double kneelPosture(const ControlContext& ctx) const {
    double sum = 0.0;
    for (int l = 0; l < 2; ++l) sum += std::abs(Biped::q(ctx, b_.leg[l].hip) + 1.43) + std::abs(Biped::q(ctx, b_.leg[l].knee) - 2.92);
    return 0.25 * sum;
  }

  void enter(Phase p, const ControlContext& ctx) {
    phase_ = p;
    setPhase(kPhaseNames[p], ctx.time);
    pitch0_ = b_.pitch(ctx);
    thigh0_ = 0.5 * (angleOf(ctx, thigh_[0]) + angleOf(ctx, thigh_[1]));
    arm0_ = 0.5 * (angleOf(ctx, upperArm_[0]) + angleOf(ctx, upperArm_[1]));
    elbow0_ = 0.5 * (Biped::q(ctx, b_.elbow[0]) + Biped::q(ctx, b_.elbow[1]));
    waist0_ = Biped::q(ctx, b_.waist);
    hip0_ = 0.5 * (Biped::q(ctx, b_.leg[0].hip) + Biped::q(ctx, b_.leg[1].hip));
    knee0_ = 0.5 * (Biped::q(ctx, b_.leg[0].knee) + Biped::q(ctx, b_.leg[1].knee));
  }

  Biped b_;
  int thorax_ = -1, thigh_[2] = {-1, -1}, shank_[2] = {-1, -1}, upperArm_[2] = {-1, -1}, forearm_[2] = {-1, -1};
  double handsTime_ = 0.5, kneesHip_ = -1.9, kneesThigh_ = -0.4, backPitch_ = -0.6, dropKnee_ = 1.8, kneesTime_ = 1.0, backTime_ = 1.2, riseTime_ = 1.0;
  double kneelPitch_ = 0.12, kneelKnee_ = 2.7, kneelAnkle_ = 0.4, torsoK_ = 600, torsoD_ = 80, trace_ = 0.0, nextTrace_ = 0.0;
  double hip0_ = 0.0, knee0_ = 0.0, pitch0_ = 0.0, thigh0_ = 0.0, arm0_ = 0.0, elbow0_ = 0.0, waist0_ = 0.0;
  Phase phase_ = kHands;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-prone-to-kneel", "0.1.0",
                STUNTMAN_TYPE(Actuator, "prone_to_kneel", ProneToKneel, kParams, "rise from lying face down to kneeling (Faloutsos et al. 2001, §4.2.6)"))
