// The skeleton's `skeleton_prone_to_crouch` controller (§4.2.6 of The Virtual Stuntman, Faloutsos
// et al. 2001: the three-dimensional model rises from lying face down, "not on its arms", to "a
// crouching position"; Fig. 1, frames 5–9). A pose controller: its states, their joint targets and
// their time and sensor transitions are data (assets/controllers/skeleton/prone_to_crouch.yaml,
// which also gives the route: push-up, all fours, a downward dog on flat feet, the sink back over
// the feet); this file adds the limbs' feedback, each named per state by a parameter list
// (pose_states.hpp):
//   hands   in `hand_states` each wrist is held by arm IK (limb_ik.hpp) at an anchor on the
//           ground, fixed when the first such state is entered: `hand_ahead` m ahead of its
//           shoulder along the get-up direction f, `hand_width` m out from the midline,
//           `hand_height` m up, `hand_lifts` m above it. The IK is solved from the thorax moved
//           up or down so that the shoulders' mean height is `shoulder_heights` (< 0: the thorax
//           as it is) — a shoulder lower than its goal gives a straighter arm than it has, and the
//           servos push the chest up — and sideways by −k e, e the shoulders' lateral offset from
//           the hands' midpoint, k = `shoulder_centre` (from the thorax as it is, nothing would
//           hold the trunk's lateral drift), and turned about its long axis a by
//           −k_l z_y / (a × z)_y, z its lateral axis, k_l = `shoulder_level`: the arm of the low
//           shoulder is solved for a higher one and extends (without it a push-up at high friction
//           from a crooked start rolls the body onto its side). A stepping hand (`hand_modes` swing_l / swing_r)
//           goes `hand_backs` m straight back from its anchor on a min-jerk path arched
//           `step_height` m up over `step_time` s, and is anchored there after.
//   legs    in `crouch_states` the feet are planted where they are at the first such state and
//           the legs are driven by leg IK toward a goal pelvis reached from the pelvis's pose at
//           each state's entry along a min-jerk blend of `plant_time` s:
//               p* = a + k_c e f − `hip_backs` f + `hip_heights` ŷ,
//               e  = (a + d f − c − T ċ)·f,
//           a the planted ankles' midpoint, c the COM, d = `com_offset`, T = `com_lead` (T = √(h/g)
//           makes c + T ċ the capture point), k_c = `com_gain`: a COM ahead of its target carries
//           the pelvis back over the heels; the pelvis pitched `hip_pitches` rad forward. Each
//           foot turns about its toe edge, from its pose at the state's entry, as far toward flat
//           as an IK ankle flexion of `toe_ankle` allows (a heel that has lifted comes down as the
//           shank gets steep).
//   frame   f is the head's direction on the ground at the start; on entering a state of
//           `reframe_states` it is taken again across the pelvis's lateral axis (a push-up from a
//           crooked start turns the body, and the feet are then staggered along the old f).
//   blend   a state's joint targets and gains blend in from the previous step's over
//           `blend_time` s, and no target moves faster than `target_rate`.
// Frames: the heading frame of heading_frame.hpp built on f, y up; m, rad; DOF signs of
// docs/model_format.md. Joint torques only: every law above is a PD target for the supervisor's
// servos.
// Values for the transitions: p2c.com_over_feet (signed distance, m, of the COM's ground point
// into the feet's base of support as their soles lie now: > 0 inside), p2c.shoulder_height and
// p2c.hip_height (m above the ground), p2c.swing_done (1 once the state's hand step has ended),
// p2c.foot_tilt (rad: the larger of the soles' tilts from flat).
#include "stuntman/biped/heading_frame.hpp"
#include "stuntman/biped/joint_angles.hpp"
#include "stuntman/biped/limb_ik.hpp"
#include "stuntman/biped/min_jerk.hpp"
#include "stuntman/biped/pose_states.hpp"
#include "stuntman/param_table.hpp"
#include "stuntman/plugin.hpp"
#include "stuntman/pose_controller.hpp"
#include "stuntman/trace.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace stuntman;
using namespace stuntman::biped;

