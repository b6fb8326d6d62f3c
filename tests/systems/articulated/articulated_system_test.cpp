// Both characters as scenes: placed standing, then held by PD servos on penalty ground contact.
// They must come to rest with their contact points neither sinking nor jittering.
#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace stuntman;

namespace {

const Registry& registry() {
  static Registry r = [] {
    Registry reg;
    reg.loadFolders({STUNTMAN_PLUGIN_BUILD_DIR});
    return reg;
  }();
  return r;
}

std::unique_ptr<World> standing(const std::string& model, const std::string& extra = "",
                                const std::string& timestep = "0.0005") {
  const std::string scene = "world: {timestep: " + timestep + ", control_step: 0.005}\n"
                            "systems:\n  - {name: c, type: articulated, model: " +
                            std::string(STUNTMAN_SOURCE_DIR) + "/assets/models/" + model + extra +
                            "}\n"
                            "geometries: [{name: ground, type: plane}]\n"
                            "simulators: [{name: sim, type: featherstone, systems: [c]}]\n"
                            "actuators:\n"
                            "  - {name: contact, type: ground_contact, systems: [c], damping: 1000}\n"
                            "  - {name: hold, type: pd_hold, systems: [c]}\n";
  return loadSceneText(scene, "standing.yaml", registry());
}

// Lowest contact point height (m) and largest contact point speed (m/s) of the committed state.
std::pair<double, double> contactPointStats(const System& s) {
  double lowest = 1e9, fastest = 0;
  const ModelDescription& m = *s.model();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    for (const auto& cp : m.bodies[b].contactPoints) {
      const Vec3 p = s.bodies[b].toWorld(cp.position);
      lowest = std::min(lowest, p.y());
      fastest = std::max(fastest, s.bodies[b].pointVelocity(p).norm());
    }
  }
  return {lowest, fastest};
}

}  // namespace

TEST_CASE("a character is placed standing with its soles on the ground", "[systems][articulated]") {
  for (const char* model : {"robot.yaml", "skeleton.yaml"}) {
    auto w = standing(model);
    const System& s = *w->systems()[0];
    CHECK(contactPointStats(s).first == Approx(0.0).margin(1e-9));
    CHECK(s.v.norm() == 0.0);
  }
}

TEST_CASE("scene placement: position, rotation, velocity and pose reach the state", "[systems][articulated]") {
  auto w = standing("robot.yaml", ", position: [1, 1.2, 0], rotation: [0, 0, 0.3], velocity: [0.5, 0, 0], "
                                  "pose: {knee_l.flex: 0.4}");
  const System& s = *w->systems()[0];
  CHECK(s.q[0] == Approx(1.0));
  CHECK(s.q[1] == Approx(1.2));
  CHECK(s.q[2] == Approx(0.3));
  CHECK(s.v[0] == Approx(0.5));
  CHECK(s.bodies[0].p.x() == Approx(1.0));
  CHECK_THROWS_WITH(standing("robot.yaml", ", pose: {knee_left: 0.4}"), Catch::Contains("no rotational or sliding DOF 'knee_left'"));
}


TEST_CASE("the robot under PD hold comes to rest without sinking or jittering", "[systems][articulated]") {
  // A PD hold is no balance controller: the puppet may topple (an inverted pendulum on stiff
  // joints), but wherever it ends it must rest on its contact points, not sink or jitter. Rest
  // means contact points slower than 2 cm/s, at the default 0.5 ms step. (The skeleton's falls are
  // the cases below.)
  auto w = standing("robot.yaml");
  const System& s = *w->systems()[0];
  REQUIRE(w->runUntil(7.0) == StepStatus::Ok);
  // Over the last second: no point deeper than 1 cm (the whole weight on one point of
  // k = 1e5 N/m would sink M g / k = 8.8 mm) and every point still (no jitter).
  double lowest = 1e9, fastest = 0;
  while (w->time() < 8.0 - 1e-9) {
    w->step();
    const auto [low, fast] = contactPointStats(s);
    lowest = std::min(lowest, low);
    fastest = std::max(fastest, fast);
  }
  CHECK(lowest > -0.01);
  CHECK(fastest < 0.02);
  CHECK_FALSE(s.diverged);
  // The contacts carry its weight.
  double fy = 0;
  for (const auto& c : w->contacts()) fy += c.force.y();
  CHECK(fy == Approx(89.57 * 9.81).epsilon(0.01));
}

