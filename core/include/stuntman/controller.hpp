// The controller SDK: what a third party writes to add a motor skill to a character.
//
// The composition framework of The Virtual Stuntman (Faloutsos, van de Panne, Terzopoulos 2001,
// §2): each specialist controller is a black box that can say
//   P  whether it can take the character from the current state to its goal (pre-conditions),
//   E  while active, whether it is performing as expected (expected performance), and
//   O  whether it has reached its goal (post-conditions),
// and that, once active, returns every control step a status (Nominal, Succeeded, Failed) with
// PD targets, stiffness and damping for some or all DOFs, or direct joint torques. A supervisor
// (the `supervisor` actuator, one per character) runs the bids, activates the winner and turns its
// output into torques; controllers never write the state and never apply root forces.
//
// A controller is an Actuator plugin (its own shared library under
// actuators/controllers/[<character>/]<skill>/) that the supervisor creates by type name. P, E
// and O are data: a YAML file per controller (conditions.hpp, docs/controllers.md) with the bid
// settings
//
//   priority: 5             # the bid, in [0, 10) (§5.1: a goal-matching controller bids above 10)
//   autonomous: true        # false: voluntary — bids only when the user's goal names it
//   goals: [stand]          # goal words; `goal: {word: walk, args: [{name: steps, type: integer}]}`
//   on_success: end         # end (a new bid follows) or continue (hold the goal state, §5.1 sit)
//   preconditions: [com.speed < 0.3, com.in_support, contact.feet]
//   expected: preconditions # E = P, or a list
//   postconditions: [com.speed < 0.05]
//   params: {...}           # the type's declared parameters
//
// and code hooks (preconditions(), expectedPerformance(), postconditions(), values()) for what
// data cannot say. Order of calls, by the supervisor:
//   configure(params)                 declared parameters (Actuator hook); declare values here
//   loadSpec(yaml)                    the interface file (non-virtual; calls loadData for extra keys)
//   setup(ctx)                        once, with the character's model and sensors: resolve names
//   per control step, while bidding:  updateValues, P (data, then preconditions()), priority()
//   on activation:                    start(ctx, out)
//   per control step, while active:   updateValues, E, O, step(ctx, out)
//   on deactivation:                  stop(ctx, status)
//
// ABI: a plugin compiled against another layout of this header is refused by the supervisor with
// a message (controllerApiVersion() and controllerBaseSize() are compiled into the plugin and
// compared with the supervisor's). Bump STUNTMAN_CONTROLLER_API_VERSION when a member or virtual
// function of Controller, ControlOutput, DofCommand, ControlContext, Goal or ControllerSpec
// changes; append virtual functions at the end of Controller.
#pragma once

#include "stuntman/command.hpp"
#include "stuntman/conditions.hpp"
#include "stuntman/object.hpp"
#include "stuntman/sensors.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#define STUNTMAN_CONTROLLER_API_VERSION 1u
// The controller base class is shared by the core, the supervisor and every controller plugin
// (which are built with hidden visibility): its type information must be one symbol.
#define STUNTMAN_CONTROLLER_EXPORT __attribute__((visibility("default")))