struct Settings {
  std::vector<std::string> handNames, handModeNames, crouchNames, reframeNames;
  std::vector<double> shoulderHeights, handLifts, handBacks, hipHeights, hipBacks, hipPitches;
  double handAhead, handWidth, handHeight, shoulderCentre, shoulderLevel, stepHeight, stepTime, plantTime, comGain, comOffset, comLead,
      toeAnkle, blendTime, targetRate, trace;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"hand_states", &Settings::handNames, "[]", "states in which the hands are planted (arm IK to their anchors)"},
    {"hand_modes", &Settings::handModeNames, "[]",
     "per state of hand_states: hold (both hands stay), swing_l or swing_r (that hand steps; empty: all hold)"},
    {"hand_lifts", &Settings::handLifts, "[]", "m",
     "per state of hand_states, the wrists' goal height above their anchors (> 0: the hands are carried in the air)"},
    {"hand_backs", &Settings::handBacks, "[]", "m",
     "per state of hand_states, how far a stepping hand lands straight behind its anchor (empty: 0)"},
    {"shoulder_heights", &Settings::shoulderHeights, "[]", "m",
     "per state of hand_states, the shoulders' goal height (< 0: the thorax as it is)"},
    {"hand_ahead", &Settings::handAhead, "0", "m", -1.0, 1.0, "hand anchor ahead of its shoulder"},
    {"hand_width", &Settings::handWidth, "0.25", "m", 0.0, 1.0, "hand anchor out from the midline"},
    {"hand_height", &Settings::handHeight, "0.03", "m", 0.0, 0.5, "wrist anchor above the ground"},
    {"shoulder_centre", &Settings::shoulderCentre, "0", "", 0.0, 2.0,
     "hand states: the arms' thorax goal moves sideways by this × the shoulders' lateral offset from the hands' midpoint, back toward it"},
    {"shoulder_level", &Settings::shoulderLevel, "0", "", 0.0, 2.0,
     "hand states: the arms' thorax goal is turned about its long axis by this × the turn that levels it across (the low shoulder's arm extends)"},
    {"step_height", &Settings::stepHeight, "0.1", "m", 0.0, 0.5, "height of a hand step's arch"},
    {"step_time", &Settings::stepTime, "0.8", "s", 0.05, 5.0, "duration of a hand step"},
    {"reframe_states", &Settings::reframeNames, "[]",
     "on entering these states the get-up direction is taken again, across the pelvis's lateral axis"},
    {"crouch_states", &Settings::crouchNames, "[]", "states in which the legs are driven by leg IK (the crouch law)"},
    {"hip_heights", &Settings::hipHeights, "[]", "m", "per state of crouch_states, the goal pelvis height"},
    {"hip_backs", &Settings::hipBacks, "[]", "m",
     "per state of crouch_states, the goal pelvis behind the COM-moved ankles' midpoint"},
    {"hip_pitches", &Settings::hipPitches, "[]", "rad", "per state of crouch_states, the goal pelvis's forward pitch"},
    {"plant_time", &Settings::plantTime, "1.0", "s", 0.05, 10.0, "blend to a crouch state's goal pelvis"},
    {"com_gain", &Settings::comGain, "1", "", 0.0, 20.0,
     "the goal pelvis moves forward by this × the COM's distance behind its target"},
    {"com_offset", &Settings::comOffset, "0.05", "m", -0.3, 0.3, "the COM's target ahead of the ankles' midpoint"},
    {"com_lead", &Settings::comLead, "0", "s", 0.0, 2.0,
     "the COM's error is taken at the COM led by this × its velocity (√(h/g): the capture point)"},
    {"toe_ankle", &Settings::toeAnkle, "0.25", "rad", -0.8, 0.4,
     "the IK ankle flexion at which a foot turning about its toe edge toward flat is held"},
    {"blend_time", &Settings::blendTime, "0.3", "s", 0.0, 5.0, "blend of each state's targets and gains"},
    {"target_rate", &Settings::targetRate, "6", "rad/s", 0.1, 100.0, "fastest change of any joint target"},
    {"trace", &Settings::trace, "0", "s", 0.0, 10.0, "log the limbs' goals and heights every this many s (0: off)"},
});

constexpr double kPi = 3.14159265358979323846;

class ProneToCrouch : public PoseController {
 public:
  ProneToCrouch() {
    overFeetValue_ = declareValue("p2c.com_over_feet");
    shoulderValue_ = declareValue("p2c.shoulder_height");
    hipValue_ = declareValue("p2c.hip_height");
    swingValue_ = declareValue("p2c.swing_done");
    tiltValue_ = declareValue("p2c.foot_tilt");
  }

