// bench_dynamics: our ABA, RNEA, CRBA, forward kinematics and RK4 step on the 16-DOF planar robot
// and the 37-DOF skeleton, against the same trees in DART and Bullet timed in the same run.
//
// Each case reports the fastest of several repetitions in CPU time (the machine is shared; every
// case alternates between two configurations so that no engine can serve a cached result), and
// the run ends with one line per comparison:  <algorithm> <tree> <peer> ours <us> peer <us> ratio <x>.
// "contact_step" is a whole RK4 step of the skeleton standing on the ground with our penalty
// contact (actuators/contact/penalty_contact.hpp) at eight foot points, against MuJoCo's Euler
// step with its own contacts at the same points.
// Google Benchmark flags work as usual (--benchmark_filter=aba, --benchmark_min_time=...).
#include "peers.hpp"

#include "penalty_contact.hpp"
#include "stuntman/featherstone/featherstone.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

using namespace stuntman;
using namespace stuntman::fs;
using namespace stuntman::bench;

namespace {

struct Ours {
  Model model;
  Data data;
  Eigen::VectorXd q, v, tau, qdd;
  Eigen::VectorXd qAlt[2];  // every case alternates two configurations, as the peers must
  int flip = 0;
  const Eigen::VectorXd& nextQ() { return qAlt[flip ^= 1]; }
  Rk4Integrator rk4;
  explicit Ours(const ModelDescription& d)
      : model(buildModel(d)), data(model), v(model.nv), tau(model.nv), qdd(model.nv), rk4(model) {
    randomConfiguration(model, 7, q, 0.5);
    randomVector(8, v, 0.5);
    randomVector(9, tau, 5.0);
    randomVector(10, qdd, 0.5);
    qAlt[0] = q;
    qAlt[1] = q;
    qAlt[1].head(3).array() += 1e-3;
  }
};

// Our ground contact, as the ground_contact actuator computes it (point sources, the plane y = 0):
// at every stage a normal spring-damper and an anchor spring limited by the friction cone; after
// the step, on the committed state, touchdown and the stick-slip rule move the anchors.
struct GroundContact {
  struct Slot {
    int body = 0;
    Vec3 local = Vec3::Zero();  // the point in body coordinates
    bool active = false;
    Vec3 anchor = Vec3::Zero();  // world, on the surface
  };
  contact::PenaltyContactSettings settings;
  std::vector<Slot> slots;
  const Vec3 n = Vec3::UnitY();

