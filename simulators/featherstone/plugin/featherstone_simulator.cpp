// The `featherstone` Simulator: integrates its systems with the articulated-body algorithm.
//
// All systems of one simulator advance together, stage by stage, so that an actuator coupling two
// of them (a collision, a tackle) sees both at the same stage state. Per stage and system:
// forward kinematics, the stage's body states for the actuators, World::exert (loads), then ABA
// on the kinematics already computed (a planar model's both on PlanarDynamics, any other's on
// SpatialDynamics' flat records). The stepping schemes are those of integrators.hpp:
//   rk4            classic RK4 on the configuration manifold (RKMK: stage positions q0 ⊕ ξ)
//   semi_implicit  symplectic Euler, v1 = v0 + h a(q0, v0), q1 = q0 ⊕ h v1
// A system whose state turns non-finite or explodes is frozen at its last finite state and
// reported (divergence guard); the others go on.
//
// Sleeping (`sleep_time` > 0, for props: a parked ball costs as much as half the robot): a system
// whose every velocity coordinate has stayed below `sleep_speed` for `sleep_time` s falls asleep
// (System::asleep): v is set to 0 and it is skipped — no stages, no integration, no kinematics —
// until something sets asleep = false (or writes its q or v), and it goes on from its state.
//
// The kinematics of the committed state are computed once: refreshBodies() runs them after the
// commit for System::bodies, and the first stage of the next step, which is at that same state,
// reuses them (data and body states) when q and v are bitwise unchanged, instead of running
// forward kinematics a second time. Likewise the centre-of-mass velocities of the committed
// state are kept from one step to the next. Both give bitwise the same numbers as recomputing.
#include "stuntman/featherstone/aba.hpp"
#include "stuntman/featherstone/build_model.hpp"
#include "stuntman/featherstone/configuration.hpp"
#include "stuntman/featherstone/integrators.hpp"
#include "stuntman/featherstone/planar_dynamics.hpp"
#include "stuntman/featherstone/spatial_dynamics.hpp"
#include "stuntman/featherstone/whole_body.hpp"
#include "stuntman/plugin.hpp"

#include <algorithm>
#include <memory>
#include <utility>

namespace {

using namespace stuntman;

const ParamDecl kParams[] = {
    {"integrator", STUNTMAN_PARAM_STRING, "rk4", "", 1, 0, "rk4 (explicit, 4th order) or semi_implicit (symplectic Euler)"},
    {"max_speed", STUNTMAN_PARAM_DOUBLE, "1000", "m/s or rad/s", 1e-3, 1e9,
     "a velocity coordinate beyond this means the state exploded"},
    {"sleep_time", STUNTMAN_PARAM_DOUBLE, "0", "s", 0.0, 1e9,
     "a system this long with every |v_i| below sleep_speed falls asleep until woken (0: never)"},
    {"sleep_speed", STUNTMAN_PARAM_DOUBLE, "0.01", "m/s or rad/s", 0.0, 1e3, "the speed below which a system may sleep"},
};

// One system's dynamics model and stage buffers.
struct Body {
  System* system = nullptr;
  fs::Model model;
  std::unique_ptr<fs::Data> data;
  Eigen::VectorXd q0, v0, qStage, vStage, xi, qNew, vNew, tau;
  Eigen::VectorXd a[4], xiDot[4];
  fs::BodyForces fext;
  std::vector<BodyState> stageBodies;
  std::vector<Wrench> wrenches;
  std::vector<Vec3> comVelocityBefore, comVelocityCommitted;
  // The (q, v) whose kinematics data holds while kinematicsCommitted is set (by refreshBodies;
  // any other stage's forward kinematics clears it).
  Eigen::VectorXd qKinematics, vKinematics;
  bool kinematicsCommitted = false;
  // A planar model's flat pipeline (planar_dynamics.hpp; the wrenches read in place as its
  // external forces), used instead of forwardKinematics, data and the 6-D ABA; else null.
  std::unique_ptr<fs::PlanarDynamics> planar;
  // Any other model's flat pipeline (spatial_dynamics.hpp: its kinematics in F and ABA, the
  // wrenches read in place likewise), used instead of forwardKinematics, data and the general
  // ABA; null when the wrenches are not packed, and for a lone free body (a ball:
  // abaAfterKinematics's Newton-Euler path is cheaper still).
  std::unique_ptr<fs::SpatialDynamics> spatial;
  // Positions and velocities are the same vector space (nq = nv: no quaternions), where the RK4
  // stages are plain vector sums.
  bool vectorSpace = false;
  double quietTime = 0.0;  // s with every |v_i| below sleep_speed
  Eigen::VectorXd qAsleep;  // the state it fell asleep in (a write from outside wakes it)
};

// Doubles from one Wrench to the next, when they are packed (checked at init).
constexpr std::ptrdiff_t kWrenchStride = static_cast<std::ptrdiff_t>(sizeof(Wrench) / sizeof(double));

class FeatherstoneSimulator : public Simulator {
 public:
  void configure(const Params& p) override {
    const std::string integrator = p.getString("integrator");
    if (integrator != "rk4" && integrator != "semi_implicit")
      throw SceneError(p.where("integrator"), "expected 'rk4' or 'semi_implicit', found '" + integrator + "'");
    rk4_ = integrator == "rk4";
    settings_.maxSpeed = p.getDouble("max_speed");
    sleepTime_ = p.getDouble("sleep_time");
    sleepSpeed_ = p.getDouble("sleep_speed");
  }

