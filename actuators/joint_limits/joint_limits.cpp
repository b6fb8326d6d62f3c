// `joint_limits`: the paper's exponential springs (exponential_spring.hpp) on every limited
// rotational DOF of its systems, as generalized forces, at every integrator stage.
//
// Which DOFs: those whose position coordinate is the velocity coordinate (q̇ = v), i.e. revolute,
// rot2 and rot3 DOFs and the rotation (third) DOF of a planar joint, with a finite range in the
// model (DofDescription lower/upper). Prismatic and planar translations are lengths, not the
// angles the law's constants are for; Ball and Free joints move on quaternions (no per-DOF angle)
// and are skipped. The position index of a joint is the sum of jointPositionCount over the joints
// before it (bodies[i] is moved by joints[i], model order); its velocity index is dofOffset(j).
#include "exponential_spring.hpp"

#include "stuntman/plugin.hpp"

#include <cmath>

namespace stuntman::joint_limits {

namespace {

struct Target {
  System* system = nullptr;
  std::vector<LimitedDof> dofs;
};

class JointLimits : public Actuator {
 public:
  void configure(const Params& p) override {
    spring_.stiffness = p.getDouble("stiffness");
    spring_.exponent = p.getDouble("exponent");
    spring_.damping = p.getDouble("damping");
    spring_.epsilon = p.getDouble("epsilon");
  }

  void init(World& world) override {
    targets_.clear();
    std::vector<System*> list = systems;
    if (list.empty())
      for (const auto& s : world.systems()) list.push_back(s.get());
    for (System* s : list)
      if (s->model()) targets_.push_back({s, limitedDofs(*s->model())});
  }

  void exert(World&, Stage& stage) override {
    for (const Target& t : targets_) {
      SystemStage* st = stage.find(t.system);
      if (!st) continue;
      for (const LimitedDof& d : t.dofs)
        (*st->tau)[d.v] += exponentialSpringTorque(spring_, (*st->q)[d.q], (*st->v)[d.v], d.lower, d.upper);
    }
  }

 private:
  ExponentialSpringSettings spring_;
  std::vector<Target> targets_;
};

const ParamDecl kParams[] = {
    {"stiffness", STUNTMAN_PARAM_DOUBLE, "10", "N*m", 0.0, 1e7, "k_s^l (Faloutsos et al. 2001 §3: 10)"},
    {"exponent", STUNTMAN_PARAM_DOUBLE, "1", "1/rad", 0.0, 100.0, "k_s^e (§3: 1)"},
    {"damping", STUNTMAN_PARAM_DOUBLE, "10", "N*m*s/rad", 0.0, 1e6, "k_d (§3: 10)"},
    {"epsilon", STUNTMAN_PARAM_DOUBLE, "0", "rad", 0.0, 1.0, "violation below which no force acts"},
};

}  // namespace

}  // namespace stuntman::joint_limits

STUNTMAN_PLUGIN("stuntman-joint-limits", "1.0.0",
                STUNTMAN_TYPE(Actuator, "joint_limits", stuntman::joint_limits::JointLimits,
                              stuntman::joint_limits::kParams, "the paper's exponential joint-limit springs"))