namespace stuntman {

// What a controller's step() reports to the supervisor (§2).
enum class ControlStatus { Nominal, Succeeded, Failed };
const char* controlStatusName(ControlStatus status);  // "nominal", "succeeded", "failed"

// The user's goal: a word and its arguments, from a console or timeline command (`walk 5`).
struct Goal {
  std::string word;                  // "" = none
  std::vector<std::string> args;     // as typed
  std::vector<double> numbers;       // the arguments as numbers, NaN where not numeric
  bool none() const { return word.empty(); }
  // Argument i as a number, or `fallback` when absent or not numeric.
  double number(size_t i, double fallback = 0.0) const;
  std::string text() const;  // "walk 5", or "none"
  static Goal parse(const std::vector<std::string>& words);  // {"walk", "5"}; {} or {"none"}: none
};

// A goal word a controller answers to, with the arguments its verb takes.
struct GoalSpec {
  std::string word;
  std::vector<ArgSpec> args;  // checked by the console: `walk 5` with {steps, Integer}
  std::string help;
};

// The PD servo and torque command of one actuated DOF (the supervisor applies it at every
// integrator stage: τ = clamp(kp (target − q) − kd q̇ + torque, ±torque limit); a DOF with
// servo = false gets only `torque`).
struct DofCommand {
  std::string name;       // the DOF's name in the model
  int q = -1, v = -1;     // position and velocity coordinate in System::q, System::v
  double target = 0.0;    // rad (m for a prismatic DOF)
  double kp = 0.0;        // N*m/rad
  double kd = 0.0;        // N*m*s/rad
  double torque = 0.0;    // N*m, direct torque (cleared by the supervisor before every step())
  bool servo = true;      // false: no PD torque (a limp DOF, or torque control only)
};

// The output of a controller: one DofCommand per actuated DOF (every revolute, prismatic, rot2
// and rot3 DOF of a non-root joint, in model order — the channels of PdServos). Commands persist
// from step to step and across controller switches, so a controller sets what it controls and
// inherits the rest; only `torque` is cleared before each step.
class ControlOutput {
 public:
  ControlOutput() = default;
  explicit ControlOutput(const ModelDescription& model);

  size_t size() const { return dofs_.size(); }
  DofCommand& operator[](size_t i) { return dofs_[i]; }
  const DofCommand& operator[](size_t i) const { return dofs_[i]; }
  // The model's rest angle and default gains of channel i.
  const DofCommand& defaults(size_t i) const { return defaults_[i]; }

  // Channel of a DOF name, or -1.
  int find(std::string_view dofName) const;
  // Channels named by a DOF ("hip_l.flex"), a joint (every DOF of "hip_l") or a posture role of
  // the sensor configuration ("thigh"); throws Error with a did-you-mean when nothing matches.
  std::vector<int> select(std::string_view name, const SensorConfig* roles = nullptr) const;

  void set(size_t i, double target, double kp, double kd);
  void setTarget(size_t i, double target) { dofs_[i].target = target; }
  void setGains(size_t i, double kp, double kd);  // also turns the servo on
  // The model's default gains times `scale` (servo on).
  void scaleGains(size_t i, double scale);
  void addTorque(size_t i, double tau) { dofs_[i].torque += tau; }
  void limp(size_t i);  // no servo; direct torque only
  // Every channel: rest target, the model's gains times `gainScale`, servo on, no torque.
  void resetToDefaults(double gainScale = 1.0);
  void clearTorques();

 private:
  std::vector<DofCommand> dofs_, defaults_;
};

// Everything a controller may read in a control step. All references are valid for the call.
struct ControlContext {
  World& world;
  const System& system;            // the character
  const ModelDescription& model;
  const Sensors& sensors;          // computed once per control step by the supervisor (§3)
  const SensorConfig& sensorConfig;
  const Goal& goal;                // the user's current goal
  const std::string& supervisor;   // the supervisor's name (for logs)
  double time = 0.0;               // world time, s
  double controllerTime = 0.0;     // s since this controller started (0 while bidding)
  double controlStep = 0.0;        // s between control steps
  uint64_t seed = 0;               // the world seed mixed with the controller's name
};

// A controller's interface as data (its YAML file), parsed by Controller::loadSpec.
struct ControllerSpec {
  std::string file;                 // where it was read ("" = defaults)
  double priority = 1.0;            // base bid, [0, 10)
  bool autonomous = true;           // false: bids only when the goal names it
  bool continueOnSuccess = false;   // on_success: continue
  std::vector<GoalSpec> goals;
  ConditionList preconditions, expected, postconditions;
  YAML::Node params;                // the file's `params:` (checked by the supervisor)
  std::string description;
  bool answers(const Goal& goal) const;  // goal.word is one of `goals`
};

class STUNTMAN_CONTROLLER_EXPORT Controller : public Actuator {
 public:
  ~Controller() override;

  // ABI guard (see the header comment): inline, so they report the plugin's own build.
  virtual uint32_t controllerApiVersion() const { return STUNTMAN_CONTROLLER_API_VERSION; }
  virtual uint32_t controllerBaseSize() const { return static_cast<uint32_t>(sizeof(Controller)); }