  GroundContact(const Model& model, const std::vector<FootPoint>& points) {
    for (const FootPoint& p : points) slots.push_back({model.bodyIndex(p.body), p.position, false, Vec3::Zero()});
  }
  void exert(const Data& data, BodyForces& fext) const {
    for (const Slot& s : slots) {
      const Vec3 p = pointPosition(data, s.body, s.local);
      const double depth = -p.y();
      if (depth <= 0.0) continue;
      const Vec3 v = pointVelocity(data, s.body, s.local);
      const double vn = v.dot(n);
      const double fn = contact::normalForce(settings, depth, vn);
      const Vec3 elongation = s.active ? contact::tangential(p - s.anchor, n) : Vec3::Zero();
      const contact::FrictionForce ft = contact::frictionForce(settings, elongation, v - vn * n, fn);
      addWorldForceAtPoint(fext, s.body, fn * n + ft.force, p);
    }
  }
  void afterStep(const Data& data) {
    for (Slot& s : slots) {
      const Vec3 p = pointPosition(data, s.body, s.local);
      const double depth = -p.y();
      if (depth <= 0.0) {
        s.active = false;
        continue;
      }
      const Vec3 v = pointVelocity(data, s.body, s.local);
      const double vn = v.dot(n);
      const Vec3 vt = v - vn * n;
      Vec3 elongation = s.active ? contact::tangential(p - s.anchor, n) : Vec3::Zero();
      bool sliding = false;
      elongation = contact::slideElongation(settings, elongation, vt, contact::normalForce(settings, depth, vn), sliding);
      s.active = true;
      s.anchor = p + depth * n - elongation;
    }
  }
};

void registerOurs(const std::string& tree, const ModelDescription& d) {
  auto s = std::make_shared<Ours>(d);
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      aba(s->model, s->data, s->nextQ(), s->v, s->tau, nullptr, s->qdd);
      benchmark::DoNotOptimize(s->qdd.data());
    }
  }));
  // The simulator's own pipelines on flat arrays — planar_dynamics.hpp for a planar model,
  // spatial_dynamics.hpp for any other: kinematics and ABA, the same work as aba() above, and
  // compared with the same peers' ABA figures.
  if (s->model.planar) {
    bestOf(benchmark::RegisterBenchmark(("aba_flat/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
      PlanarDynamics planar(s->model);
      for (auto _ : st) {
        planar.kinematics(s->nextQ().data(), s->v.data());
        planar.accelerations(s->tau.data(), nullptr, 6, s->qdd.data());
        benchmark::DoNotOptimize(s->qdd.data());
      }
    }));
  } else {
    bestOf(benchmark::RegisterBenchmark(("aba_flat/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
      SpatialDynamics spatial(s->model);
      for (auto _ : st) {
        spatial.kinematics(s->nextQ().data(), s->v.data());
        spatial.accelerations(s->tau.data(), nullptr, 6, s->qdd.data());
        benchmark::DoNotOptimize(s->qdd.data());
      }
    }));
  }
  bestOf(benchmark::RegisterBenchmark(("rnea/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
    Eigen::VectorXd tau(s->model.nv);
    for (auto _ : st) {
      rnea(s->model, s->data, s->nextQ(), s->v, s->qdd, nullptr, tau);
      benchmark::DoNotOptimize(tau.data());
    }
  }));
  bestOf(benchmark::RegisterBenchmark(("crba/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(crba(s->model, s->data, s->nextQ()).data());
  }));
  bestOf(benchmark::RegisterBenchmark(("fk/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      forwardKinematics(s->model, s->data, s->nextQ(), s->v);
      benchmark::DoNotOptimize(s->data.v.data());
    }
  }));
  // A whole RK4 step: four kinematics + ABA evaluations with a PD servo as the loads.
  bestOf(benchmark::RegisterBenchmark(("rk4_step/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
    Eigen::VectorXd q = s->q, v = s->v;
    const Eigen::VectorXd q0 = s->q, v0 = s->v;
    auto servo = [](double, const Eigen::VectorXd&, const Eigen::VectorXd& vs, const Data&, Eigen::VectorXd& tau,
                    BodyForces&) { tau = -2.0 * vs; };
    int n = 0;
    for (auto _ : st) {
      if (++n == 1000) {  // stay near the benchmark state
        q = q0;
        v = v0;
        n = 0;
      }
      benchmark::DoNotOptimize(s->rk4.step(0.0, 1e-3, q, v, servo).ok());
    }
  }));
  // The skeleton standing on the ground, damped as above: a whole RK4 step (four kinematics +
  // contact + ABA evaluations) and the contact's after-step update on the committed state
  // (one more forwardKinematics), as the world does it. Semi-implicit Euler beside it.
  const std::vector<FootPoint> feet = footPoints(d);
  if (feet.empty() || d.joints[0].type != JointType::Free) return;
  auto contactStep = [s, d, feet](benchmark::State& st, auto& integrator) {
    GroundContact ground(s->model, feet);
    Data committed(s->model);
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(s->model.nq), v0 = Eigen::VectorXd::Zero(s->model.nv);
    q0[1] = standingRootHeight(d) - 1e-3;  // 1 mm into the ground: every point is in contact
    q0[6] = 1.0;                           // identity root orientation (x, y, z, w)
    Eigen::VectorXd q = q0, v = v0;
    auto loads = [&ground](double, const Eigen::VectorXd&, const Eigen::VectorXd& vs, const Data& data,
                           Eigen::VectorXd& tau, BodyForces& fext) {
      tau = -2.0 * vs;
      ground.exert(data, fext);
    };
    int n = 0;
    long contacts = 0;
    for (auto _ : st) {
      if (++n == 200) {  // stay near the standing state (0.1 s: the unactuated skeleton sags)
        q = q0;
        v = v0;
        for (auto& slot : ground.slots) slot.active = false;
        n = 0;
      }
      benchmark::DoNotOptimize(integrator.step(0.0, 5e-4, q, v, loads).ok());
      forwardKinematics(s->model, committed, q, v);
      ground.afterStep(committed);
      for (const auto& slot : ground.slots) contacts += slot.active;
    }
    st.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(st.iterations());
  };
  bestOf(benchmark::RegisterBenchmark(("contact_step/" + tree + "/ours").c_str(),
                                      [s, contactStep](benchmark::State& st) { contactStep(st, s->rk4); }));
  auto euler = std::make_shared<SemiImplicitEulerIntegrator>(s->model);
  bestOf(benchmark::RegisterBenchmark(("contact_euler/" + tree + "/ours").c_str(),
                                      [euler, contactStep](benchmark::State& st) { contactStep(st, *euler); }));
}