namespace {

// The skeleton's falls (issue 16, section 1). The held skeleton (a stiff puppet, no balance) starts
// standing and is sent over along one of 8 horizontal directions, every 45 degrees about the
// vertical (0 = forward, +x; 90 = to its right, +z), or not at all (it topples by itself, in the
// push cases), in one of two ways: pushed at the thorax, 300 N for 0.2 s (60 N s, the robot's protective-step pushes),
// or given a root velocity of 0.5 m/s (the whole body slides until its feet catch). Friction 0.4,
// 0.6 or 1.0; the default 0.5 ms RK4 step; the characters' contact damping c_n = 1000 N s/m.
// It must come to rest within 3 s of hitting the ground. The hit is the first contact of a body
// other than the feet; rest is every model contact point slower than 2 cm/s and none deeper than
// 1 cm. The check is on every step (0.5 ms) of the window from hit + 2.5 s to hit + 3.0 s: the
// skeleton is at rest by hit + 2.5 s and still at rest at hit + 3.0 s. `settled` (the last step
// before hit + 3 s that was not at rest) is in the message; measured 0.56-1.27 s after the hit.
// (Until the ankle gains were scaled to the 1.3 kg feet, FOOT_SCALED_DOFS in make_characters.py,
// issue 5, the toppled feet flailed here at 13-15 rad/s; docs/contact.md has the limits found
// beyond these falls.)
constexpr double kRestSpeed = 0.02;   // m/s
constexpr double kRestDepth = -0.01;  // m, lowest contact point
constexpr double kWindowStart = 2.5;  // s after the hit
constexpr double kWindowEnd = 3.0;    // s after the hit

enum class Start { Push, Velocity };

struct Fall {
  StepStatus status = StepStatus::Ok;
  bool diverged = false;
  double hit = -1.0;      // s, first contact of a non-foot body
  std::string hitBody;    // the body that touched first
  double settled = -1.0;  // s, the last step before hit + 3 s that was not at rest
  double fastest = 0.0;   // m/s, largest contact point speed in the window
  double lowest = 1e9;    // m, lowest contact point in the window
  double weight = 0.0;    // N, vertical contact force at the end
};

// The held skeleton sent over along `directionDeg` (< 0: left to topple by itself) on friction mu.
Fall fall(double mu, Start start, int directionDeg) {
  const double a = directionDeg * 3.14159265358979323846 / 180.0;
  const double cx = std::cos(a), cz = std::sin(a);
  std::string velocity, timeline;
  if (directionDeg >= 0 && start == Start::Velocity)
    velocity = ", velocity: [" + std::to_string(0.5 * cx) + ", 0, " + std::to_string(0.5 * cz) + "]";
  if (directionDeg >= 0 && start == Start::Push)
    timeline = "timeline: [{at: 0, do: \"push thorax " + std::to_string(300 * cx) + " 0 " +
               std::to_string(300 * cz) + " 0.2\"}]\n";
  const std::string scene = "world: {timestep: 0.0005, control_step: 0.005}\n"
                            "systems:\n  - {name: c, type: articulated, model: " +
                            std::string(STUNTMAN_SOURCE_DIR) + "/assets/models/skeleton.yaml" + velocity +
                            "}\n"
                            "geometries: [{name: ground, type: plane}]\n"
                            "simulators: [{name: sim, type: featherstone, systems: [c], integrator: rk4}]\n"
                            "actuators:\n"
                            "  - {name: contact, type: ground_contact, systems: [c], damping: 1000, friction: " +
                            std::to_string(mu) +
                            "}\n"
                            "  - {name: hold, type: pd_hold, systems: [c]}\n"
                            "  - {name: push, type: push}\n" +
                            timeline;
  auto w = loadSceneText(scene, "skeleton_fall.yaml", registry());
  const System& s = *w->systems()[0];
  const ModelDescription& m = *s.model();
  Fall f;
  // Until the first contact of a body that is not a foot (it must fall within 4 s).
  while (f.hit < 0 && w->time() < 4.0 && f.status == StepStatus::Ok) {
    f.status = w->step();
    for (const auto& c : w->contacts()) {
      if (c.system != &s || m.bodies[c.body].name.rfind("foot_", 0) == 0) continue;
      f.hit = w->time();
      f.hitBody = m.bodies[c.body].name;
      break;
    }
  }
  if (f.hit < 0) return f;
  // Then every step to hit + 3 s: the last step not at rest, and the worst of the window.
  while (w->time() < f.hit + kWindowEnd - 1e-9 && f.status == StepStatus::Ok) {
    f.status = w->step();
    const auto [low, fast] = contactPointStats(s);
    if (fast >= kRestSpeed || low <= kRestDepth) f.settled = w->time();
    if (w->time() >= f.hit + kWindowStart - 1e-9) {
      f.fastest = std::max(f.fastest, fast);
      f.lowest = std::min(f.lowest, low);
    }
  }
  f.diverged = s.diverged;
  for (const auto& c : w->contacts()) f.weight += c.force.y();
  return f;
}

void checkFallsComeToRest(double mu, Start start) {
  for (const int direction : {-1, 0, 45, 90, 135, 180, 225, 270, 315}) {
    if (direction < 0 && start == Start::Velocity) continue;  // the same unperturbed topple
    const Fall f = fall(mu, start, direction);
    INFO("friction " << mu << (start == Start::Push ? ", pushed " : ", root velocity ")
                     << (direction < 0 ? std::string("none") : std::to_string(direction) + " deg") << ": hit at "
                     << f.hit << " s (" << f.hitBody << "), at rest " << f.settled - f.hit
                     << " s after it; in the window: fastest point " << f.fastest << " m/s, lowest " << f.lowest
                     << " m; weight carried " << f.weight << " N");
    REQUIRE(f.status == StepStatus::Ok);
    CHECK_FALSE(f.diverged);
    REQUIRE(f.hit > 0);
    CHECK(f.fastest < kRestSpeed);
    CHECK(f.lowest > kRestDepth);
    // The contacts carry its weight.
    CHECK(f.weight == Approx(89.57 * 9.81).epsilon(0.01));
  }
}

}  // namespace

// One case per friction and start, so that ctest runs them as six tests (in parallel with -j).
TEST_CASE("the held skeleton comes to rest after a push, friction 0.4", "[systems][articulated][rest]") {
  checkFallsComeToRest(0.4, Start::Push);
}

TEST_CASE("the held skeleton comes to rest after a push, friction 0.6", "[systems][articulated][rest]") {
  checkFallsComeToRest(0.6, Start::Push);
}

TEST_CASE("the held skeleton comes to rest after a push, friction 1.0", "[systems][articulated][rest]") {
  checkFallsComeToRest(1.0, Start::Push);
}

TEST_CASE("the held skeleton comes to rest after a sliding start, friction 0.4", "[systems][articulated][rest]") {
  checkFallsComeToRest(0.4, Start::Velocity);
}

TEST_CASE("the held skeleton comes to rest after a sliding start, friction 0.6", "[systems][articulated][rest]") {
  checkFallsComeToRest(0.6, Start::Velocity);
}

TEST_CASE("the held skeleton comes to rest after a sliding start, friction 1.0", "[systems][articulated][rest]") {
  checkFallsComeToRest(1.0, Start::Velocity);
}