  // --- set up ---
  // Reads the common keys of the interface file (see the header comment), compiles P, E, O and
  // passes `root` to loadData() for the keys listed by dataKeys(). A null root: no conditions.
  // Throws SceneError with file, line and key path (an unknown key gets a did-you-mean).
  void loadSpec(const YAML::Node& root, const std::string& file, const SensorConfig& sensors);
  const ControllerSpec& spec() const { return spec_; }
  ControllerSpec& spec() { return spec_; }
  // Extra top-level keys this controller reads from its file (pose controllers: poses, states).
  virtual std::vector<std::string> dataKeys() const { return {}; }
  virtual void loadData(const YAML::Node& root, const std::string& file, const ConditionVocabulary& vocabulary) {
    (void)root, (void)file, (void)vocabulary;
  }
  // Once, after loadSpec, with the character known (ctx.controllerTime = 0): resolve DOF names.
  virtual void setup(const ControlContext& ctx, const ControlOutput& channels) { (void)ctx, (void)channels; }

  // --- code hooks for what data cannot say; on false, write the reason into `why` ---
  virtual bool preconditions(const ControlContext& ctx, std::string& why) { return (void)ctx, (void)why, true; }
  virtual bool expectedPerformance(const ControlContext& ctx, std::string& why) { return (void)ctx, (void)why, true; }
  // Consulted only when the data post-conditions hold (and are not empty).
  virtual bool postconditions(const ControlContext& ctx, std::string& why) { return (void)ctx, (void)why, true; }
  // The bid when P holds; the supervisor adds its goal boost (10) when spec().answers(goal).
  virtual double priority(const ControlContext& ctx) const { return (void)ctx, spec_.priority; }
  // Computes the controller's declared values (declareValue) before any condition is read.
  virtual void updateValues(const ControlContext& ctx) { (void)ctx; }

  // --- activity ---
  virtual void start(const ControlContext& ctx, ControlOutput& out) { (void)ctx, (void)out; }
  // One control step: fill `out`, return the status. Never throws, never allocates (ideally).
  virtual ControlStatus step(const ControlContext& ctx, ControlOutput& out) = 0;
  virtual void stop(const ControlContext& ctx, ControlStatus status) { (void)ctx, (void)status; }

  // The phase for logs and `phase == NAME` conditions ("" until set).
  const std::string& phase() const { return phase_; }
  double phaseStart() const { return phaseStart_; }

  // --- for the supervisor ---
  // The inputs of a condition evaluation for this controller (its phase, values, the goal).
  ConditionInputs conditionInputs(const ControlContext& ctx) const;
  // P, E, O: data then code hook. On false, `why` (if not null) names the failing condition with
  // its values, prefixed "P: ", "E: ", "O: ". Post-conditions never hold when the data list is
  // empty (such a controller reports success from step()).
  bool checkPreconditions(const ControlContext& ctx, std::string* why);
  bool checkExpected(const ControlContext& ctx, std::string* why);
  bool checkPostconditions(const ControlContext& ctx, std::string* why);
  // The vocabulary this controller's conditions compile against (sensors + declared values).
  ConditionVocabulary vocabulary(const SensorConfig& sensors) const;
  void beginActivity(double time);  // resets the phase to "" at `time`

 protected:
  // Declares a value named `name` for the YAML conditions (call in the constructor or
  // configure()); returns its id for setValue(). Declaring a name twice returns the same id.
  int declareValue(const std::string& name);
  void setValue(int id, double value) { values_[static_cast<size_t>(id)] = value; }
  // Phase names this controller uses, for checking `phase == NAME` at load (optional).
  void declarePhases(std::vector<std::string> names) { phases_ = std::move(names); }
  // Sets the phase at world time `time` (the supervisor logs every change).
  void setPhase(std::string_view name, double time);

 private:
  ControllerSpec spec_;
  std::vector<std::string> valueNames_, phases_;
  std::vector<double> values_;
  std::string phase_;
  double phaseStart_ = 0.0;
};

}  // namespace stuntman