  void init(World& world) override {
    bodies_.clear();
    bodies_.reserve(systems.size());
    for (System* s : systems) {
      if (!s->model())
        throw Error("featherstone '" + name() + "': system '" + s->name() + "' has no articulated model to simulate");
      Body& b = bodies_.emplace_back();
      b.system = s;
      b.model = fs::buildModel(*s->model());
      b.model.gravity = world.settings().gravity;
      b.data = std::make_unique<fs::Data>(b.model);
      const int nq = b.model.nq, nv = b.model.nv;
      if (s->q.size() != nq || s->v.size() != nv)
        throw Error("featherstone '" + name() + "': system '" + s->name() + "' has " + std::to_string(s->q.size()) +
                    " position and " + std::to_string(s->v.size()) + " velocity coordinates, its model " +
                    std::to_string(nq) + " and " + std::to_string(nv));
      for (auto* x : {&b.q0, &b.qStage, &b.qNew, &b.qKinematics, &b.qAsleep}) *x = Eigen::VectorXd::Zero(nq);
      for (auto* x : {&b.v0, &b.vStage, &b.xi, &b.vNew, &b.tau, &b.vKinematics}) *x = Eigen::VectorXd::Zero(nv);
      for (int k = 0; k < 4; ++k) b.a[k] = b.xiDot[k] = Eigen::VectorXd::Zero(nv);
      b.fext.assign(b.model.nBodies, fs::Vec6::Zero());
      b.stageBodies.assign(b.model.nBodies, BodyState{});
      b.wrenches.assign(b.model.nBodies, Wrench{});
      b.comVelocityBefore.assign(b.model.nBodies, Vec3::Zero());
      b.comVelocityCommitted.assign(b.model.nBodies, Vec3::Zero());
      // The planar pipeline when abaAfterKinematics would take the planar path (planar under
      // in-plane gravity) and the wrench array is laid out as consecutive [torque; force] sextuplets.
      const double* w0 = b.model.nBodies > 0 ? b.wrenches[0].torque.data() : nullptr;
      if (b.model.planar && b.model.gravity.z() == 0.0 && w0 && b.wrenches[0].force.data() == w0 + 3 &&
          (b.model.nBodies < 2 || b.wrenches[1].torque.data() == w0 + kWrenchStride))
        b.planar = std::make_unique<fs::PlanarDynamics>(b.model);
      else if (w0 && !(b.model.nBodies == 1 && b.model.joints[0].type == JointType::Free) &&
               b.wrenches[0].force.data() == w0 + 3 &&
               (b.model.nBodies < 2 || b.wrenches[1].torque.data() == w0 + kWrenchStride))
        b.spatial = std::make_unique<fs::SpatialDynamics>(b.model);
      b.vectorSpace = nq == nv;
      fs::normalizeConfiguration(b.model, s->q);
    }
    stages_.resize(bodies_.size());
    refreshBodies();
  }

