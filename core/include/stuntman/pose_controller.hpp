// Pose controllers (§4 of The Virtual Stuntman, Fig. 5): finite-state machines of poses. Each
// state sets PD targets and gains for some DOFs; transitions leave a state after a time in it
// ("T"), when sensor conditions hold ("S"), or both, and may end the controller with success or
// failure. Continuous controllers (balance, crouch-to-stand) are written in code instead.
//
// In a controller's YAML file (next to priority, preconditions, ...):
//
//   poses:                                  # optional named poses, reused by states
//     crouch: {thigh: -1.2, knee: 2.0, waist: 0.4}
//   states:
//     - name: lower                         # the phase name in logs and `phase == lower`
//       pose: crouch                        # a named pose, or an inline {NAME: angle}
//       targets: {ankle: 0.3}               # more targets (override the pose's)
//       gain_scale: 0.8                     # the model's default gains × this for every DOF set
//       gains: {knee: 1.5}                  # × this for these DOFs (target kept if not set)
//       limp: [shoulder_l, shoulder_r]      # no PD torque on these
//       transitions:                        # checked in order every control step; first wins
//         - {after: 0.6, to: sit}           # T: 0.6 s in this state
//         - {when: [contact.hip], to: sit}  # S: every condition holds
//         - {after: 4, status: failed}      # end the controller
//         - {when: com.speed < 0.05, status: succeeded}
//
// NAME is a DOF ("knee_l.flex"), a joint (every DOF of "knee_l") or a posture role of the
// sensors ("knee" = both knees). A transition without `to` or `status` goes to the next state.
// Targets persist: a state changes only what it names. Angles in rad, times in s.
#pragma once

#include "stuntman/controller.hpp"

#include <string>
#include <vector>

namespace stuntman {

struct PoseTransition {
  double after = -1.0;     // s in the state before it may fire; < 0: no time condition
  ConditionList when;      // every condition must hold; empty: no sensor condition
  int to = -1;             // the next state (when status is Nominal)
  ControlStatus status = ControlStatus::Nominal;
  std::string reason;      // "after 0.6 s", "when contact.hip" — for the transition log
};

// What a state does to one output channel.
struct PoseSetting {
  int channel = -1;
  bool hasTarget = false;
  double target = 0.0;      // rad
  double gainScale = 1.0;   // × the model's default kp, kd
  bool limp = false;
};

struct PoseState {
  std::string name;
  std::vector<PoseSetting> settings;
  std::vector<PoseTransition> transitions;
};

class PoseMachine {
 public:
  // Parses `states` and `poses` of a controller file. Names resolve against `channels` (and the
  // roles of `roles`); conditions against `vocabulary`. Throws SceneError with file, line, key.
  void load(const YAML::Node& root, const std::string& file, const ConditionVocabulary& vocabulary,
            const ControlOutput& channels, const SensorConfig* roles);

  size_t stateCount() const { return states_.size(); }
  const PoseState& state(size_t i) const { return states_.at(i); }
  int find(const std::string& name) const;  // -1 if absent

  // Enters the first state at `time` (s) and writes its settings into `out`.
  void start(double time, ControlOutput& out);
  // Fires the first transition of the current state whose time and conditions hold (`in` gives
  // the sensors; its phase and phase time are the machine's own). Entering a state writes its
  // settings. At most one transition per step. Returns the status of a terminal transition.
  ControlStatus step(double time, const ConditionInputs& in, ControlOutput& out);

  int current() const { return current_; }
  const std::string& currentName() const;
  double enteredAt() const { return enteredAt_; }
  // Why the last transition fired: "lower -> sit: after 0.6 s".
  const std::string& lastReason() const { return lastReason_; }

 private:
  void enter(int s, double time, ControlOutput& out);
  std::vector<PoseState> states_;
  int current_ = -1;
  double enteredAt_ = 0.0;
  std::string lastReason_;
};

// A controller that is all data: its pose machine comes from the `poses` and `states` of its file.
// Subclasses may add feedback to a state in adjust() (a state "can depend on feedback", §4).
class STUNTMAN_CONTROLLER_EXPORT PoseController : public Controller {
 public:
  ~PoseController() override;
  std::vector<std::string> dataKeys() const override { return {"poses", "states"}; }
  void loadData(const YAML::Node& root, const std::string& file, const ConditionVocabulary& vocabulary) override;
  void setup(const ControlContext& ctx, const ControlOutput& channels) override;
  void start(const ControlContext& ctx, ControlOutput& out) override;
  ControlStatus step(const ControlContext& ctx, ControlOutput& out) override;

  const PoseMachine& machine() const { return machine_; }

 protected:
  // Called every step after the transitions, with the current state (feedback on top of poses).
  virtual void adjust(const ControlContext& ctx, int state, ControlOutput& out) { (void)ctx, (void)state, (void)out; }

 private:
  PoseMachine machine_;
  YAML::Node data_;
  std::string file_;
  ConditionVocabulary vocabulary_;
};

}  // namespace stuntman
