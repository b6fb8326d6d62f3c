// Both characters as scenes: placed standing, then held by PD servos on penalty ground contact.
// They must come to rest with their contact points neither sinking nor jittering.
#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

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

TEST_CASE("each character under PD hold comes to rest without sinking or jittering", "[systems][articulated]") {
  // A PD hold is no balance controller: the puppet may topple (an inverted pendulum on stiff
  // joints), but wherever it ends it must rest on its contact points, not sink or jitter. Rest
  // means contact points slower than 2 cm/s, both characters at the default 0.5 ms step. Until
  // the skeleton's ankle gains were scaled to its 1.3 kg feet (make_characters.py,
  // FOOT_SCALED_DOFS; issue 5) its toppled feet flailed here at 13-15 rad/s (contact points at
  // 3.8 m/s): kd = 50 on the foot's 0.0031 kg m^2 roll inertia is kd h / I = 8, beyond RK4's 2.785.
  // The pushed cases end prone and on the side, where the toe and the sole's edge add their
  // contact damping to the same light foot (prone, the ankle flexion's kd = 50 left it at 1.8 rad/s).
  struct Case {
    const char* model;
    const char* extra;
  };
  const Case cases[] = {{"robot.yaml", ""},
                        {"skeleton.yaml", ""},
                        {"skeleton.yaml", ", velocity: [0.5, 0, 0]"},
                        {"skeleton.yaml", ", velocity: [0, 0, 0.5]"}};
  for (const auto& [model, extra] : cases) {
    INFO(model << extra);
    auto w = standing(model, extra);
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
}
