// The `balance` controller (§4.2.1 of The Virtual Stuntman): quiet upright stance by the ankle
// strategy, "based on an inverted pendulum model that uses the ankles to regulate the body sway",
// with "an ankle angle of 0.06 radians as the equilibrium position", plus Perlin-noise gaze on
// the neck (Perlin 1985) "that makes the character look around in its environment".
//
// Model (one inverted pendulum on the ankles, sagittal plane): the mass above the ankles m, its
// centre of mass c_a at height h above the mean ankle point a, horizontal offset d = (c_a − a)·f
// along the heading f, lean θ = d / h. Gravity tips the pendulum with m g d; the ankles answer
//     τ_body = −( m g d + K (θ − θ_eq) + D θ̇ ),        θ̇ = ḋ / h,
//     K = (stiffness − 1) m g h,   D = 2 ζ √(K J),   J = m h²,
// so that J θ̈ ≈ −K (θ − θ_eq) − D θ̇: a damped spring to the equilibrium lean θ_eq. In the PD form
// of biomechanics-and-control.md §4c this is a total ankle stiffness of `stiffness` × m g h
// (1.2–1.6 m g h for human quiet stance, PMC5664365; JNER s12984-017-0299-x). τ_body is shared
// equally by the ankles as direct joint torques, with the sign of each ankle axis against the
// forward-lean axis (up × heading). "For larger accelerations of the center of mass, the
// controller actively actuates the ankle joint to reduce the acceleration": above
// `active_threshold` m/s² of sagittal COM acceleration the feedback gains are × `active_gain`
// (phase "active"; otherwise "stiff"). Two guards keep the feet flat: the reference lean starts
// at the lean the controller took over with and relaxes to θ_eq with time constant `settle_time`
// (no jerk on activation), and τ_body is clamped so that the centre of pressure −τ / N stays
// within `cop_margin` of the heel and toe reach (N the vertical ground force on the feet).
// The hip strategy (§4.2.1: "bending at the waist" for larger disturbances; Horak & Nashner 1986):
// when the capture point ξ = d + ḋ √(h/g) (the sagittal COM offset from the ankles and its rate)
// passes within `hip_margin` of the heel or toe reach, where the ankles saturate, the waist bends
// toward the side the COM is leaving from, `hip_gain` rad per m of excess (at most `hip_limit`):
// ξ behind the heels bends the trunk forward, carrying the COM back over the feet. Off when
// hip_gain is 0 (the robot's default); the skeleton's file sets it.
// Every other DOF holds its rest angle with the model's
// gains (× body_stiffness, arms × arm_stiffness); the neck follows
//     q_neck = rest + gaze_amplitude · fractal(t · gaze_frequency)
// from a Perlin generator seeded by the world seed (deterministic runs).
//
// Frames and units: world frame, y up, SI; angles in rad, torques in N*m.
#include "stuntman/controller.hpp"
#include "stuntman/param_table.hpp"
#include "stuntman/perlin.hpp"
#include "stuntman/plugin.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace stuntman;

struct Settings {
  double equilibrium, stiffness, dampingRatio, activeThreshold, activeGain, activeHold, settleTime, copMargin,
      ankleDamping, bodyStiffness, armStiffness, gazeAmplitude, gazeFrequency, hipGain, hipMargin, hipLimit;
  std::vector<std::string> ankleNames, armNames, neckNames;
  std::string hipJoint;
};