  StepStatus step(World& world, double t, double h) override {
    bool awake = false;
    for (Body& b : bodies_) {
      System& s = *b.system;
      wakeIfMoved(b);
      if (s.asleep) continue;
      awake = true;
      b.q0 = s.q;
      b.v0 = s.v;
    }
    // Every system asleep: nothing moves, and the actuators would be handed four empty stages
    // for nothing (a parked prop's simulator).
    if (!awake && !bodies_.empty()) return StepStatus::Ok;
    if (rk4_) {
      // Stage 1 at the committed state.
      for (Body& b : bodies_) {
        b.qStage = b.q0;
        b.vStage = b.v0;
      }
      evaluate(world, t, true, 0);
      for (Body& b : bodies_)
        if (live(b)) b.xiDot[0] = b.v0;
      for (int s = 1; s < 4; ++s) {
        const double c = s < 3 ? 0.5 * h : h;
        for (Body& b : bodies_) {
          if (!live(b)) continue;
          if (b.vectorSpace) {
            // q ⊕ ξ = q + ξ and dexp = 1: the same operations as below, in one loop.
            const int n = b.model.nv;
            const double *xd = b.xiDot[s - 1].data(), *a = b.a[s - 1].data(), *q0 = b.q0.data(), *v0 = b.v0.data();
            double *qs = b.qStage.data(), *vs = b.vStage.data();
            for (int k = 0; k < n; ++k) {
              qs[k] = q0[k] + c * xd[k];
              vs[k] = v0[k] + c * a[k];
            }
            continue;
          }
          b.xi = c * b.xiDot[s - 1];
          b.vStage = b.v0 + c * b.a[s - 1];
          fs::integrate(b.model, b.q0, b.xi, 1.0, b.qStage);
        }
        evaluate(world, t + c, false, s);
        for (Body& b : bodies_) {
          if (!live(b)) continue;
          if (b.vectorSpace) b.xiDot[s] = b.vStage;
          else fs::tangentRate(b.model, b.xi, b.vStage, b.xiDot[s]);
        }
      }
      const double h6 = h / 6.0;
      for (Body& b : bodies_) {
        if (!live(b)) continue;
        if (b.vectorSpace) {
          const int n = b.model.nv;
          const double *x0 = b.xiDot[0].data(), *x1 = b.xiDot[1].data(), *x2 = b.xiDot[2].data(),
                       *x3 = b.xiDot[3].data();
          const double *a0 = b.a[0].data(), *a1 = b.a[1].data(), *a2 = b.a[2].data(), *a3 = b.a[3].data();
          const double *q0 = b.q0.data(), *v0 = b.v0.data();
          double *qn = b.qNew.data(), *vn = b.vNew.data();
          for (int k = 0; k < n; ++k) {
            qn[k] = q0[k] + h6 * (((x0[k] + 2.0 * x1[k]) + 2.0 * x2[k]) + x3[k]);
            vn[k] = v0[k] + h6 * (((a0[k] + 2.0 * a1[k]) + 2.0 * a2[k]) + a3[k]);
          }
          continue;
        }
        b.xi = h6 * (b.xiDot[0] + 2.0 * b.xiDot[1] + 2.0 * b.xiDot[2] + b.xiDot[3]);
        b.vNew = b.v0 + h6 * (b.a[0] + 2.0 * b.a[1] + 2.0 * b.a[2] + b.a[3]);
        fs::integrate(b.model, b.q0, b.xi, 1.0, b.qNew);
      }
    } else {
      for (Body& b : bodies_) {
        b.qStage = b.q0;
        b.vStage = b.v0;
      }
      evaluate(world, t, true, 0);
      for (Body& b : bodies_) {
        if (!live(b)) continue;
        b.vNew = b.v0 + h * b.a[0];
        fs::integrate(b.model, b.q0, b.vNew, h, b.qNew);
      }
    }
    // The velocity of each body's centre of mass before the step, for its mean acceleration
    // (kept by refreshBodies from the committed state the step started at).
    for (Body& b : bodies_)
      if (live(b)) std::swap(b.comVelocityBefore, b.comVelocityCommitted);
    // Commit, or freeze a system at its last finite state.
    StepStatus status = StepStatus::Ok;
    for (Body& b : bodies_) {
      System& s = *b.system;
      if (!live(b)) continue;
      const fs::StepStatus check = fs::detail::checkState(b.model, settings_, t, b.qNew, b.vNew);
      if (check.ok()) {
        s.q = b.qNew;
        s.v = b.vNew;
        if (sleepTime_ > 0.0) fallAsleepIfQuiet(b, h);
      } else {
        s.diverged = true;
        s.divergence = DivergenceReport{s.name(), std::string(check.bodyName), check.reason, t};
        status = StepStatus::Diverged;
      }
    }
    refreshBodies();
    // Mean acceleration of each body's centre of mass over the step (sensors read it).
    for (Body& b : bodies_) {
      if (b.system->asleep) continue;  // (zero, set when it fell asleep)
      auto& acc = b.system->comAccelerations;
      acc.resize(b.comVelocityCommitted.size());
      for (size_t i = 0; i < acc.size(); ++i) acc[i] = (b.comVelocityCommitted[i] - b.comVelocityBefore[i]) / h;
    }
    return status;
  }

