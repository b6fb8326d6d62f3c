// The four base classes of Stuntman (after DANCE): System, Simulator, Actuator, Geometry.
//
// Lifecycle of every object, driven by the World:
//   configure(params)  once after creation with checked parameters; again on `set NAME.PARAM V`
//   init(world)        once, after every object of the scene exists and is configured
//   ... per-step hooks (see each class) ...
//   shutdown(world)    once, before destruction
//
// Data exchanged during a step (all world frame, SI units, y up):
//   System    owns its generalized state (q, v) and its committed body states (poses, velocities).
//   Simulator integrates its systems; at every integrator stage it fills a Stage with each system's
//             stage body states and zeroed load accumulators, and calls World::exert(stage).
//   Actuator  exert(stage) adds joint torques and body wrenches computed from the stage state;
//             control(world) runs at the control rate on the committed state (decisions, targets).
//   Geometry  a static shape of the environment, queried by distance to a point.
#pragma once

#include "stuntman/model_description.hpp"
#include "stuntman/params.hpp"
#include "stuntman/plugin_abi.h"

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace stuntman {

class World;

enum class Kind : uint32_t {
  System = STUNTMAN_KIND_SYSTEM,
  Simulator = STUNTMAN_KIND_SIMULATOR,
  Actuator = STUNTMAN_KIND_ACTUATOR,
  Geometry = STUNTMAN_KIND_GEOMETRY,
};
const char* kindName(Kind kind);        // "system", ...
const char* kindPluralKey(Kind kind);   // "systems", ... (the scene section)

class Object {
 public:
  virtual ~Object() = default;
  virtual Kind kind() const = 0;

  virtual void configure(const Params& params) { (void)params; }
  virtual void init(World& world) { (void)world; }
  virtual void shutdown(World& world) { (void)world; }

  const std::string& name() const { return name_; }
  const std::string& typeName() const { return typeName_; }
  const Params& params() const { return params_; }

  // Set by the World when the object is created; not for plugins to call.
  void setIdentity(std::string name, std::string typeName) {
    name_ = std::move(name);
    typeName_ = std::move(typeName);
  }
  void setParams(Params params) { params_ = std::move(params); }

 private:
  std::string name_, typeName_;
  Params params_;
};

// Pose and velocity of one body, world frame.
struct BodyState {
  Mat3 R = Mat3::Identity();    // body axes in world
  Vec3 p = Vec3::Zero();        // body frame origin
  Vec3 omega = Vec3::Zero();    // angular velocity
  Vec3 v = Vec3::Zero();        // linear velocity of the body frame origin

  Vec3 toWorld(const Vec3& local) const { return p + R * local; }
  Vec3 pointVelocity(const Vec3& pointWorld) const { return v + omega.cross(pointWorld - p); }
};

// A load on one body: force and torque about the world origin (a spatial force in world axes).
struct Wrench {
  Vec3 torque = Vec3::Zero();
  Vec3 force = Vec3::Zero();
  void addForceAt(const Vec3& pointWorld, const Vec3& f) {
    force += f;
    torque += pointWorld.cross(f);
  }
  void setZero() { torque.setZero(); force.setZero(); }
};

enum class StepStatus { Ok, Diverged };

// Why a system stopped: which body, when, and what was seen.
struct DivergenceReport {
  std::string system, body, what;
  double time = 0.0;
};

class System : public Object {
 public:
  Kind kind() const override { return Kind::System; }

  // The articulated model this system simulates; null for a system without dynamics (terrain).
  virtual const ModelDescription* model() const { return nullptr; }

  // Generalized coordinates. Sized by the system at init: model()->positionCount() and dofCount().
  Eigen::VectorXd q, v;
  // Committed body states, one per model body, updated by the simulator after each step.
  std::vector<BodyState> bodies;
  // Body accelerations (world frame, of the body's centre of mass), refreshed after each step.
  std::vector<Vec3> comAccelerations;
  // A diverged system is no longer integrated; the last finite state is kept.
  bool diverged = false;
  // A sleeping system (a prop at rest under a simulator with `sleep_time`) is not integrated and
  // is in no stage; its state stands with v = 0. Whatever acts on it wakes it (asleep = false):
  // a command that places or pushes it, a collision with another system. Box2D's sleeping bodies.
  bool asleep = false;
  DivergenceReport divergence;
};

// Whether two coordinate vectors hold the very same bits: what was computed at one state (its
// kinematics, its contact forces) is reused only at exactly that state (== would also take -0 for
// +0, and never a NaN for itself).
inline bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<size_t>(a.size()) * sizeof(double)) == 0;
}

// One system's view during an integrator stage.
struct SystemStage {
  System* system = nullptr;
  const Eigen::VectorXd* q = nullptr;
  const Eigen::VectorXd* v = nullptr;
  std::span<const BodyState> bodies;  // at this stage's state
  Eigen::VectorXd* tau = nullptr;     // generalized forces, accumulated by actuators
  std::span<Wrench> wrenches;         // per-body external loads, accumulated by actuators
};

// Every system a simulator integrates, at one stage of one step.
struct Stage {
  double time = 0.0;
  bool firstStage = false;  // the stage at the committed state (t of the step start)
  std::span<SystemStage> systems;
  SystemStage* find(const System* s) {
    for (auto& st : systems)
      if (st.system == s) return &st;
    return nullptr;
  }
};

class Simulator : public Object {
 public:
  Kind kind() const override { return Kind::Simulator; }
  // The systems this simulator integrates (from the scene's `systems:` key).
  std::vector<System*> systems;
  // Advances every system by h from time t. Never throws; a diverged system is reported in it.
  virtual StepStatus step(World& world, double t, double h) = 0;
  // Recomputes the committed body states of the systems from their q, v (after a state change).
  virtual void refreshBodies() {}
};

class Actuator : public Object {
 public:
  Kind kind() const override { return Kind::Actuator; }
  // The systems this actuator acts on (from the scene's `systems:` key); may be empty.
  std::vector<System*> systems;
  // At the control rate, on the committed state, before the step: decisions and targets.
  virtual void control(World& world) { (void)world; }
  // At every integrator stage: add loads from the stage state. Never throws, never allocates.
  virtual void exert(World& world, Stage& stage) { (void)world; (void)stage; }
  // After every step, on the committed state: bookkeeping (contact anchors, logs).
  virtual void afterStep(World& world) { (void)world; }
};

// The closest point of a surface to a query point.
struct SurfaceSample {
  double distance = 0.0;              // signed: negative inside the solid
  Vec3 normal = Vec3::UnitY();        // outward, world frame
  Vec3 point = Vec3::Zero();          // closest surface point
};

class Geometry : public Object {
 public:
  Kind kind() const override { return Kind::Geometry; }
  // Signed distance from `p` (world) to the solid, its normal and closest point.
  virtual SurfaceSample sample(const Vec3& p) const = 0;
  // A triangle mesh of the surface for drawing and mesh collision (world frame).
  virtual void triangulate(std::vector<Vec3>& vertices, std::vector<int>& indices) const {
    (void)vertices;
    (void)indices;
  }
  // Axis-aligned bounds (world frame), for broad phases and cameras.
  virtual void bounds(Vec3& lo, Vec3& hi) const {
    lo = Vec3::Constant(-1e9);
    hi = Vec3::Constant(1e9);
  }
};

}  // namespace stuntman
