// Double-stance-to-crouch (§4.2.11): from split stances (either foot ahead, thighs 0.4 to 0.6 rad
// apart) the controller wins the first bid with contacts, shifts the COM over the front foot,
// brings the back foot beside it and reaches O — both feet down, |q_thigh_l − q_thigh_r| ≤ 0.1,
// the COM in S, |ċ| < 0.1 — within its 6 s; crouch-to-stand then takes over and stands up.
#include "controller_scenario.hpp"

#include "stuntman/world.hpp"

#include <sstream>

using namespace stuntman;
using namespace stuntman::test;

namespace {

// The scene with another split stance: `a` is the front thigh's forward angle (rad, the back
// thigh is a − 0.1 behind, both knees 0.1: the hips are level), `leftAhead` which foot leads.
std::string splitStance(double a, bool leftAhead) {
  std::string s = sceneText("robot_double_stance_to_crouch.yaml");
  const size_t from = s.find("    position: [0, 0.9255, 0]");
  const size_t to = s.find("geometries:");
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  const double height = 0.441 * std::cos(a) + 0.4428 * std::cos(a - 0.1) + 0.0702;
  const char* f = leftAhead ? "l" : "r";
  const char* b = leftAhead ? "r" : "l";
  std::ostringstream pose;
  pose << "    position: [0, " << height << ", 0]\n"
       << "    pose: {hip_" << f << ".flex: " << -a << ", knee_" << f << ".flex: 0.1, ankle_" << f << ".flex: " << -a + 0.1
       << ", hip_" << b << ".flex: " << a - 0.1 << ", knee_" << b << ".flex: 0.1, ankle_" << b << ".flex: " << a << "}\n";
  return s.replace(from, to - from, pose.str());
}

}  // namespace

TEST_CASE("double_stance_to_crouch gathers a split stance into a symmetric crouch", "[controllers][double_stance_to_crouch]") {
  const double a = GENERATE(0.25, 0.3, 0.35);
  const bool leftAhead = GENERATE(true, false);
  auto world = loadSceneText(splitStance(a, leftAhead), STUNTMAN_SOURCE_DIR "/assets/scenes/robot_double_stance_to_crouch.yaml",
                             controllerRegistry());
  REQUIRE(world->runUntil(world->settings().duration) == StepStatus::Ok);
  INFO("front thigh " << a << " rad, " << (leftAhead ? "left" : "right") << " foot ahead\n" << describe(*world));

  const double start = activated(*world, "double_stance_to_crouch");
  REQUIRE(start >= 0.0);
  CHECK(start < 0.05);
  const double done = succeeded(*world, "double_stance_to_crouch");
  REQUIRE(done > start);
  CHECK(done - start < 6.0);
  CHECK(firstLog(*world, "transition", "double_stance_to_crouch failed") < 0);
  // The phases in order, and crouch-to-stand takes over the symmetric crouch.
  const double gather = firstLog(*world, "phase", "double_stance_to_crouch: gather");
  CHECK(gather > start);
  CHECK(firstLog(*world, "phase", "double_stance_to_crouch: settle") > gather);
  CHECK(activated(*world, "crouch_to_stand") == Approx(done));
  CHECK(succeeded(*world, "crouch_to_stand") > done);
}