  void refreshBodies() override {
    for (Body& b : bodies_) {
      System& s = *b.system;
      // Asleep since the kinematics were computed: they stand.
      wakeIfMoved(b);
      if (s.asleep && b.kinematicsCommitted) continue;
      s.comAccelerations.assign(static_cast<size_t>(b.model.nBodies), Vec3::Zero());
      kinematics(b, s.q, s.v);
      s.bodies.resize(static_cast<size_t>(b.model.nBodies));
      fillBodyStates(b, s.bodies);
      comVelocity(b, b.comVelocityCommitted);
      b.qKinematics = s.q;
      b.vKinematics = s.v;
      b.kinematicsCommitted = true;
    }
  }

 private:
  // Integrated this step: neither diverged nor asleep.
  static bool live(const Body& b) { return !b.system->diverged && !b.system->asleep; }

  // After a commit: asleep once every |v_i| has stayed below sleep_speed for sleep_time.
  void fallAsleepIfQuiet(Body& b, double h) {
    System& s = *b.system;
    b.quietTime = s.v.cwiseAbs().maxCoeff() < sleepSpeed_ ? b.quietTime + h : 0.0;
    if (b.quietTime < sleepTime_) return;
    s.asleep = true;
    s.v.setZero();
    b.qAsleep = s.q;
    b.quietTime = 0.0;
    // The step's refreshBodies computes the resting state's kinematics once (and zero COM
    // velocities and accelerations, which then stand).
    b.kinematicsCommitted = false;
  }

  // A sleeper whose q or v was written from outside (not the state it fell asleep in) wakes.
  static void wakeIfMoved(Body& b) {
    System& s = *b.system;
    if (s.asleep && !(sameBits(s.q, b.qAsleep) && s.v.isZero(0.0))) s.asleep = false;
  }

  // Loads and accelerations of every live system at its (qStage, vStage).
  void evaluate(World& world, double t, bool first, int slot) {
    size_t n = 0;
    for (Body& b : bodies_) {
      if (!live(b)) continue;
      std::span<const BodyState> stageBodies(b.stageBodies);
      if (first && b.kinematicsCommitted && b.system->bodies.size() == b.stageBodies.size() &&
          sameBits(b.qStage, b.qKinematics) && sameBits(b.vStage, b.vKinematics)) {
        // The committed state's kinematics, already in data and System::bodies (which nothing
        // writes during the step, so the stage reads them in place).
        stageBodies = b.system->bodies;
      } else {
        kinematics(b, b.qStage, b.vStage);
        fillBodyStates(b, b.stageBodies);
      }
      b.kinematicsCommitted = false;
      b.tau.setZero();
      for (Wrench& w : b.wrenches) w.setZero();
      stages_[n++] = SystemStage{b.system, &b.qStage, &b.vStage, stageBodies, &b.tau, std::span<Wrench>(b.wrenches)};
    }
    Stage stage{t, first, std::span<SystemStage>(stages_.data(), n)};
    world.exert(stage);
    for (Body& b : bodies_) {
      if (!live(b)) continue;
      if (b.planar) {
        // The wrenches are [torque; force] sextuplets already: read in place, not copied.
        b.planar->accelerations(b.tau.data(), b.wrenches[0].torque.data(), kWrenchStride, b.a[slot].data());
        continue;
      }
      if (b.spatial) {
        b.spatial->accelerations(b.tau.data(), b.wrenches[0].torque.data(), kWrenchStride, b.a[slot].data());
        continue;
      }
      for (int i = 0; i < b.model.nBodies; ++i) {
        b.fext[i].head<3>() = b.wrenches[i].torque;
        b.fext[i].tail<3>() = b.wrenches[i].force;
      }
      fs::abaAfterKinematics(b.model, *b.data, b.tau, &b.fext, b.a[slot], false);
    }
  }

