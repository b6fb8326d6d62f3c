// The controller SDK: goals, output channels, the interface file (P, E, O, bid settings) with its
// errors, the P / E / O checks with their reasons, and the Perlin gaze noise.
#include "stuntman/controller.hpp"
#include "stuntman/model_io.hpp"
#include "stuntman/perlin.hpp"
#include "stuntman/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace stuntman;

namespace {

const ModelDescription& robot() {
  static const ModelDescription m = loadModelFile(std::string(STUNTMAN_SOURCE_DIR) + "/assets/models/robot.yaml");
  return m;
}
const SensorConfig& robotConfig() {
  static const SensorConfig c = SensorConfig::fromModel(robot());
  return c;
}

// A controller whose code hook refuses P while `blocked`, and that declares a value.
class Probe : public Controller {
 public:
  Probe() { counter = declareValue("probe.count"); }
  ControlStatus step(const ControlContext&, ControlOutput&) override { return ControlStatus::Nominal; }
  bool preconditions(const ControlContext&, std::string& why) override {
    if (blocked) why = "blocked by code";
    return !blocked;
  }
  void updateValues(const ControlContext&) override { setValue(counter, count); }
  void phaseTo(const std::string& p, double t) { setPhase(p, t); }
  bool blocked = false;
  double count = 0;
  int counter = -1;
};

SceneError specError(const std::string& yaml) {
  Probe p;
  try {
    p.loadSpec(YAML::Load(yaml), "probe.yaml", robotConfig());
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("loaded without an error: " << yaml);
  return SceneError("");
}

}  // namespace

TEST_CASE("goals parse words and numbers", "[core][controller]") {
  const Goal g = Goal::parse({"walk", "5", "fast"});
  CHECK(g.word == "walk");
  CHECK(g.number(0) == 5.0);
  CHECK(g.number(1, -1.0) == -1.0);  // not numeric
  CHECK(g.number(2, 7.0) == 7.0);    // absent
  CHECK(g.text() == "walk 5 fast");
  CHECK(Goal::parse({"none"}).none());
  CHECK(Goal::parse({}).text() == "none");
  CHECK(std::string(controlStatusName(ControlStatus::Failed)) == "failed");
}

TEST_CASE("the output has one channel per actuated DOF, found by DOF, joint or role", "[core][controller]") {
  ControlOutput out(robot());
  REQUIRE(out.size() == 13);  // 16 DOFs minus the planar root's 3
  CHECK(out[0].name == "waist.flex");
  const int knee = out.find("knee_l.flex");
  REQUIRE(knee >= 0);
  CHECK(out.defaults(static_cast<size_t>(knee)).kp == 700);
  CHECK(out.select("knee_l") == std::vector<int>{knee});
  CHECK(out.select("knee", &robotConfig()).size() == 2);
  CHECK_THROWS_WITH(out.select("kne_l"), Catch::Contains("did you mean 'knee_l'?"));
  // Commands: gains scale the model's, limp turns the servo off, torques are cleared.
  out.scaleGains(static_cast<size_t>(knee), 0.5);
  CHECK(out[static_cast<size_t>(knee)].kp == 350);
  out.addTorque(static_cast<size_t>(knee), 3.0);
  out.limp(static_cast<size_t>(knee));
  CHECK_FALSE(out[static_cast<size_t>(knee)].servo);
  out.clearTorques();
  CHECK(out[static_cast<size_t>(knee)].torque == 0.0);
  out.resetToDefaults(2.0);
  CHECK(out[static_cast<size_t>(knee)].servo);
  CHECK(out[static_cast<size_t>(knee)].kd == 140);
}

TEST_CASE("the interface file gives the bid settings and P, E, O", "[core][controller]") {
  Probe p;
  p.loadSpec(YAML::Load(R"(
priority: 4
autonomous: false
goals: [sit, {word: walk, args: [{name: steps, type: integer}], help: walk N steps}]
on_success: continue
preconditions: [com.speed < 0.3, contact.feet]
expected: preconditions
postconditions: [probe.count > 2]
params: {gain: 2}
)"),
             "probe.yaml", robotConfig());
  const ControllerSpec& s = p.spec();
  CHECK(s.priority == 4);
  CHECK_FALSE(s.autonomous);
  CHECK(s.continueOnSuccess);
  REQUIRE(s.goals.size() == 2);
  CHECK(s.goals[1].word == "walk");
  CHECK(s.goals[1].args[0].type == ArgType::Integer);
  CHECK(s.answers(Goal::parse({"walk", "3"})));
  CHECK_FALSE(s.answers(Goal::parse({"dive"})));
  CHECK(s.expected.size() == 2);  // E = P
  CHECK(s.params["gain"].as<int>() == 2);

  // P, E, O with their reasons, from data and from the code hook.
  World world;
  System system;
  Sensors sensors;
  sensors.comSpeed = 0.1;
  sensors.ground[static_cast<int>(BodyGroup::Feet)].active = true;
  const Goal goal;
  const std::string sup = "sup";
  const ControlContext ctx{world, system, robot(), sensors, robotConfig(), goal, sup, 1.0, 0.5, 0.005, 1};
  std::string why;
  CHECK(p.checkPreconditions(ctx, &why));
  p.blocked = true;
  CHECK_FALSE(p.checkPreconditions(ctx, &why));
  CHECK(why == "P: blocked by code");
  p.blocked = false;
  sensors.comSpeed = 0.5;
  CHECK_FALSE(p.checkExpected(ctx, &why));
  CHECK(why == "E: com.speed < 0.3 (com.speed = 0.5)");
  p.updateValues(ctx);
  CHECK_FALSE(p.checkPostconditions(ctx, &why));
  CHECK(why == "O: probe.count > 2 (probe.count = 0)");
  p.count = 3;
  p.updateValues(ctx);
  CHECK(p.checkPostconditions(ctx, &why));
  CHECK(why == "O: probe.count > 2");
  // The phase reaches the conditions' inputs.
  p.phaseTo("kneel", 0.75);
  const ConditionInputs in = p.conditionInputs(ctx);
  CHECK(in.phase == "kneel");
  CHECK(in.phaseTime == Approx(0.25));
  CHECK(in.time == 0.5);
}

TEST_CASE("interface file errors say where and what", "[core][controller]") {
  SECTION("unknown key") {
    const SceneError e = specError("priority: 3\npreconditons: [contact.feet]\n");
    CHECK(e.where().line == 2);
    CHECK_THAT(e.what(), Catch::Contains("unknown key 'preconditons', did you mean 'preconditions'?"));
  }
  SECTION("priority range") {
    CHECK_THAT(specError("priority: 10\n").what(), Catch::Contains("priority in [0, 10)"));
  }
  SECTION("a voluntary controller without goals") {
    CHECK_THAT(specError("autonomous: false\n").what(), Catch::Contains("needs 'goals'"));
  }
  SECTION("a bad goal word") {
    CHECK_THAT(specError("goals: [none]\n").what(), Catch::Contains("a goal word is one word"));
    CHECK_THAT(specError("goals: [{word: walk, args: [{name: n, type: float}]}]\n").what(),
               Catch::Contains("expected an argument type (number, integer, word, rest), found 'float'"));
  }
  SECTION("on_success") {
    CHECK_THAT(specError("on_success: stay\n").what(), Catch::Contains("expected 'end' or 'continue'"));
  }
  SECTION("a bad condition names the file and the line") {
    const SceneError e = specError("priority: 3\npostconditions:\n  - com.speed < 0.05\n  - up.w > 0.7\n");
    CHECK(e.where().file == "probe.yaml");
    CHECK(e.where().line == 4);
    CHECK(e.where().keyPath == "postconditions[1]");
    CHECK_THAT(e.what(), Catch::Contains("unknown sensor 'up.w'"));
  }
}

TEST_CASE("Perlin gaze noise is deterministic, bounded and smooth", "[core][controller][perlin]") {
  const PerlinNoise a(42), b(42), c(43);
  double maxAbs = 0.0, maxJump = 0.0, diff = 0.0;
  double previous = a.fractal(0.0);
  for (int i = 1; i <= 20000; ++i) {
    const double t = i * 0.001;
    const double x = a.fractal(t);
    CHECK(x == b.fractal(t));  // same seed, same signal
    diff = std::max(diff, std::abs(x - c.fractal(t)));
    maxAbs = std::max(maxAbs, std::abs(x));
    maxJump = std::max(maxJump, std::abs(x - previous));
    previous = x;
  }
  CHECK(maxAbs <= 1.0);
  CHECK(maxAbs > 0.2);          // it moves
  CHECK(diff > 0.1);            // another seed, another signal
  CHECK(maxJump < 0.02);        // smooth: no jump over 1 ms at these frequencies
  CHECK(a.noise(3.0) == 0.0);   // zero at the lattice points
  const double r = a.range(1.234, 0.3, -0.15, 0.15);
  CHECK(r >= -0.15);
  CHECK(r <= 0.15);
  CHECK(mixSeed(1, "sup/balance") != mixSeed(1, "sup/default"));
  CHECK(mixSeed(1, "sup/balance") == mixSeed(1, "sup/balance"));
}
