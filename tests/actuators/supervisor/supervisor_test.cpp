// The supervisor's loop (§2 of The Virtual Stuntman), tested by its outcome on a falling point
// mass with the small controllers of test_controllers.cpp: who wins a bid, when a voluntary
// controller bids, what a failure and an immediate failure do, when the default holds, how a goal
// and its arguments reach a controller, and what the timeline JSON records.
#include "stuntman/scene.hpp"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

using namespace stuntman;
namespace fs = std::filesystem;

namespace {

const Registry& registry() {
  static Registry r = [] {
    Registry reg;
    reg.loadFolders({STUNTMAN_TEST_PLUGIN_DIR, STUNTMAN_PLUGIN_BUILD_DIR});
    return reg;
  }();
  return r;
}

// A folder of controller files for one test, and a scene of a point mass falling from 100 m
// (com.y = 100 − 4.905 t²) supervised by `sup`.
struct Bench {
  explicit Bench(const std::string& name) : dir(fs::path(STUNTMAN_BINARY_DIR) / "test_supervisor" / name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void file(const std::string& name, const std::string& text) const { std::ofstream(dir / name) << text; }
  std::unique_ptr<World> load(const std::string& controllers, const std::string& timeline = "",
                              const std::string& extra = "") const {
    const std::string scene = R"(world: {timestep: 0.001, control_step: 0.01, duration: 2}
systems:
  - {name: ball, type: point_mass, mass: 1, height: 100}
simulators:
  - {name: sim, type: point_mass_rk4, systems: [ball]}
actuators:
  - name: sup
    type: supervisor
    systems: [ball]
    plugin_path: [)" + std::string(STUNTMAN_TEST_CONTROLLER_DIR) + R"(]
    immediate_failure: 0.05
    ban_time: 0.5
)" + extra + "    controllers:\n" + controllers + (timeline.empty() ? "" : "timeline:\n" + timeline);
    return loadSceneText(scene, (dir / "scene.yaml").string(), registry());
  }
  fs::path dir;
};

std::vector<std::string> logOf(const World& w, const std::string& category) {
  std::vector<std::string> out;
  for (const LogEntry& e : w.logEntries())
    if (e.category == category) out.push_back(e.text);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// "from -> to" of every transition, in order.
std::vector<std::string> transitions(const World& w) {
  std::vector<std::string> out;
  for (const std::string& t : logOf(w, "transition")) {
    const size_t colon = t.find(':');
    if (t.find(" -> ") < colon) out.push_back(t.substr(0, colon));
  }
  return out;
}

const char* kAlways = "priority: %\npreconditions: [true]\n";
std::string always(double priority) {
  std::string s = kAlways;
  return s.replace(s.find('%'), 1, std::to_string(priority));
}

}  // namespace

TEST_CASE("the highest bid wins", "[supervisor]") {
  Bench b("highest");
  b.file("a.yaml", always(3));
  b.file("b.yaml", always(7));
  b.file("c.yaml", always(5));
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n"
                  "      - {name: b, type: test_scripted, conditions: b.yaml}\n"
                  "      - {name: c, type: test_scripted, conditions: c.yaml}\n");
  w->runUntil(0.1);
  CHECK(transitions(*w) == std::vector<std::string>{"none -> b"});
  const auto bids = logOf(*w, "bid");
  REQUIRE(!bids.empty());
  CHECK_THAT(bids[0], Catch::Contains("a 3") && Catch::Contains("b 7") && Catch::Contains("c 5") &&
                          Catch::EndsWith("winner: b"));
}

TEST_CASE("a voluntary controller bids only when the goal names it", "[supervisor]") {
  Bench b("voluntary");
  b.file("a.yaml", always(5));
  b.file("walk.yaml", "priority: 1\nautonomous: false\ngoals: [{word: walk, args: [{name: steps, type: integer}]}]\n"
                      "preconditions: [true]\n");
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n"
                  "      - {name: walker, type: test_scripted, conditions: walk.yaml}\n",
                  "  - {at: 0.2, do: \"walk 5\"}\n");
  w->runUntil(0.15);
  CHECK(transitions(*w) == std::vector<std::string>{"none -> a"});
  CHECK_THAT(logOf(*w, "bid")[0], Catch::Contains("walker [voluntary, the goal is 'none']"));
  w->runUntil(0.3);
  CHECK(transitions(*w) == std::vector<std::string>{"none -> a", "a -> walker"});
  // §5.1: the goal-matching controller bids above 10, the rest below.
  CHECK_THAT(logOf(*w, "bid").back(), Catch::Contains("walker 11") && Catch::Contains("a 5"));
  CHECK_THAT(logOf(*w, "transition").back(), Catch::Contains("goal: walk 5"));
}