  // World velocity of every body's centre of mass at the committed state.
  static void comVelocity(const Body& b, std::vector<Vec3>& out) {
    const ModelDescription& m = *b.system->model();
    const std::vector<BodyState>& st = b.system->bodies;
    out.resize(st.size());
    for (size_t i = 0; i < st.size(); ++i) {
      // BodyState::pointVelocity on scalars, the same operations in the same order: Eigen stores
      // the cross product as scalars and reloads it as one 16-byte load, a store-forwarding stall.
      const BodyState& body = st[i];
      const Vec3 x = body.toWorld(m.bodies[i].com);
      const double rx = x.x() - body.p.x(), ry = x.y() - body.p.y(), rz = x.z() - body.p.z();
      const Vec3& w = body.omega;
      out[i] = Vec3(body.v.x() + (w.y() * rz - w.z() * ry), body.v.y() + (w.z() * rx - w.x() * rz),
                    body.v.z() + (w.x() * ry - w.y() * rx));
    }
  }

  // The kinematics the stage's dynamics and body states need, into b.data.
  static void kinematics(Body& b, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    if (b.planar) b.planar->kinematics(q.data(), v.data());
    else if (b.spatial) b.spatial->kinematics(q.data(), v.data());
    else fs::forwardKinematicsForDynamics(b.model, *b.data, q, v);
  }

  // World poses and velocities from the kinematics in b.data.
  static void fillBodyStates(const Body& b, std::vector<BodyState>& out) {
    if (b.planar) {
      const fs::PlanarDynamics& pd = *b.planar;
      for (int i = 0; i < b.model.nBodies; ++i) {
        BodyState& st = out[static_cast<size_t>(i)];
        const fs::PlanarDynamics::Pose x = pd.pose(i);
        st.R << x.c, -x.s, 0.0, x.s, x.c, 0.0, 0.0, 0.0, 1.0;
        st.p = x.p;
        st.omega = Vec3(0.0, 0.0, x.w);
        st.v = x.v;
      }
      return;
    }
    if (b.spatial) {
      for (int i = 0; i < b.model.nBodies; ++i) {
        BodyState& st = out[static_cast<size_t>(i)];
        const fs::SpatialDynamics::Pose x = b.spatial->pose(i);
        st.R = x.R;
        st.p = x.p;
        st.omega = x.omega;
        st.v = x.v;
      }
      return;
    }
    const fs::Data& d = *b.data;
    for (int i = 0; i < b.model.nBodies; ++i) {
      BodyState& st = out[static_cast<size_t>(i)];
      const Mat3& E = d.X_0[i].E;
      // From E, not from st.R just stored (reading it back stalls store forwarding).
      st.R = E.transpose();
      st.p = d.X_0[i].r;
      // E^T w on scalars: the operations and order of Eigen's product, row k of E^T being
      // ((E(0,k) w_0 + E(1,k) w_1) + E(2,k) w_2), without its packing and unpacking.
      const double* e = E.data();  // column-major: E(r, k) = e[3 k + r]
      const double* w = d.v[i].data();
      st.omega = Vec3((e[0] * w[0] + e[1] * w[1]) + e[2] * w[2], (e[3] * w[0] + e[4] * w[1]) + e[5] * w[2],
                      (e[6] * w[0] + e[7] * w[1]) + e[8] * w[2]);
      st.v = Vec3((e[0] * w[3] + e[1] * w[4]) + e[2] * w[5], (e[3] * w[3] + e[4] * w[4]) + e[5] * w[5],
                  (e[6] * w[3] + e[7] * w[4]) + e[8] * w[5]);
    }
  }

  bool rk4_ = true;
  double sleepTime_ = 0.0, sleepSpeed_ = 0.01;
  fs::IntegratorSettings settings_;
  std::vector<Body> bodies_;
  std::vector<SystemStage> stages_;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-featherstone", "0.1.0",
                STUNTMAN_TYPE(Simulator, "featherstone", FeatherstoneSimulator, kParams,
                              "articulated-body dynamics (Featherstone ABA), RK4 or semi-implicit Euler"))