constexpr auto kParams = makeParamTable<Settings>({
    {"equilibrium", &Settings::equilibrium, "0.06", "rad", -0.5, 0.5, "ankle equilibrium lean θ_eq (§4.2.1: 0.06)"},
    {"stiffness", &Settings::stiffness, "1.4", "", 1.0, 10.0,
     "total ankle stiffness / (m g h); must exceed 1 (human quiet stance 1.2–1.6)"},
    {"damping_ratio", &Settings::dampingRatio, "0.7", "", 0.0, 10.0, "ζ of the lean about the equilibrium"},
    {"active_threshold", &Settings::activeThreshold, "0.3", "m/s^2", 0.0, 1e3,
     "sagittal COM acceleration above which the ankles act harder (phase active)"},
    {"active_gain", &Settings::activeGain, "1.5", "", 1.0, 10.0, "× the feedback gains while active"},
    {"active_hold", &Settings::activeHold, "0.3", "s", 0.0, 10.0, "least time in the active phase"},
    {"settle_time", &Settings::settleTime, "0.5", "s", 0.0, 100.0,
     "time constant of the lean reference, from the lean at start to the equilibrium"},
    {"cop_margin", &Settings::copMargin, "0.8", "", 0.0, 1.0,
     "the ankle torque keeps the centre of pressure within this fraction of the heel and toe reach"},
    {"ankles", &Settings::ankleNames, "[ankle]", "the ankle DOFs, joints or role (flexion first)"},
    {"ankle_damping", &Settings::ankleDamping, "0.2", "", 0.0, 10.0,
     "× the model's kd as a servo damper on the ankles at every stage (no stiffness)"},
    {"body_stiffness", &Settings::bodyStiffness, "1.0", "", 0.0, 10.0, "× the model's gains on every other DOF"},
    {"arms", &Settings::armNames, "[shoulder_l, shoulder_r, elbow_l, elbow_r, wrist_l, wrist_r]",
     "the arm joints (those the model lacks are skipped)"},
    {"arm_stiffness", &Settings::armStiffness, "0.5", "", 0.0, 10.0, "× the model's gains on the arms"},
    {"neck", &Settings::neckNames, "[neck]", "the DOFs, joints or role the gaze moves (empty: no gaze)"},
    {"gaze_amplitude", &Settings::gazeAmplitude, "0.15", "rad", 0.0, 1.0,
     "largest gaze excursion (biomechanics-and-control.md §4f: pitch ±0.15)"},
    {"gaze_frequency", &Settings::gazeFrequency, "0.3", "Hz", 0.0, 10.0, "gaze noise frequency (§4f: 0.2–0.5 Hz)"},
    {"hip_gain", &Settings::hipGain, "0", "rad/m", 0.0, 100.0,
     "hip strategy: waist bend per m of capture point beyond the heel or toe margin (0: off)"},
    {"hip_margin", &Settings::hipMargin, "0.02", "m", -0.5, 0.5,
     "hip strategy: starts this far inside the heel and toe"},
    {"hip_limit", &Settings::hipLimit, "0.6", "rad", 0.0, 1.5, "hip strategy: largest waist bend"},
    {"hip_joint", &Settings::hipJoint, "waist", "hip strategy: the joint whose first DOF bends the trunk"},
});

constexpr double kG = 9.81;

class BalanceController : public Controller {
 public:
  void configure(const Params& p) override {
    s_ = kParams.read(p);
    declarePhases({"stiff", "active"});
    leanValue_ = declareValue("balance.lean");
    ankleTorqueValue_ = declareValue("balance.ankle_torque");
    hipBendValue_ = declareValue("balance.hip_bend");
  }

  void setup(const ControlContext& ctx, const ControlOutput& channels) override {
    const ModelDescription& m = ctx.model;
    auto select = [&](const std::string& n, const char* param) {
      try {
        return channels.select(n, &ctx.sensorConfig);
      } catch (const Error& e) {
        throw SceneError(params().where(param), e.message());
      }
    };
    // The ankles: their flexion channel, the foot body each moves and the axis sign.
    ankles_.clear();
    for (const std::string& n : s_.ankleNames) {
      for (int c : select(n, "ankles")) {
        // Only a joint's first DOF (flexion) balances; a 2-DOF ankle's second is held.
        const std::string& dof = channels[static_cast<size_t>(c)].name;
        const int joint = jointOfDof(m, dof);
        if (joint < 0 || m.joints[static_cast<size_t>(joint)].dofs.front().name != dof) continue;
        ankles_.push_back(Ankle{c, joint, m.bodyIndex(m.joints[static_cast<size_t>(joint)].child)});
      }
    }
    if (ankles_.empty()) throw SceneError(params().where("ankles"), "balance needs at least one ankle DOF");
    footMass_ = 0.0;
    for (const Ankle& a : ankles_) footMass_ += m.bodies[static_cast<size_t>(a.foot)].mass;
    massAbove_ = m.totalMass() - footMass_;
    // Arms and neck.
    role_.assign(channels.size(), Role::Body);
    for (const Ankle& a : ankles_) role_[static_cast<size_t>(a.channel)] = Role::Ankle;
    for (const std::string& n : s_.armNames) {
      try {
        for (int c : channels.select(n, &ctx.sensorConfig))
          if (role_[static_cast<size_t>(c)] == Role::Body) role_[static_cast<size_t>(c)] = Role::Arm;
      } catch (const Error&) {
        // This model has no such arm joint.
      }
    }
    for (const std::string& n : s_.neckNames)
      for (int c : select(n, "neck"))
        if (role_[static_cast<size_t>(c)] != Role::Ankle) role_[static_cast<size_t>(c)] = Role::Neck;
    // The hip strategy's DOF: the first DOF of `hip_joint`.
    bend_ = -1;
    if (s_.hipGain > 0) {
      const int j = m.jointIndex(s_.hipJoint);
      if (j < 0 || m.joints[static_cast<size_t>(j)].dofs.empty())
        throw SceneError(params().where("hip_joint"),
                         "the model '" + m.name + "' has no joint '" + s_.hipJoint + "' with a DOF");
      bend_ = channels.find(m.joints[static_cast<size_t>(j)].dofs.front().name);
    }
    // One gaze stream per neck DOF, from the world seed.
    gaze_.clear();
    for (size_t i = 0; i < channels.size(); ++i)
      if (role_[i] == Role::Neck) gaze_.push_back(Gaze{static_cast<int>(i), PerlinNoise(ctx.seed + 7919 * i)});
  }