// Keeps the fastest repetition of each case, in CPU time: on a loaded machine wall time also
// counts the time other processes hold the core.
class BestOfReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> best;  // case name -> µs

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Aggregate || run.aggregate_name != "min") continue;
      best[run.run_name.function_name] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

namespace stuntman::bench {

std::vector<FootPoint> footPoints(const ModelDescription& d) {
  std::vector<FootPoint> points;
  for (const char* foot : {"foot_l", "foot_r"}) {
    if (d.bodyIndex(foot) < 0) continue;
    // Heel and toe, 4 cm either side of the sole's midline; the sole is 8 cm below the ankle.
    for (const double x : {-0.05, 0.18}) {
      for (const double z : {-0.04, 0.04}) points.push_back({foot, Vec3(x, -0.08, z)});
    }
  }
  return points;
}

double standingRootHeight(const ModelDescription& d) {
  // World poses at zero joint motion with the root at the origin; the lowest foot point sets it.
  std::vector<Quat> R(d.bodies.size());
  std::vector<Vec3> p(d.bodies.size());
  for (std::size_t i = 0; i < d.bodies.size(); ++i) {
    const int parent = d.bodyIndex(d.joints[i].parent);
    const Quat Rp = parent < 0 ? Quat::Identity() : R[parent];
    const Vec3 pp = parent < 0 ? Vec3::Zero() : p[parent];
    p[i] = i == 0 ? Vec3::Zero() : Vec3(pp + Rp * d.joints[i].parentPosition);
    R[i] = i == 0 ? Quat::Identity() : Quat(Rp * d.joints[i].parentRotation);
  }
  double lowest = 0.0;
  for (const FootPoint& f : footPoints(d)) {
    const int b = d.bodyIndex(f.body);
    lowest = std::min(lowest, (p[b] + R[b] * f.position).y());
  }
  return -lowest;
}

}  // namespace stuntman::bench

int main(int argc, char** argv) {
  const std::pair<std::string, ModelDescription> trees[] = {{"planar16", planarRobotDescription()},
                                                            {"skeleton37", skeletonDescription()}};
  for (const auto& [name, d] : trees) {
    registerOurs(name, d);
#ifdef STUNTMAN_BENCH_DART
    registerDart(name, d);
#endif
#ifdef STUNTMAN_BENCH_BULLET
    registerBullet(name, d);
#endif
#ifdef STUNTMAN_BENCH_PINOCCHIO
    registerPinocchio(name, d);
#endif
#ifdef STUNTMAN_BENCH_MUJOCO
    registerMujoco(name, d);
#endif
  }
  benchmark::Initialize(&argc, argv);
  BestOfReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\n%-13s %-11s %-10s %12s %12s %8s\n", "algorithm", "tree", "peer", "ours_us", "peer_us", "ratio");
  for (const auto& [name, ours] : reporter.best) {
    const std::string suffix = "/ours";
    if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string stem = name.substr(0, name.size() - suffix.size());
    const std::string algorithm = stem.substr(0, stem.find('/')), tree = stem.substr(stem.find('/') + 1);
    bool any = false;
    // aba_flat is compared with the peers' ABA.
    const std::string peerStem = algorithm == "aba_flat" ? "aba/" + tree : stem;
    for (const char* peer : {"dart", "bullet", "pinocchio", "pin_world", "pin_sph", "mujoco", "mujoco_rk4"}) {
      const auto it = reporter.best.find(peerStem + "/" + peer);
      if (it == reporter.best.end()) continue;
      any = true;
      std::printf("%-13s %-11s %-10s ours %8.3f us  peer %8.3f us  ratio %6.3f\n", algorithm.c_str(), tree.c_str(), peer,
                  ours, it->second, ours / it->second);
    }
    if (!any) std::printf("%-13s %-11s %-10s ours %8.3f us\n", algorithm.c_str(), tree.c_str(), "-", ours);
  }
  return 0;
}
