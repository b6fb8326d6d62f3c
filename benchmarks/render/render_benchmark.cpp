// The headless renderer's frame time beside the simulation's own cost per frame.
//
//   stuntman_render_benchmark [--frames 60] [--size 1280x720] [--fps 30] [SCENE.yaml | MODEL.yaml ...]
//
// For each input (default: the two character models posed without a simulator, then the robot
// scenes with the featherstone simulator) it reports, per video frame at --fps:
//   render        Renderer::render of the full frame (shadow map + lit pass + overlays), glFinish'ed
//   no shadows    the same without the shadow pass
//   readback      glReadPixels of the frame (what capture adds for PNG or video)
//   simulate      World::runUntil over 1/fps of simulated time (scenes only)
// under OSMesa (llvmpipe), wall-clock medians over --frames frames after two warm-up frames.
#include "stuntman/render/offscreen_context.hpp"
#include "stuntman/render/pose_system.hpp"
#include "stuntman/render/renderer.hpp"
#include "stuntman/scene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace stuntman;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

bool isScene(const std::string& file) {
  // A scene has a systems: section; a model has bodies:.
  FILE* f = std::fopen(file.c_str(), "r");
  if (!f) return false;
  char line[512];
  bool scene = false;
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "systems:", 8) == 0) scene = true;
  std::fclose(f);
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60, width = 1280, height = 720;
  double fps = 30;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--fps" && i + 1 < argc) fps = std::atof(argv[++i]);
    else if (a == "--size" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else inputs.push_back(a);
  }
  const std::string root = STUNTMAN_SOURCE_DIR;
  if (inputs.empty()) {
    inputs.push_back(root + "/assets/models/robot.yaml");
    inputs.push_back(root + "/assets/models/skeleton.yaml");
    for (const char* s : {"assets/scenes/robot_standing.yaml", "tests/apps/data/robot_push.yaml"})
      if (std::filesystem::exists(root + "/" + s)) inputs.push_back(root + "/" + s);
  }

  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each line out as soon as it is measured
  render::OffscreenContext context(width, height);
  render::Renderer renderer(render::OffscreenContext::getProcAddress());
  std::printf("headless renderer at %dx%d, %s\n", width, height, renderer.glVersion().c_str());
  std::printf("per frame at %.0f fps, median of %d frames, ms:\n", fps, frames);
  std::printf("%-34s %8s %11s %9s %9s %12s\n", "scene", "render", "no shadows", "readback", "simulate", "sim/render");

  for (const std::string& input : inputs) {
    Registry registry;
    std::unique_ptr<World> world;
    const bool scene = isScene(input);
    try {
      if (scene) {
        loadScenePlugins(registry, input);
        world = loadScene(input, registry);
      } else {
        world = render::makePoseWorld(input);
      }
    } catch (const std::exception& e) {
      std::printf("%-34s skipped: %s\n", std::filesystem::path(input).filename().c_str(), e.what());
      continue;
    }
    render::Camera camera = render::defaultCamera(*world);
    render::RenderOptions shadows, flat;
    flat.shadows = false;
    std::vector<double> tRender, tFlat, tRead, tSim;
    for (int k = 0; k < frames + 2; ++k) {
      // The simulation's share of one frame: 1/fps of simulated time.
      auto t0 = Clock::now();
      if (scene) world->runUntil(world->time() + 1.0 / fps);
      auto t1 = Clock::now();
      renderer.render(*world, camera, width, height, shadows);
      renderer.readPixels(1, 1);  // finishes the frame
      auto t2 = Clock::now();
      renderer.render(*world, camera, width, height, flat);
      renderer.readPixels(1, 1);
      auto t3 = Clock::now();
      renderer.readPixels(width, height);
      auto t4 = Clock::now();
      if (k < 2) continue;  // warm-up: shader compilation, mesh upload
      tSim.push_back(ms(t0, t1));
      tRender.push_back(ms(t1, t2));
      tFlat.push_back(ms(t2, t3));
      tRead.push_back(ms(t3, t4));
    }
    const std::string name = std::filesystem::path(input).parent_path().filename().string() + "/" +
                             std::filesystem::path(input).filename().string();
    if (scene)
      std::printf("%-34s %8.2f %11.2f %9.2f %9.2f %12.2f\n", name.c_str(), median(tRender), median(tFlat), median(tRead),
                  median(tSim), median(tSim) / std::max(1e-9, median(tRender)));
    else
      std::printf("%-34s %8.2f %11.2f %9.2f %9s %12s\n", name.c_str(), median(tRender), median(tFlat), median(tRead),
                  "-", "-");
    renderer.clearCache();
  }
  return 0;
}