TEST_CASE("a goal with arguments reaches the controller", "[supervisor]") {
  Bench b("goal_args");
  b.file("walk.yaml", "priority: 1\nautonomous: false\ngoals: [{word: walk, args: [{name: steps, type: integer}]}]\n"
                      "preconditions: [true]\n");
  auto w = b.load("      - {name: walker, type: test_scripted, conditions: walk.yaml, params: {step_period: 0.05}}\n",
                  "  - {at: 0.1, do: \"walk 5\"}\n  - {at: 0.6, do: \"goal walk 2\"}\n");
  w->runUntil(0.5);
  CHECK_THAT(joined(logOf(*w, "test")), Catch::Contains("walker started: goal 'walk 5', steps=5"));
  // One phase per step, then success ends the controller and consumes the goal.
  const std::string phases = joined(logOf(*w, "phase"));
  for (int i = 1; i <= 5; ++i) CHECK_THAT(phases, Catch::Contains("walker: step_" + std::to_string(i)));
  CHECK_THAT(phases, !Catch::Contains("walker: step_6"));
  CHECK_THAT(joined(logOf(*w, "goal")), Catch::Contains("goal 'walk 5' reached by walker; goal: none"));
  CHECK(transitions(*w) == std::vector<std::string>{"none -> default", "default -> walker", "walker -> default"});
  w->runUntil(0.9);
  CHECK_THAT(joined(logOf(*w, "test")), Catch::Contains("walker started: goal 'walk 2', steps=2"));
  // Arguments are checked against the goal's declaration; a refused command changes nothing.
  CHECK_THROWS_WITH(w->execute("walk five"), Catch::Contains("five"));
  CHECK_THROWS_WITH(w->execute("goal walk five"), Catch::Contains("five"));
  CHECK_THROWS_WITH(w->execute("goal wlak"), Catch::Contains("did you mean 'walk'?"));
}

TEST_CASE("a failure starts a new bid", "[supervisor]") {
  Bench b("failure");
  // a holds while the ball is above 99.9 m (until t ≈ 0.143 s); E = P.
  b.file("a.yaml", "priority: 7\npreconditions: [com.y > 99.9]\nexpected: preconditions\n");
  b.file("b.yaml", always(3));
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n"
                  "      - {name: b, type: test_scripted, conditions: b.yaml}\n");
  w->runUntil(0.3);
  CHECK(transitions(*w) == std::vector<std::string>{"none -> a", "a -> b"});
  const std::string last = logOf(*w, "transition").back();
  CHECK_THAT(last, Catch::Contains("a failed (E: com.y > 99.9 (com.y = 99.8"));
  // The new bid says why a is out.
  CHECK_THAT(logOf(*w, "bid").back(), Catch::Contains("a [P: com.y > 99.9") && Catch::EndsWith("winner: b"));
}

TEST_CASE("a controller that fails at once may not bid for a while", "[supervisor]") {
  Bench b("guard");
  b.file("a.yaml", always(7));
  // b gives up every 0.3 s, so bids keep happening.
  b.file("b.yaml", "priority: 3\npreconditions: [true]\nexpected: [time < 0.3]\n");
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml, params: {fail_after: 0}}\n"
                  "      - {name: b, type: test_scripted, conditions: b.yaml}\n");
  w->runUntil(1.0);
  const auto t = transitions(*w);
  // a wins at 0 and fails at once: banned until 0.5 s; b runs 0–0.3, 0.3–0.6; at 0.6 a may bid.
  REQUIRE(t.size() >= 5);
  CHECK(std::vector<std::string>(t.begin(), t.begin() + 5) ==
        std::vector<std::string>{"none -> a", "a -> b", "b -> b", "b -> a", "a -> b"});
  CHECK(std::count(t.begin(), t.end(), "b -> a") == 1);
  const std::string bids = joined(logOf(*w, "bid"));
  CHECK_THAT(bids, Catch::Contains("a failed 0 s after winning: it may not bid until t = 0.5 s"));
  CHECK_THAT(bids, Catch::Contains("a [banned until t = 0.5 s (failed at once)]"));
}

TEST_CASE("the default controller holds when nobody bids", "[supervisor]") {
  Bench b("default");
  b.file("a.yaml", "priority: 5\npreconditions: [com.y > 1000]\n");
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n");
  w->runUntil(0.2);
  CHECK(transitions(*w) == std::vector<std::string>{"none -> default"});
  CHECK_THAT(logOf(*w, "transition")[0], Catch::Contains("nobody bids"));
  CHECK_THAT(logOf(*w, "bid")[0], Catch::Contains("a [P: com.y > 1000 (com.y = 100)]") && Catch::Contains("no bids"));
  // The default (§4.1) sees an upright character.
  CHECK(logOf(*w, "phase") == std::vector<std::string>{"default: upright"});
  // Nobody bidding for the same reasons is one bid in the log, not one per control step.
  CHECK(logOf(*w, "bid").size() == 1);
}