  void configure(const Params& p) override { s_ = kParams.read(p); }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    PoseController::setup(ctx, channels);
    body_ = BodyModel::fromModel(ctx.model, channels);
    for (const ArmModel& arm : body_.arm)
      if (!arm.ok()) throw Error("skeleton_prone_to_crouch: the model '" + ctx.model.name + "' has no arms");
    for (const LegModel& leg : body_.leg) checkLegIk(ctx.model, leg);
    const std::string& file = spec().file;
    const std::string who = "skeleton_prone_to_crouch";
    handStates_ = stateIds(machine(), s_.handNames, who, file);
    const size_t nh = handStates_.size();
    if (s_.shoulderHeights.size() != nh || s_.handLifts.size() != nh || (!s_.handBacks.empty() && s_.handBacks.size() != nh) ||
        (!s_.handModeNames.empty() && s_.handModeNames.size() != nh))
      throw Error(who + ": shoulder_heights, hand_lifts, hand_modes and hand_backs need one value per state of hand_states in " +
                  file);
    handModes_.assign(nh, -1);
    for (size_t i = 0; i < s_.handModeNames.size(); ++i) {
      const std::string& m = s_.handModeNames[i];
      if (m == "swing_l") handModes_[i] = 0;
      else if (m == "swing_r") handModes_[i] = 1;
      else if (m != "hold") throw Error(who + ": hand_modes: '" + m + "' is not hold, swing_l or swing_r, in " + file);
    }
    crouchStates_ = stateIds(machine(), s_.crouchNames, who, file);
    reframeStates_ = stateIds(machine(), s_.reframeNames, who, file);
    const size_t nc = crouchStates_.size();
    if (s_.hipHeights.size() != nc || s_.hipBacks.size() != nc || s_.hipPitches.size() != nc)
      throw Error(who + ": hip_heights, hip_backs and hip_pitches need one value per state of crouch_states in " + file);
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    out.resetToDefaults();
    // The get-up frame: the head's direction on the ground, at the pelvis.
    const auto& bodies = ctx.system.bodies;
    const BodyState& trunk = bodies[static_cast<size_t>(body_.arm[0].trunk)];
    const BodyState& pelvis = bodies[static_cast<size_t>(body_.pelvis)];
    frame_ = HeadingFrame::facing(trunk.R * Vec3::UnitY(), Vec3(pelvis.p.x(), 0.0, pelvis.p.z()));
    handsAnchored_ = false;
    footPlanted_ = {false, false};
    lastState_ = -1;
    applied_.clear();
    trace_.start(s_.trace);
    PoseController::start(ctx, out);
  }

  void updateValues(const ControlContext& ctx) override {
    const auto& bodies = ctx.system.bodies;
    const HeadingFrame here = HeadingFrame::facing(frame_.forward, Vec3::Zero());
    feetSupport(body_, bodies, {true, true}, here, feet_);
    overFeet_ = feet_.signedDistance(here.ground(ctx.sensors.com));
    setValue(overFeetValue_, overFeet_);
    setValue(shoulderValue_, shoulderMid(bodies).y());
    setValue(hipValue_, bodies[static_cast<size_t>(body_.pelvis)].p.y());
    setValue(swingValue_, swingDone_ ? 1.0 : 0.0);
    double tilt = 0.0;
    for (const LegModel& l : body_.leg)
      tilt = std::max(tilt, std::acos(std::clamp((bodies[static_cast<size_t>(l.foot)].R * Vec3::UnitY()).y(), -1.0, 1.0)));
    footTilt_ = tilt;
    setValue(tiltValue_, tilt);
  }

 protected:
  void adjust(const ControlContext& ctx, int state, ControlOutput& out) override {
    const auto& bodies = ctx.system.bodies;
    const bool entered = state != lastState_;
    lastState_ = state;
    const double t = ctx.time - machine().enteredAt();
    // A new get-up direction: perpendicular to the pelvis's lateral axis, on the side of the old.
    if (entered && hasState(reframeStates_, state)) {
      Vec3 f = bodies[static_cast<size_t>(body_.pelvis)].R.col(2).cross(Vec3::UnitY());
      if (f.dot(frame_.forward) < 0.0) f = -f;
      if (f.norm() > 1e-6) frame_ = HeadingFrame::facing(f, frame_.origin);
    }
    // Blend: the state's targets and gains from the previous step's commands.
    if (entered) {
      goal_.assign(out.size(), DofCommand{});
      for (size_t c = 0; c < out.size(); ++c) goal_[c] = out[c];
      if (applied_.size() != out.size()) applied_ = goal_;
      from_ = applied_;
      swingDone_ = false;
    }
    if (s_.blendTime > 0.0 && t < s_.blendTime) {
      const double u = smooth(t / s_.blendTime);
      for (size_t c = 0; c < out.size(); ++c) {
        if (!goal_[c].servo || !from_[c].servo) continue;
        out.set(c, from_[c].target + (goal_[c].target - from_[c].target) * u,
                from_[c].kp + (goal_[c].kp - from_[c].kp) * u, from_[c].kd + (goal_[c].kd - from_[c].kd) * u);
      }
    }
    const int crouch = stateIndex(crouchStates_, state);
    if (entered) {
      pelvis0_ = bodies[static_cast<size_t>(body_.pelvis)];
      for (int side = 0; side < kSides; ++side) {
        const size_t sd = static_cast<size_t>(side);
        const BodyState& f = bodies[static_cast<size_t>(body_.leg[sd].foot)];
        toe0_[sd] = f.toWorld(toeLocal(side));
        toe0_[sd].y() = 0.0;
        footR0_[sd] = f.R;
        toeTurn_[sd] = 0.0;
      }
    }
    if (crouch >= 0) crouchGoal(ctx, static_cast<size_t>(crouch), t);
    if (const int hand = stateIndex(handStates_, state); hand >= 0) hands(ctx, static_cast<size_t>(hand), entered, t, out);
    if (crouch >= 0) legs(ctx, out);
    // No target moves faster than `target_rate` (an IK solution that flips its elbow or hits a
    // range stop must not jerk the light limbs).
    if (applied_.size() == out.size() && !entered) {
      const double most = s_.targetRate * ctx.controlStep;
      for (size_t c = 0; c < out.size(); ++c)
        if (out[c].servo && applied_[c].servo)
          out.setTarget(c, std::clamp(out[c].target, applied_[c].target - most, applied_[c].target + most));
    }
    applied_.resize(out.size());
    for (size_t c = 0; c < out.size(); ++c) applied_[c] = out[c];
    trace_(ctx.world, name(), ctx.time,
           "%s: shoulders %.3f m, pelvis %.3f m (back %.3f side %+.3f pitch %.2f), COM back %.3f, ankles back %.3f, up %.3f, "
           "COM over feet %+.3f m, speed %.3f m/s, hands %d feet %d knees %d hip %d, tilt %.2f, facing %+.2f",
           machine().currentName().c_str(), shoulderMid(bodies).y(), bodies[static_cast<size_t>(body_.pelvis)].p.y(),
           (handMid() - bodies[static_cast<size_t>(body_.pelvis)].p).dot(frame_.forward),
           (bodies[static_cast<size_t>(body_.pelvis)].p - handMid()).dot(frame_.lateral), pelvisPitch(bodies),
           (handMid() - ctx.sensors.com).dot(frame_.forward), (handMid() - 0.5 * (ankle(bodies, 0) + ankle(bodies, 1))).dot(frame_.forward),
           ctx.sensors.up.y(), overFeet_, ctx.sensors.comSpeed, ctx.sensors.contact(BodyGroup::Hands).active ? 1 : 0,
           ctx.sensors.contact(BodyGroup::Feet).active ? 1 : 0, ctx.sensors.contact(BodyGroup::Knees).active ? 1 : 0,
           ctx.sensors.contact(BodyGroup::Hip).active ? 1 : 0, footTilt_, ctx.sensors.facing.y());
  }

 private:
  // The crouch law's goal pelvis (header comment), blended from the pelvis at the state's entry.
  void crouchGoal(const ControlContext& ctx, size_t k, double t) {
    const auto& bodies = ctx.system.bodies;
    for (int side = 0; side < kSides; ++side)
      if (!footPlanted_[static_cast<size_t>(side)])
        plant(side, ankle(bodies, side), bodies[static_cast<size_t>(body_.leg[static_cast<size_t>(side)].foot)].R);
    Vec3 mid = 0.5 * (foot_[0] + foot_[1]);
    const double e =
        (mid + s_.comOffset * frame_.forward - ctx.sensors.com - s_.comLead * ctx.sensors.comVelocity).dot(frame_.forward);
    mid += s_.comGain * e * frame_.forward;
    const Vec3 goal = Vec3(mid.x(), s_.hipHeights[k], mid.z()) - s_.hipBacks[k] * frame_.forward;
    const double u = smooth(t / s_.plantTime);
    goalPelvis_.p = pelvis0_.p + (goal - pelvis0_.p) * u;
    goalPelvis_.R = slerp(pelvis0_.R, axisRotation(frame_.lateral, -s_.hipPitches[k]) * frame_.rotation(), u);
  }

  // Planted hands (arm IK from the thorax moved to its goal) and a stepping one.
  void hands(const ControlContext& ctx, size_t hand, bool entered, double t, ControlOutput& out) {
    const auto& bodies = ctx.system.bodies;
    if (!handsAnchored_) anchorHands(bodies);
    BodyState trunk = bodies[static_cast<size_t>(body_.arm[0].trunk)];
    const double goalHeight = s_.shoulderHeights[hand];
    const Vec3 shoulders = shoulderMid(bodies);
    if (goalHeight >= 0.0) trunk.p.y() += goalHeight - shoulders.y();
    trunk.p -= s_.shoulderCentre * (shoulders - handMid()).dot(frame_.lateral) * frame_.lateral;
    // Level across: δ = −z_y / (a × z)_y turns the thorax's lateral axis z about its long axis a
    // back to horizontal (first order).
    if (s_.shoulderLevel > 0.0) {
      const Vec3 a = trunk.R.col(1), z = trunk.R.col(2);
      const double den = a.cross(z).y();
      if (std::abs(den) > 0.3) trunk.R = axisRotation(a, -s_.shoulderLevel * z.y() / den) * trunk.R;
    }
    const int swing = handModes_[hand];
    if (entered && swing >= 0) {
      handFrom_ = hand_[static_cast<size_t>(swing)];
      handTo_ = handFrom_ - (s_.handBacks.empty() ? 0.0 : s_.handBacks[hand]) * frame_.forward;
    }
    for (int side = 0; side < kSides; ++side) {
      const size_t sd = static_cast<size_t>(side);
      if (side == swing) {
        const double u = smooth(t / s_.stepTime);
        if (t >= s_.stepTime) swingDone_ = true;
        hand_[sd] = swingDone_ ? handTo_ : handFrom_ + (handTo_ - handFrom_) * u + Vec3::UnitY() * (s_.stepHeight * std::sin(kPi * u));
      }
      // The elbows point back and out, as in a push-up.
      const Vec3 outward = (side == 0 ? -1.0 : 1.0) * frame_.lateral;
      const ArmModel& arm = body_.arm[sd];
      const ArmAngles a = solveArm(ctx.model, arm, trunk, hand_[sd] + s_.handLifts[hand] * Vec3::UnitY(),
                                   outward - frame_.forward + Vec3::UnitY());
      setArmTargets(out, arm, a);
    }
  }

  // The legs toward the goal pelvis, each foot planted and turning toward flat about its toe edge.
  void legs(const ControlContext& ctx, ControlOutput& out) {
    const Mat3 flat = frame_.rotation();
    for (int side = 0; side < kSides; ++side) {
      const size_t sd = static_cast<size_t>(side);
      const LegModel& l = body_.leg[sd];
      // The turn u (0 as at the state's entry, 1 flat) is moved until the IK's ankle flexion is
      // `toe_ankle`.
      const double span = std::max(1e-3, Eigen::AngleAxisd(footR0_[sd].transpose() * flat).angle());
      for (int it = 0; it < 4; ++it) {
        const Mat3 R = slerp(footR0_[sd], flat, toeTurn_[sd]);
        const LegAngles3 a = solveLeg(ctx.model, l, goalPelvis_, toe0_[sd] - R * toeLocal(side), R);
        toeTurn_[sd] = std::clamp(toeTurn_[sd] + (s_.toeAnkle - a.ankle[0]) / span, 0.0, 1.0);
      }
      const Mat3 R = slerp(footR0_[sd], flat, toeTurn_[sd]);
      plant(side, toe0_[sd] - R * toeLocal(side), R);
      setLegTargets(out, l, solveLeg(ctx.model, l, goalPelvis_, foot_[sd], footR_[sd]));
    }
  }

  Vec3 shoulderMid(const std::vector<BodyState>& bodies) const {
    Vec3 m = Vec3::Zero();
    for (const ArmModel& arm : body_.arm) m += bodies[static_cast<size_t>(arm.trunk)].toWorld(arm.shoulderOffset);
    return 0.5 * m;
  }
  Vec3 handMid() const { return 0.5 * (hand_[0] + hand_[1]); }
  double pelvisPitch(const std::vector<BodyState>& bodies) const {
    const Vec3 up = bodies[static_cast<size_t>(body_.pelvis)].R * Vec3::UnitY();
    return std::atan2(up.dot(frame_.forward), up.y());
  }
  Vec3 ankle(const std::vector<BodyState>& bodies, int side) const {
    return bodies[static_cast<size_t>(body_.leg[static_cast<size_t>(side)].foot)].p;
  }

  // Each wrist's anchor: ahead of its shoulder, out from the midline, just above the ground.
  void anchorHands(const std::vector<BodyState>& bodies) {
    const Vec3 mid = shoulderMid(bodies);
    for (int side = 0; side < kSides; ++side) {
      const ArmModel& arm = body_.arm[static_cast<size_t>(side)];
      const Vec3 sh = bodies[static_cast<size_t>(arm.trunk)].toWorld(arm.shoulderOffset);
      const double ahead = (sh - mid).dot(frame_.forward) + s_.handAhead;
      Vec3 a = Vec3(mid.x(), 0.0, mid.z()) + ahead * frame_.forward + (side == 0 ? -1.0 : 1.0) * s_.handWidth * frame_.lateral;
      a.y() = s_.handHeight;
      hand_[static_cast<size_t>(side)] = a;
    }
    handsAnchored_ = true;
  }

  // The middle of the foot's toe edge, in the foot frame.
  Vec3 toeLocal(int side) const {
    const Sole& sole = body_.leg[static_cast<size_t>(side)].sole;
    return {sole.toe, -sole.depth, 0.5 * (sole.left + sole.right)};
  }
  void plant(int side, const Vec3& at, const Mat3& R) {
    foot_[static_cast<size_t>(side)] = at;
    footR_[static_cast<size_t>(side)] = R;
    footPlanted_[static_cast<size_t>(side)] = true;
  }

  static Mat3 slerp(const Mat3& a, const Mat3& b, double u) {
    const Quat qa(a), qb(b);
    return qa.slerp(u, qb).toRotationMatrix();
  }

  Settings s_{};
  BodyModel body_;
  Trace trace_;
  int overFeetValue_ = -1, shoulderValue_ = -1, hipValue_ = -1, swingValue_ = -1, tiltValue_ = -1;
  std::vector<int> handStates_, handModes_, crouchStates_, reframeStates_;
  HeadingFrame frame_;
  SupportPolygon feet_;
  std::array<Vec3, 2> hand_{Vec3::Zero(), Vec3::Zero()}, foot_{Vec3::Zero(), Vec3::Zero()}, toe0_{Vec3::Zero(), Vec3::Zero()};
  std::array<Mat3, 2> footR0_{Mat3::Identity(), Mat3::Identity()}, footR_{Mat3::Identity(), Mat3::Identity()};
  std::array<double, 2> toeTurn_{0.0, 0.0};
  std::array<bool, 2> footPlanted_{false, false};
  Vec3 handFrom_ = Vec3::Zero(), handTo_ = Vec3::Zero();
  BodyState pelvis0_, goalPelvis_;
  bool handsAnchored_ = false, swingDone_ = false;
  double overFeet_ = 0.0, footTilt_ = 0.0;
  int lastState_ = -1;
  std::vector<DofCommand> goal_, from_, applied_;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-skeleton-prone-to-crouch", "0.1.0",
                STUNTMAN_TYPE(Actuator, "skeleton_prone_to_crouch", ProneToCrouch, kParams.decls,
                              "rises from lying face down, on all fours and a downward dog, to a crouch (Faloutsos et al. 2001, §4.2.6, 3D)"))
