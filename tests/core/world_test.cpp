// The order of the world's hooks, the control rate, per-stage loads, determinism and snapshots.
#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace stuntman;

namespace {
const Registry& registry() {
  static Registry r = [] {
    Registry reg;
    reg.loadFolders({STUNTMAN_TEST_PLUGIN_DIR});
    return reg;
  }();
  return r;
}

std::unique_ptr<World> oscillator(double timestep, double stiffness = 100, double gravity = 0) {
  const std::string scene = "world: {timestep: " + std::to_string(timestep) + ", control_step: " +
                            std::to_string(timestep) + ", gravity: [0, " + std::to_string(gravity) +
                            ", 0]}\n"
                            "systems: [{name: m, type: point_mass, mass: 1, height: 0.1}]\n"
                            "simulators: [{name: sim, type: point_mass_rk4, systems: [m]}]\n"
                            "actuators: [{name: k, type: spring, systems: [m], stiffness: " +
                            std::to_string(stiffness) + "}]\n";
  return loadSceneText(scene, "oscillator.yaml", registry());
}

std::vector<std::string> traces(const World& w) {
  std::vector<std::string> out;
  for (const auto& e : w.logEntries())
    if (e.category == "trace") out.push_back(e.text);
  return out;
}
}  // namespace

TEST_CASE("hooks run in the documented order, actuators at every RK4 stage, control at its rate", "[core][world]") {
  auto w = loadSceneText(R"(world: {timestep: 0.01, control_step: 0.02}
systems: [{name: m, type: point_mass}]
simulators: [{name: sim, type: point_mass_rk4, systems: [m]}]
actuators: [{name: rec, type: recorder, systems: [m]}]
)",
                         "order.yaml", registry());
  w->step();
  w->step();
  const std::vector<std::string> expected = {
      "init",
      "control 0.000000",  "exert 0.000000 first", "exert 0.005000", "exert 0.005000", "exert 0.010000",
      "after 0.010000",
      // no control at t = 0.01: the control step is two time steps
      "exert 0.010000 first", "exert 0.015000", "exert 0.015000", "exert 0.020000", "after 0.020000",
  };
  CHECK(traces(*w) == expected);
  w->step();
  CHECK(traces(*w)[12] == "control 0.020000");
  w.reset();  // shutdown is logged into a world that is going away; destruction must not crash
}

TEST_CASE("per-stage loads make RK4 fourth order on a harmonic oscillator", "[core][world]") {
  // y(t) = 0.1 cos(10 t) for k = 100, m = 1.
  auto error = [](double h) {
    auto w = oscillator(h);
    w->runUntil(1.0);
    return std::abs(w->systems()[0]->q[0] - 0.1 * std::cos(10.0));
  };
  const double e1 = error(0.01), e2 = error(0.005);
  CHECK(e1 < 1e-6);
  CHECK(e1 / e2 == Approx(16).margin(2.5));
}

TEST_CASE("the same scene gives the same state hash, and snapshots restore exactly", "[core][world]") {
  auto a = oscillator(0.001, 100, -9.81), b = oscillator(0.001, 100, -9.81);
  a->runUntil(0.5);
  const WorldSnapshot mid = a->snapshot();
  const uint64_t midHash = a->stateHash();
  b->runUntil(0.5);
  CHECK(a->stateHash() == b->stateHash());
  a->runUntil(1.0);
  const uint64_t endHash = a->stateHash();
  CHECK(endHash != midHash);
  a->restore(mid);
  CHECK(a->stateHash() == midHash);
  CHECK(a->time() == Approx(0.5));
  a->runUntil(1.0);
  CHECK(a->stateHash() == endHash);
}

TEST_CASE("set changes a live parameter, and a bad value changes nothing", "[core][world]") {
  auto w = oscillator(0.001);
  w->execute("set k.stiffness 400");
  CHECK(w->find("k")->params().getDouble("stiffness") == Approx(400));
  CHECK_THROWS_WITH(w->execute("set k.stiffness -3"), Catch::Contains("found -3"));
  CHECK_THROWS_WITH(w->execute("set k.stifness 3"), Catch::Contains("did you mean 'stiffness'"));
  CHECK_THROWS_WITH(w->execute("set nobody.stiffness 3"), Catch::Contains("no object named 'nobody'"));
  CHECK(w->find("k")->params().getDouble("stiffness") == Approx(400));
  // The new stiffness is in force: the period is now 2*pi/20.
  w->runUntil(2 * M_PI / 20);
  CHECK(w->systems()[0]->q[0] == Approx(0.1).margin(1e-6));
}

TEST_CASE("hashDoubles folds negative zero and tells states apart", "[core][world]") {
  const double a[] = {0.0, 1.0}, b[] = {-0.0, 1.0}, c[] = {0.0, 1.0000000001};
  CHECK(hashDoubles(a, 2) == hashDoubles(b, 2));
  CHECK(hashDoubles(a, 2) != hashDoubles(c, 2));
}

// Issue 20: an error thrown inside a plugin while a scene loads must reach the caller as text
// after the world and the registry — and with them the plugin's library — are gone (the plugin's
// copy of the error class's vtable went with it: `stuntman check` crashed at e.what()).
TEST_CASE("an error thrown by a plugin outlives the plugin's library", "[core][world]") {
  std::string message;
  bool sceneError = false;
  try {
    Registry local;
    local.loadFolders({STUNTMAN_TEST_PLUGIN_DIR});
    loadSceneText("world: {timestep: 0.001}\n"
                  "systems: [{name: m, type: point_mass, fail: the plugin says no}]\n",
                  "failing.yaml", local);
  } catch (const SceneError& e) {
    sceneError = true;
    message = e.what();  // the library is unloaded by now
  } catch (const std::exception& e) {
    message = e.what();
  }
  CHECK(sceneError);
  CHECK_THAT(message, Catch::Contains("failing.yaml:2") && Catch::Contains("the plugin says no"));
}