  void start(const ControlContext& ctx, ControlOutput& out) override {
    for (size_t i = 0; i < out.size(); ++i) {
      switch (role_[i]) {
        case Role::Ankle:
          out.setTarget(i, out.defaults(i).target);
          out.setGains(i, 0.0, s_.ankleDamping * out.defaults(i).kd);
          break;
        case Role::Arm:
          out.setTarget(i, out.defaults(i).target), out.scaleGains(i, s_.armStiffness);
          break;
        case Role::Neck:
        case Role::Body:
          out.setTarget(i, out.defaults(i).target), out.scaleGains(i, s_.bodyStiffness);
          break;
      }
    }
    activeSince_ = -1e9;
    pendulum(ctx);
    startLean_ = lean_;
    startTime_ = ctx.time;
    previousTime_ = -1e9;
    sagittalAcceleration_ = 0.0;
    setPhase("stiff", ctx.time);
  }

  void updateValues(const ControlContext& ctx) override {
    pendulum(ctx);
    setValue(leanValue_, lean_);
  }

  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override {
    pendulum(ctx);
    // Stiff for small disturbances, active for large COM accelerations (§4.2.1). The sagittal
    // acceleration is differentiated here from ċ between control steps and low-passed (20 ms), so
    // that it does not depend on whether the simulator fills System::comAccelerations.
    const double v = ctx.sensors.comVelocity.dot(ctx.sensors.heading);
    const double dt = ctx.time - previousTime_;
    if (dt > 0 && dt < 1.0) {
      const double a = (v - previousVelocity_) / dt;
      sagittalAcceleration_ += (a - sagittalAcceleration_) * std::min(1.0, dt / 0.02);
    }
    previousVelocity_ = v;
    previousTime_ = ctx.time;
    if (std::abs(sagittalAcceleration_) > s_.activeThreshold) activeSince_ = ctx.time;
    const bool active = ctx.time - activeSince_ < s_.activeHold;
    setPhase(active ? "active" : "stiff", ctx.time);

    // The inverted pendulum's ankle torque (header comment).
    const double mgh = massAbove_ * kG * height_;
    const double gain = active ? s_.activeGain : 1.0;
    const double K = gain * (s_.stiffness - 1.0) * mgh;
    const double D = gain * 2.0 * s_.dampingRatio * std::sqrt(K * massAbove_ * height_ * height_);
    // The reference lean moves from where the controller took over to the equilibrium, so that
    // taking over never jerks the ankles.
    const double blend = s_.settleTime > 0 ? std::exp(-(ctx.time - startTime_) / s_.settleTime) : 0.0;
    const double reference = s_.equilibrium + (startLean_ - s_.equilibrium) * blend;
    double bodyTorque = -(massAbove_ * kG * offset_ + K * (lean_ - reference) + D * leanRate_);
    // The feet must stay flat: the centre of pressure x_p = −τ / N stays between heel and toe
    // (N the vertical ground force on the feet), or the foot would tip about its edge.
    const double N = std::max(0.0, ctx.sensors.ground[static_cast<int>(BodyGroup::Feet)].force.y());
    bodyTorque = std::clamp(bodyTorque, -s_.copMargin * toeReach_ * N, -s_.copMargin * heelReach_ * N);
    double total = 0.0;
    for (const Ankle& a : ankles_) {
      const double tau = a.sign * bodyTorque / static_cast<double>(ankles_.size());
      out.addTorque(static_cast<size_t>(a.channel), tau);
      total += tau;
    }
    setValue(ankleTorqueValue_, total);

    // The hip strategy: bend the waist when the capture point nears the heel or toe (header).
    if (bend_ >= 0) {
      const double xi = offset_ + ctx.sensors.comSagittalVelocity * std::sqrt(height_ / kG);
      const double behind = std::max(0.0, heelReach_ + s_.hipMargin - xi),
                   ahead = std::max(0.0, xi - (toeReach_ - s_.hipMargin));
      const double bend = std::clamp(s_.hipGain * (behind - ahead), -s_.hipLimit, s_.hipLimit);
      out.setTarget(static_cast<size_t>(bend_), out.defaults(static_cast<size_t>(bend_)).target + bend);
      setValue(hipBendValue_, bend);
    }

    // Gaze: Perlin noise on the neck about its rest angle.
    for (const Gaze& g : gaze_)
      out.setTarget(static_cast<size_t>(g.channel),
                    out.defaults(static_cast<size_t>(g.channel)).target +
                        s_.gazeAmplitude * g.noise.fractal(ctx.time * s_.gazeFrequency, 2));
    return ControlStatus::Nominal;
  }

