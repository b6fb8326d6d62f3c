// The viewer in a real window under Xvfb: typed console commands, a screenshot that shows the
// character, a clean exit; and the window's picture equal to the offscreen renderer's (one
// drawing path for both).
#include "stuntman/render/offscreen_context.hpp"
#include "stuntman/render/pose_system.hpp"
#include "stuntman/render/renderer.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace stuntman;
using namespace stuntman::render;

namespace {

const std::string kSource = STUNTMAN_SOURCE_DIR;
const std::string kOut = std::string(STUNTMAN_BINARY_DIR) + "/tests/apps/output/viewer";
const std::string kModel = kSource + "/assets/models/robot.yaml";
constexpr int kWidth = 800, kHeight = 500;

struct Run {
  int exitCode = -1;
  std::string output;
};

// Runs the viewer under xvfb-run with a 24-bit screen; stdout and stderr are captured, in a log of
// this process's own (ctest runs the test cases of this file in parallel processes).
Run runViewer(const std::string& arguments) {
  std::filesystem::create_directories(kOut);
  const std::string log = kOut + "/viewer_output_" + std::to_string(getpid()) + ".txt";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x800x24' '" + std::string(STUNTMAN_VIEWER_EXE) + "' " +
                          arguments + " > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  return r;
}

}  // namespace

TEST_CASE("the viewer takes console commands in a window and exits cleanly", "[apps][viewer][xvfb]") {
  REQUIRE(std::system("command -v xvfb-run > /dev/null") == 0);
  const std::string shot = kOut + "/viewer_ui.png";
  std::filesystem::remove(shot);
  const Run r = runViewer("--model '" + kModel + "' --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                          " --commands 'pause;step 10;help;jump 3' --screenshot '" + shot + "' --exit-after-frames 3");
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.output, Catch::Contains("> pause") && Catch::Contains("> step 10") && Catch::Contains("commands:") &&
                           Catch::Contains("screenshot FILE") && Catch::Contains("unknown command 'jump'"));
  // Ten steps of the default 0.5 ms, and nothing more: the world was paused first.
  CHECK_THAT(r.output, Catch::Contains("closed at t = 0.005000 s"));
  REQUIRE(std::filesystem::exists(shot));
  const Image img = readPng(shot);
  CHECK(img.width == kWidth);
  CHECK(img.height == kHeight);
  const RenderOptions defaults;
  const uint8_t sky[3] = {uint8_t(std::lround(defaults.background[0] * 255)),
                          uint8_t(std::lround(defaults.background[1] * 255)),
                          uint8_t(std::lround(defaults.background[2] * 255))};
  const size_t notSky = countPixelsDifferentFrom(img, sky, 6);
  INFO(notSky << " of " << kWidth * kHeight << " pixels differ from the background colour");
  CHECK(notSky > size_t(0.3 * kWidth * kHeight));
}

TEST_CASE("the window shows what the offscreen renderer draws", "[apps][viewer][xvfb]") {
  REQUIRE(std::system("command -v xvfb-run > /dev/null") == 0);
  const std::string shot = kOut + "/viewer_plain.png";
  std::filesystem::remove(shot);
  const Run r = runViewer("--model '" + kModel + "' --no-ui --paused --size " + std::to_string(kWidth) + "x" +
                          std::to_string(kHeight) + " --screenshot '" + shot + "' --exit-after-frames 2");
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  REQUIRE(std::filesystem::exists(shot));
  const Image window = readPng(shot);

  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::getProcAddress());
  auto world = makePoseWorld(kModel);
  const Camera camera = defaultCamera(*world);
  renderer.render(*world, camera, kWidth, kHeight);
  const Image offscreen = renderer.readPixels(kWidth, kHeight);
  World empty;
  empty.init();
  renderer.render(empty, camera, kWidth, kHeight);
  const Image ground = renderer.readPixels(kWidth, kHeight);

  const ImageDifference same = compareImages(window, offscreen);
  INFO("window vs offscreen: mean " << same.meanAbsolute << ", fraction " << same.fractionOver);
  CHECK(same.meanAbsolute < 1.0);
  CHECK(same.fractionOver < 0.003);
  // The character (and its shadow) cover a good part of the picture.
  CHECK(compareImages(window, ground).fractionOver > 0.03);
  if (same.fractionOver >= 0.003) writePng(kOut + "/viewer_vs_offscreen_diff.png", differenceImage(window, offscreen));
}
