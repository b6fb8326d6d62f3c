// `stuntman run` and `stuntman check`.
#include "cli.hpp"

#include "stuntman/scene.hpp"

#include <unistd.h>

#ifdef STUNTMAN_WITH_VIEWER
#include "stuntman/capture/run_recorder.hpp"
#endif

#include <chrono>
#include <cstdio>
#include <iostream>

namespace stuntman::cli {

namespace {

struct Loaded {
  Registry registry;
  std::unique_ptr<World> world;
};

std::unique_ptr<Loaded> load(const std::string& scene, const SceneOptions& options) {
  auto l = std::make_unique<Loaded>();
  loadScenePlugins(l->registry, scene);
  l->world = loadScene(scene, l->registry, options);
  return l;
}

void printEntry(const LogEntry& e) {
  std::printf("%9.3f  %-10s %-14s %s\n", e.time, e.category.c_str(), e.source.c_str(), e.text.c_str());
}

}  // namespace

int checkCommand(const Args& args) {
  const Args pos = positionals(args, {});
  if (pos.size() != 1) throw Error("usage: stuntman check SCENE");
  auto l = load(pos[0], {});
  const World& w = *l->world;
  std::printf("%s: ok — %zu systems, %zu geometries, %zu simulators, %zu actuators, %zu timeline events; "
              "timestep %g s, control step %g s, duration %g s\n",
              pos[0].c_str(), w.systems().size(), w.geometries().size(), w.simulators().size(), w.actuators().size(),
              w.timeline().size(), w.settings().timestep, w.settings().controlStep, w.settings().duration);
  return 0;
}

int runCommand(const Args& args) {
  std::vector<std::string> valued = {"--duration", "--seed", "--timeline"};
#ifdef STUNTMAN_WITH_VIEWER
  valued.insert(valued.end(), capture::captureValueOptions().begin(), capture::captureValueOptions().end());
#endif
  const Args pos = positionals(args, valued);
  if (pos.size() != 1) throw Error("usage: stuntman run SCENE [--duration S] [--seed N] [--quiet] ...");
  SceneOptions options;
  std::string value;
  if (option(args, "--duration", value)) {
    options.overrideDuration = true;
    options.duration = std::stod(value);
  }
  if (option(args, "--seed", value)) {
    options.overrideSeed = true;
    options.seed = std::stoull(value);
  }
  const bool quiet = flag(args, "--quiet");
  auto l = load(pos[0], options);
  World& world = *l->world;
  const bool tty = isatty(STDOUT_FILENO) && !quiet;
  const double duration = world.settings().duration;

  // Log lines as they come; on a terminal they print above the progress bar.
  world.onLog = [&](const LogEntry& e) {
    if (quiet && e.category != "error") return;
    if (tty) std::printf("\r\033[K");
    printEntry(e);
  };
#ifdef STUNTMAN_WITH_VIEWER
  std::unique_ptr<capture::RunRecorder> recorder;
  if (const capture::CaptureOptions wanted = capture::parseCaptureOptions(args); wanted.any())
    recorder = std::make_unique<capture::RunRecorder>(world, wanted);
  if (recorder) recorder->frame();  // t = 0
#endif
  double lastReport = -1;
  auto progress = [&](double t) {
#ifdef STUNTMAN_WITH_VIEWER
    if (recorder) recorder->frame();
#endif
    if (tty) {
      const int width = 40;
      const int filled = static_cast<int>(width * t / std::max(duration, 1e-9));
      std::printf("\r[%-*s] %6.2f / %.2f s", width, std::string(static_cast<size_t>(std::min(filled, width)), '#').c_str(),
                  t, duration);
      std::fflush(stdout);
    } else if (!quiet && t - lastReport >= std::max(1.0, duration / 10) - 1e-9) {
      std::printf("progress %.2f / %.2f s\n", t, duration);
      lastReport = t;
    }
  };
  const auto start = std::chrono::steady_clock::now();
  const StepStatus status = world.runUntil(duration, progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (tty) std::printf("\r\033[K");
#ifdef STUNTMAN_WITH_VIEWER
  if (recorder) recorder->finish();
#endif
  std::string timelineFile;
  if (option(args, "--timeline", timelineFile)) {
    if (!world.commands().find("timeline"))
      throw Error("--timeline: this scene has no supervisor (the `timeline` command comes with it)");
    world.execute("timeline " + timelineFile);
  }
  std::printf("simulated %.3f s in %.3f s wall (%.1fx real time), %llu steps, state hash %016llx\n", world.time(), wall,
              wall > 0 ? world.time() / wall : 0.0, static_cast<unsigned long long>(world.stepCount()),
              static_cast<unsigned long long>(world.stateHash()));
  if (flag(args, "--final-state")) {
    for (const auto& sys : world.systems()) {
      std::printf("state %s q = [", sys->name().c_str());
      for (Eigen::Index i = 0; i < sys->q.size(); ++i) std::printf("%s%.9g", i ? ", " : "", sys->q[i]);
      std::printf("] v = [");
      for (Eigen::Index i = 0; i < sys->v.size(); ++i) std::printf("%s%.9g", i ? ", " : "", sys->v[i]);
      std::printf("]\n");
    }
  }
  if (status != StepStatus::Ok) {
    std::fprintf(stderr, "stuntman run: a system diverged (see the log above)\n");
    return 3;
  }
  return 0;
}

}  // namespace stuntman::cli