 private:
  enum class Role { Body, Ankle, Arm, Neck };
  struct Ankle {
    int channel = -1, joint = -1, foot = -1;
    double sign = 1.0;
  };
  struct Gaze {
    int channel = -1;
    PerlinNoise noise;
  };

  static int jointOfDof(const ModelDescription& m, const std::string& dof) {
    for (size_t j = 0; j < m.joints.size(); ++j)
      for (const auto& d : m.joints[j].dofs)
        if (d.name == dof) return static_cast<int>(j);
    return -1;
  }

  // The pendulum's state from the sensors and the committed bodies: offset d, height h, lean θ, θ̇,
  // and each ankle's sign (its axis against the forward-lean axis up × heading).
  void pendulum(const ControlContext& ctx) {
    const Sensors& s = ctx.sensors;
    const ModelDescription& m = ctx.model;
    const std::vector<BodyState>& bodies = ctx.system.bodies;
    if (bodies.size() != m.bodies.size()) return;
    const double M = m.totalMass();
    Vec3 footMoment = Vec3::Zero(), ankle = Vec3::Zero();
    const Vec3 forwardLeanAxis = Vec3::UnitY().cross(s.heading);
    for (Ankle& a : ankles_) {
      const BodyState& foot = bodies[static_cast<size_t>(a.foot)];
      footMoment +=
          m.bodies[static_cast<size_t>(a.foot)].mass * foot.toWorld(m.bodies[static_cast<size_t>(a.foot)].com);
      ankle += foot.p;  // a body frame sits at its joint: the ankle
      // The joint axis in the world, through the shank (the joint's parent) frame.
      const JointDescription& j = m.joints[static_cast<size_t>(a.joint)];
      const int shank = m.bodyIndex(j.parent);
      const Vec3 axis = bodies[static_cast<size_t>(shank)].R * (j.parentRotation * j.axes[0]);
      // The shank feels −τ about the axis: a forward body torque needs τ of this sign.
      const double along = -axis.dot(forwardLeanAxis);
      a.sign = std::abs(along) > 0.3 ? (along > 0 ? 1.0 : -1.0) : 0.0;
    }
    ankle /= static_cast<double>(ankles_.size());
    // Heel and toe reach of the feet along the heading, from the ankles (heel < 0 < toe).
    heelReach_ = 0.0, toeReach_ = 0.0;
    for (const Ankle& a : ankles_) {
      const BodyState& foot = bodies[static_cast<size_t>(a.foot)];
      double heel = 0.0, toe = 0.0;
      for (const ContactPointDescription& cp : m.bodies[static_cast<size_t>(a.foot)].contactPoints) {
        const double reach = (foot.R * cp.position).dot(s.heading);
        heel = std::min(heel, reach);
        toe = std::max(toe, reach);
      }
      heelReach_ += heel / static_cast<double>(ankles_.size());
      toeReach_ += toe / static_cast<double>(ankles_.size());
    }
    const Vec3 cAbove = (M * s.com - footMoment) / massAbove_;
    height_ = std::max(0.1, cAbove.y() - ankle.y());
    offset_ = (cAbove - ankle).dot(s.heading);
    lean_ = offset_ / height_;
    // The feet are still while balancing: the upper body moves M / m_above as fast as the COM.
    leanRate_ = (M / massAbove_) * s.comVelocity.dot(s.heading) / height_;
  }

  // Parameters.
  Settings s_{};
  int leanValue_ = -1, ankleTorqueValue_ = -1, hipBendValue_ = -1, bend_ = -1;

  // Set up.
  std::vector<Ankle> ankles_;
  std::vector<Role> role_;
  std::vector<Gaze> gaze_;
  double footMass_ = 0.0, massAbove_ = 1.0;

  // State.
  double height_ = 1.0, offset_ = 0.0, lean_ = 0.0, leanRate_ = 0.0, activeSince_ = -1e9;
  double heelReach_ = 0.0, toeReach_ = 0.0, startLean_ = 0.0, startTime_ = 0.0;
  double previousVelocity_ = 0.0, previousTime_ = -1e9, sagittalAcceleration_ = 0.0;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-controller-balance", "0.1.0",
                STUNTMAN_TYPE(Actuator, "balance", BalanceController, kParams.decls,
                              "quiet stance by the ankle strategy with Perlin gaze (Faloutsos et al. 2001, §4.2.1)"))
