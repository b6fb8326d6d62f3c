// The World: owns a scene's objects, the clock and the order of a step.
//
// One step of length h (the scene's fixed time step):
//   1. timeline commands due at or before t run (in file order);
//   2. if a control step is due (every `control_step` seconds), every actuator's control() runs,
//      in scene order, on the committed state;
//   3. every simulator, in scene order, integrates its systems from t to t+h; at every stage of its
//      integrator it calls exert(stage), which calls each actuator acting on a system of that stage,
//      in scene order. A system integrated by another simulator is seen at its committed state
//      (the layered scheme of the paper's §5.3: loads between simulators lag by up to one step);
//   4. t += h; the contact list is cleared; every actuator's afterStep() runs (contact actuators
//      publish the contacts of the new committed state there).
#pragma once

#include "stuntman/command.hpp"
#include "stuntman/object.hpp"
#include "stuntman/plugin_loader.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace stuntman {

struct WorldSettings {
  double timestep = 0.0005;   // s, the integrator step
  double controlStep = 0.005; // s, how often controllers decide; a multiple of timestep
  double duration = 10.0;     // s, for `stuntman run`
  Vec3 gravity{0.0, -9.81, 0.0};
  uint64_t seed = 1;
};

// One line of the world's log: commands run, controller transitions, bids, warnings.
struct LogEntry {
  double time = 0.0;
  std::string category;  // "command", "transition", "bid", "warning", "error", ...
  std::string source;    // the object that wrote it
  std::string text;
};

struct TimelineEvent {
  double time = 0.0;
  std::string command;
  Location where;
};

// One active contact at the committed state, published by contact and collision actuators in
// afterStep() for sensors, logs and the viewer. Labels point into the model (stable strings).
struct ContactRecord {
  const System* system = nullptr;  // the body's system
  int body = -1;                   // body index in system->model()
  const char* label = "";          // contact point name, or shape description
  Vec3 point = Vec3::Zero();       // world frame, m
  Vec3 normal = Vec3::UnitY();     // surface normal, pointing to the body
  Vec3 force = Vec3::Zero();       // total force on the body at the point (normal + friction), N
  bool sliding = false;            // friction at the Coulomb limit
  const Object* source = nullptr;  // the actuator that computed it
  const Object* other = nullptr;   // the geometry or system touched
};

// A saved copy of every system's state and the clock, for rewind and rollouts.
struct WorldSnapshot {
  double time = 0.0;
  uint64_t stepCount = 0;
  std::vector<Eigen::VectorXd> q, v;
};

class World {
 public:
  explicit World(WorldSettings settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSettings& settings() const { return settings_; }
  double time() const { return time_; }
  uint64_t stepCount() const { return stepCount_; }
  // The scene file this world came from, and its folder ("" if built in code).
  std::string sceneFile, sceneDir;

  // Adding objects (the scene loader does this; tests may too). The world takes ownership.
  System& add(Instance<System> system);
  Simulator& add(Instance<Simulator> simulator);
  Actuator& add(Instance<Actuator> actuator);
  Geometry& add(Instance<Geometry> geometry);
  // Creates, names and configures an object from a registered type.
  Object& create(const Registry& registry, Kind kind, const std::string& type, const std::string& name,
                 const Params& params);

  const std::vector<Instance<System>>& systems() const { return systems_; }
  const std::vector<Instance<Simulator>>& simulators() const { return simulators_; }
  const std::vector<Instance<Actuator>>& actuators() const { return actuators_; }
  const std::vector<Instance<Geometry>>& geometries() const { return geometries_; }
  Object* find(const std::string& name) const;
  System* findSystem(const std::string& name) const;
  template <class T>
  T* findAs(const std::string& name) const { return dynamic_cast<T*>(find(name)); }

  // Calls init() on every object (systems, geometries, simulators, actuators), then registers the
  // timeline. Throws Error naming the object that failed.
  void init();
  // One fixed step. Returns Diverged if any system diverged during it (it stays frozen).
  StepStatus step();
  // Steps until `until` (absolute time). `progress(t)` is called every control step.
  StepStatus runUntil(double until, const std::function<void(double)>& progress = {});

  // Called by simulators at every integrator stage.
  void exert(Stage& stage);

  CommandRegistry& commands() { return commands_; }
  const CommandRegistry& commands() const { return commands_; }
  // Parses, checks and runs a command line now. Throws CommandError (nothing changes).
  void execute(const std::string& line);
  void schedule(TimelineEvent event);
  const std::vector<TimelineEvent>& timeline() const { return timeline_; }

  void log(std::string category, std::string source, std::string text);
  const std::vector<LogEntry>& logEntries() const { return log_; }
  // Called for each new log entry (the CLI prints, the viewer shows).
  std::function<void(const LogEntry&)> onLog;

  std::mt19937_64& rng() { return rng_; }

  // The contacts of the committed state; cleared before every afterStep() round.
  std::vector<ContactRecord>& contacts() { return contacts_; }
  const std::vector<ContactRecord>& contacts() const { return contacts_; }

  WorldSnapshot snapshot() const;
  void restore(const WorldSnapshot& snapshot);
  // A stable hash of every system's state (determinism tests).
  uint64_t stateHash() const;

  bool paused = false;  // honoured by interactive front ends

 private:
  void registerCoreCommands();
  void runDueTimeline();
  WorldSettings settings_;
  double time_ = 0.0;
  uint64_t stepCount_ = 0;
  uint64_t controlEvery_ = 1;
  size_t nextEvent_ = 0;
  bool initialized_ = false;
  std::vector<Instance<System>> systems_;
  std::vector<Instance<Simulator>> simulators_;
  std::vector<Instance<Actuator>> actuators_;
  std::vector<Instance<Geometry>> geometries_;
  CommandRegistry commands_;
  std::vector<TimelineEvent> timeline_;
  std::vector<LogEntry> log_;
  std::vector<ContactRecord> contacts_;
  std::mt19937_64 rng_;
};

// FNV-1a over doubles, with -0.0 folded into 0.0 so equal states hash equal.
uint64_t hashDoubles(const double* values, size_t count, uint64_t seed = 1469598103934665603ull);

}  // namespace stuntman
