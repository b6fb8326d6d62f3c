// Plugins for the core's own tests: a point mass on a vertical line, an explicit RK4 simulator for
// it (so the world's stage calls can be seen), a linear spring, and a hook recorder.
#include "stuntman/plugin.hpp"

#include <cstdio>

namespace {

using namespace stuntman;

// A point mass moving along y: q = [y], v = [vy].
class PointMass : public System {
 public:
  void configure(const Params& p) override {
    mass_ = p.getDouble("mass");
    y0_ = p.getDouble("height");
    // An error built here, in the plugin (its vtable is the plugin's): the core's tests check it
    // reaches the user after the plugin is unloaded.
    if (const std::string why = p.getString("fail"); !why.empty()) throw SceneError(p.where("fail"), why);
  }
  void init(World&) override {
    model_.name = name();
    BodyDescription b;
    b.name = "mass";
    b.mass = mass_;
    b.inertia = Mat3::Identity() * 1e-3 * mass_;
    model_.bodies.push_back(b);
    JointDescription j;
    j.name = "slide";
    j.type = JointType::Prismatic;
    j.child = "mass";
    j.axes[0] = Vec3::UnitY();
    j.dofs.push_back(DofDescription{"slide.y"});
    model_.joints.push_back(j);
    q = Eigen::VectorXd::Constant(1, y0_);
    v = Eigen::VectorXd::Zero(1);
    bodies.assign(1, BodyState{});
    bodies[0].p.y() = y0_;
  }
  const ModelDescription* model() const override { return &model_; }
  double mass() const { return mass_; }

 private:
  ModelDescription model_;
  double mass_ = 1, y0_ = 0;
};

// Classic RK4 on every point mass, with loads from the actuators at each of the four stages.
class PointMassRk4 : public Simulator {
 public:
  void init(World& world) override {
    for (System* s : systems)
      if (!dynamic_cast<PointMass*>(s))
        throw Error("point_mass_rk4 integrates point_mass systems only; '" + s->name() + "' is not one");
    gravity_ = world.settings().gravity.y();
    const size_t n = systems.size();
    stageSystems_.resize(n);
    q_.assign(n, Eigen::VectorXd::Zero(1));
    v_.assign(n, Eigen::VectorXd::Zero(1));
    tau_.assign(n, Eigen::VectorXd::Zero(1));
    bodies_.assign(n, BodyState{});
    wrench_.assign(n, Wrench{});
  }

  StepStatus step(World& world, double t, double h) override {
    // k[i] = (dq, dv) of stage i, per system.
    const size_t n = systems.size();
    double kq[4][8] = {}, kv[4][8] = {};
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int stage = 0; stage < 4; ++stage) {
      for (size_t i = 0; i < n; ++i) {
        System* s = systems[i];
        const double dt = c[stage] * h;
        q_[i][0] = s->q[0] + (stage ? dt * kq[stage - 1][i] : 0.0);
        v_[i][0] = s->v[0] + (stage ? dt * kv[stage - 1][i] : 0.0);
        bodies_[i].p = Vec3(0, q_[i][0], 0);
        bodies_[i].v = Vec3(0, v_[i][0], 0);
        tau_[i].setZero();
        wrench_[i].setZero();
        stageSystems_[i] = SystemStage{s, &q_[i], &v_[i], std::span<const BodyState>(&bodies_[i], 1), &tau_[i],
                                       std::span<Wrench>(&wrench_[i], 1)};
      }
      Stage st{t + c[stage] * h, stage == 0, std::span<SystemStage>(stageSystems_)};
      world.exert(st);
      for (size_t i = 0; i < n; ++i) {
        const double m = static_cast<PointMass*>(systems[i])->mass();
        kq[stage][i] = v_[i][0];
        kv[stage][i] = gravity_ + (tau_[i][0] + wrench_[i].force.y()) / m;
      }
    }
    for (size_t i = 0; i < n; ++i) {
      System* s = systems[i];
      s->q[0] += h / 6 * (kq[0][i] + 2 * kq[1][i] + 2 * kq[2][i] + kq[3][i]);
      s->v[0] += h / 6 * (kv[0][i] + 2 * kv[1][i] + 2 * kv[2][i] + kv[3][i]);
    }
    refreshBodies();
    return StepStatus::Ok;
  }

  void refreshBodies() override {
    for (System* s : systems) {
      s->bodies.assign(1, BodyState{});
      s->bodies[0].p = Vec3(0, s->q[0], 0);
      s->bodies[0].v = Vec3(0, s->v[0], 0);
    }
  }

 private:
  double gravity_ = 0;
  std::vector<SystemStage> stageSystems_;
  std::vector<Eigen::VectorXd> q_, v_, tau_;
  std::vector<BodyState> bodies_;
  std::vector<Wrench> wrench_;
};

// f = -k (y - rest) on every target, as a generalized force.
class Spring : public Actuator {
 public:
  void configure(const Params& p) override {
    k_ = p.getDouble("stiffness");
    rest_ = p.getDouble("rest");
  }
  void exert(World&, Stage& stage) override {
    for (System* s : systems)
      if (SystemStage* st = stage.find(s)) (*st->tau)[0] += -k_ * ((*st->q)[0] - rest_);
  }

 private:
  double k_ = 0, rest_ = 0;
};

// Writes every hook call into the world's log (category "trace") so a test can read the order.
class Recorder : public Actuator {
 public:
  void init(World& world) override { world.log("trace", name(), "init"); }
  void control(World& world) override { world.log("trace", name(), "control " + fmt(world.time())); }
  void exert(World& world, Stage& stage) override {
    world.log("trace", name(), "exert " + fmt(stage.time) + (stage.firstStage ? " first" : ""));
  }
  void afterStep(World& world) override { world.log("trace", name(), "after " + fmt(world.time())); }
  void shutdown(World& world) override { world.log("trace", name(), "shutdown"); }

 private:
  static std::string fmt(double t) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6f", t);
    return b;
  }
};

const ParamDecl kPointMassParams[] = {
    {"mass", STUNTMAN_PARAM_DOUBLE, "1.0", "kg", 1e-6, 1e6, "mass"},
    {"height", STUNTMAN_PARAM_DOUBLE, "0.0", "m", -1e6, 1e6, "initial height"},
    {"fail", STUNTMAN_PARAM_STRING, "", "", 0, 0, "when not empty, configure throws a SceneError with this message"},
};
const ParamDecl kSpringParams[] = {
    {"stiffness", STUNTMAN_PARAM_DOUBLE, "100", "N/m", 0.0, 1e9, "spring constant"},
    {"rest", STUNTMAN_PARAM_DOUBLE, "0", "m", -1e6, 1e6, "rest height"},
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-testing", "1.0.0",
                STUNTMAN_TYPE(System, "point_mass", PointMass, kPointMassParams, "a point mass on a vertical line"),
                STUNTMAN_TYPE_NOPARAMS(Simulator, "point_mass_rk4", PointMassRk4, "explicit RK4 for point masses"),
                STUNTMAN_TYPE(Actuator, "spring", Spring, kSpringParams, "linear spring on a point mass"),
                STUNTMAN_TYPE_NOPARAMS(Actuator, "recorder", Recorder, "logs the order of the world's hooks"))