TEST_CASE("a controller's own values and phases are conditions", "[supervisor]") {
  Bench b("values");
  // Succeeds by O once it has taken 3 steps of its own count.
  b.file("a.yaml", "priority: 5\npreconditions: [true]\npostconditions: [test.steps >= 3]\n"
                   "expected: [\"phase == step_9: false\"]\n");
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml, params: {step_period: 0.05}}\n");
  REQUIRE(w);
  w->runUntil(0.2);
  CHECK_THAT(joined(logOf(*w, "transition")), Catch::Contains("a succeeded (O: test.steps >= 3)"));
}

TEST_CASE("the timeline JSON holds each transition with its reason", "[supervisor]") {
  Bench b("timeline");
  b.file("a.yaml", "priority: 7\npreconditions: [com.y > 99.9]\nexpected: preconditions\n");
  b.file("b.yaml", always(3));
  auto w = b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n"
                  "      - {name: b, type: test_scripted, conditions: b.yaml}\n",
                  "  - {at: 0.25, do: \"goal none\"}\n");
  w->runUntil(0.3);
  const fs::path json = b.dir / "timeline.json";
  w->execute("timeline " + json.string());
  const YAML::Node root = YAML::LoadFile(json.string());
  REQUIRE(root["supervisors"].size() == 1);
  const YAML::Node sup = root["supervisors"][0];
  CHECK(sup["supervisor"].as<std::string>() == "sup");
  CHECK(sup["system"].as<std::string>() == "ball");
  const YAML::Node tr = sup["transitions"];
  const auto logged = logOf(*w, "transition");
  REQUIRE(tr.size() == 2);
  REQUIRE(logged.size() == 2);
  for (size_t i = 0; i < tr.size(); ++i) {
    const std::string text = tr[i]["from"].as<std::string>() + " -> " + tr[i]["to"].as<std::string>() + ": " +
                             tr[i]["reason"].as<std::string>();
    CHECK(text == logged[i]);
  }
  CHECK(tr[1]["time"].as<double>() == Approx(0.15).margin(0.011));
  CHECK_THAT(tr[1]["reason"].as<std::string>(), Catch::Contains("a failed (E: com.y > 99.9"));
  // Bids: who bid with what, and why the others were out.
  const YAML::Node bids = sup["bids"];
  REQUIRE(bids.size() >= 2);
  CHECK(bids[0]["winner"].as<std::string>() == "a");
  CHECK(bids[0]["bids"][0]["controller"].as<std::string>() == "a");
  CHECK(bids[0]["bids"][0]["priority"].as<double>() == 7);
  const YAML::Node last = bids[bids.size() - 1];
  CHECK(last["excluded"][0]["controller"].as<std::string>() == "a");
  CHECK_THAT(last["excluded"][0]["why"].as<std::string>(), Catch::StartsWith("P: com.y > 99.9"));
  CHECK(sup["goals"][0]["goal"].as<std::string>() == "none");
}

TEST_CASE("controller set-up errors name the file, the line and the word", "[supervisor]") {
  Bench b("errors");
  SECTION("an unknown sensor in a condition file") {
    b.file("a.yaml", "priority: 5\npreconditions:\n  - com.in_support\n  - com.sped < 0.3\n");
    try {
      b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n");
      FAIL("loaded");
    } catch (const Error& e) {
      CHECK(e.where().file == (b.dir / "a.yaml").string());
      CHECK(e.where().line == 4);
      CHECK(e.where().keyPath == "preconditions[1]");
      CHECK_THAT(e.what(), Catch::Contains("unknown sensor 'com.sped', did you mean 'com.speed'?"));
    }
  }
  SECTION("an unknown controller type") {
    CHECK_THROWS_WITH(b.load("      - {name: a, type: test_scriptd}\n"),
                      Catch::Contains("unknown controller type 'test_scriptd', did you mean 'test_scripted'?"));
  }
  SECTION("an actuator that is not a controller") {
    CHECK_THROWS_WITH(b.load("      - {name: a, type: supervisor}\n"), Catch::Contains("is not a controller"));
  }
  SECTION("a controller built for another API") {
    CHECK_THROWS_WITH(b.load("      - {name: a, type: test_wrong_api}\n"),
                      Catch::Contains("was built for controller API 101") && Catch::Contains("rebuild it"));
  }
  SECTION("a bad parameter in the entry") {
    CHECK_THROWS_WITH(b.load("      - {name: a, type: test_scripted, params: {fail_aftr: 1}}\n"),
                      Catch::Contains("did you mean 'fail_after'?"));
  }
  SECTION("a priority out of range") {
    b.file("a.yaml", "priority: 12\n");
    CHECK_THROWS_WITH(b.load("      - {name: a, type: test_scripted, conditions: a.yaml}\n"),
                      Catch::Contains("priority in [0, 10)"));
  }
}
