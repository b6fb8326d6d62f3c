// Scene files: every error kind names file, line, key path, what was expected and found.
#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>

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

const char* kGood = R"(world:
  timestep: 0.001
  control_step: 0.01
  duration: 1
systems:
  - name: ball
    type: point_mass
    mass: 2
    height: 1
simulators:
  - name: sim
    type: point_mass_rk4
    systems: [ball]
actuators:
  - name: spring
    type: spring
    systems: [ball]
    stiffness: 50
timeline:
  - at: 0.5
    do: "set spring.stiffness 10"
)";

SceneError errorOf(const std::string& text) {
  try {
    loadSceneText(text, "scene.yaml", registry());
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("the scene loaded without an error");
  return SceneError("");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("a good scene loads, resolves names and schedules its timeline", "[core][scene]") {
  auto w = loadSceneText(kGood, "scene.yaml", registry());
  CHECK(w->settings().timestep == Approx(0.001));
  REQUIRE(w->systems().size() == 1);
  CHECK(w->systems()[0]->name() == "ball");
  CHECK(w->simulators()[0]->systems[0] == w->systems()[0].get());
  CHECK(w->actuators()[0]->systems[0] == w->systems()[0].get());
  CHECK(w->timeline().size() == 1);
  CHECK(w->actuators()[0]->params().getDouble("stiffness") == Approx(50));
  w->runUntil(0.6);
  CHECK(w->actuators()[0]->params().getDouble("stiffness") == Approx(10));
}

TEST_CASE("scene errors say where and what", "[core][scene]") {
  SECTION("unknown top-level key") {
    const SceneError e = errorOf(replace(kGood, "actuators:", "actuatrs:"));
    CHECK(e.where().line == 14);
    CHECK_THAT(e.what(), Catch::Contains("unknown key 'actuatrs'") && Catch::Contains("did you mean 'actuators'?"));
  }
  SECTION("typo in a parameter") {
    const SceneError e = errorOf(replace(kGood, "stiffness: 50", "stifness: 50"));
    CHECK(e.where().line == 18);
    CHECK(e.where().column == 5);
    CHECK(e.where().keyPath == "actuators[0].stifness");
    CHECK_THAT(e.what(), Catch::StartsWith("scene.yaml:18:5") && Catch::Contains("did you mean 'stiffness'?"));
  }
  SECTION("typo in a world setting") {
    const SceneError e = errorOf(replace(kGood, "duration: 1", "duraton: 1"));
    CHECK(e.where().line == 4);
    CHECK_THAT(e.what(), Catch::Contains("did you mean 'duration'?"));
  }
  SECTION("wrong value type") {
    const SceneError e = errorOf(replace(kGood, "mass: 2", "mass: heavy"));
    CHECK(e.where().line == 8);
    CHECK_THAT(e.what(), Catch::Contains("expected a number, found 'heavy'"));
  }
  SECTION("out of range") {
    CHECK_THAT(errorOf(replace(kGood, "mass: 2", "mass: -2")).what(), Catch::Contains("found -2"));
  }
  SECTION("unknown type lists the known ones and the folders searched") {
    const SceneError e = errorOf(replace(kGood, "type: spring", "type: sprung"));
    CHECK(e.where().line == 16);
    CHECK_THAT(e.what(), Catch::Contains("unknown actuator type 'sprung', did you mean 'spring'?") &&
                             Catch::Contains("known actuator types: recorder, spring") &&
                             Catch::Contains("plugin folders searched:"));
  }
  SECTION("unknown system name") {
    const SceneError e = errorOf(replace(kGood, "systems: [ball]\nactuators", "systems: [bal]\nactuators"));
    CHECK(e.where().line == 13);
    CHECK_THAT(e.what(), Catch::Contains("no system named 'bal', did you mean 'ball'?"));
  }
  SECTION("duplicate name") {
    CHECK_THAT(errorOf(replace(kGood, "name: spring", "name: ball")).what(), Catch::Contains("'ball' is used twice"));
  }
  SECTION("YAML syntax") {
    const SceneError e = errorOf("world:\n  timestep: [0.001\n");
    CHECK(e.where().line >= 2);
    CHECK_THAT(e.what(), Catch::Contains("YAML syntax error"));
  }
  SECTION("bad timeline command") {
    const SceneError e = errorOf(replace(kGood, "set spring.stiffness 10", "jump 3"));
    CHECK(e.where().line == 21);
    CHECK_THAT(e.what(), Catch::Contains("unknown command 'jump'"));
  }
  SECTION("missing type") {
    CHECK_THAT(errorOf(replace(kGood, "    type: spring\n", "")).what(), Catch::Contains("missing 'type'"));
  }
}
