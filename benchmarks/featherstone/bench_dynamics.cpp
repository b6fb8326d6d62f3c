// bench_dynamics: our ABA, RNEA, CRBA, forward kinematics and RK4 step on the 16-DOF planar robot
// and the 37-DOF skeleton, against the same trees in DART and Bullet timed in the same run.
//
// Each case reports the fastest of several repetitions in CPU time (the machine is shared; every
// case alternates between two configurations so that no engine can serve a cached result), and
// the run ends
// with one line per comparison:  <algorithm> <tree> vs <peer>: ours <us>  peer <us>  ratio <x>.
// Google Benchmark flags work as usual (--benchmark_filter=aba, --benchmark_min_time=...).
#include "peers.hpp"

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

void registerOurs(const std::string& tree, const ModelDescription& d) {
  auto s = std::make_shared<Ours>(d);
  bestOf(benchmark::RegisterBenchmark(("aba/" + tree + "/ours").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) {
      aba(s->model, s->data, s->nextQ(), s->v, s->tau, nullptr, s->qdd);
      benchmark::DoNotOptimize(s->qdd.data());
    }
  }));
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
  }
  benchmark::Initialize(&argc, argv);
  BestOfReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\n%-10s %-11s %-7s %12s %12s %8s\n", "algorithm", "tree", "peer", "ours_us", "peer_us", "ratio");
  for (const auto& [name, ours] : reporter.best) {
    const std::string suffix = "/ours";
    if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string stem = name.substr(0, name.size() - suffix.size());
    const std::string algorithm = stem.substr(0, stem.find('/')), tree = stem.substr(stem.find('/') + 1);
    bool any = false;
    for (const char* peer : {"dart", "bullet"}) {
      const auto it = reporter.best.find(stem + "/" + peer);
      if (it == reporter.best.end()) continue;
      any = true;
      std::printf("%-10s %-11s %-7s ours %8.3f us  peer %8.3f us  ratio %6.3f\n", algorithm.c_str(), tree.c_str(), peer,
                  ours, it->second, ours / it->second);
    }
    if (!any) std::printf("%-10s %-11s %-7s ours %8.3f us\n", algorithm.c_str(), tree.c_str(), "-", ours);
  }
  return 0;
}
