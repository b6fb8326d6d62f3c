// Conditions as data: parsed from YAML once, evaluated on known sensor values, refused with the
// file, line, column and the unknown word.
#include "stuntman/conditions.hpp"
#include "stuntman/model_io.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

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

// Known sensor values: a robot standing still and upright, feet down, knees bent by 0.2 rad.
Sensors standing() {
  Sensors s;
  s.comSpeed = 0.2;
  s.com = Vec3(0.05, 1.0, 0.0);
  s.comVelocity = Vec3(0.2, 0.0, 0.0);
  s.comInSupport = true;
  s.up = Vec3(0.0, 0.96, 0.28);
  s.facing = Vec3(0.98, 0.2, 0.0);
  s.ground[static_cast<int>(BodyGroup::Feet)].active = true;
  s.q = Eigen::VectorXd::Zero(robot().positionCount());
  s.q[*robotConfig().dof("knee_l.flex")] = 0.2;
  s.q[*robotConfig().dof("knee_r.flex")] = 0.2;
  s.q[*robotConfig().dof("hip_l.flex")] = -0.3;
  return s;
}

ConditionVocabulary vocabulary() {
  ConditionVocabulary v;
  v.config = &robotConfig();
  v.values = {"steps.done"};
  return v;
}

ConditionList parse(const std::string& yaml) {
  return ConditionList::parse(YAML::Load(yaml), vocabulary(), "ctrl.yaml", "preconditions");
}

bool holds(const std::string& condition, const Sensors& s, ConditionInputs in = {}) {
  ConditionList list;
  list.add(condition, vocabulary());
  in.sensors = &s;
  return list.holds(in);
}

SceneError errorOf(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("parsed without an error: " << yaml);
  return SceneError("");
}

}  // namespace

TEST_CASE("conditions evaluate on known sensor values", "[core][conditions]") {
  const Sensors s = standing();
  CHECK(holds("com.speed < 0.3", s));
  CHECK_FALSE(holds("com.speed < 0.1", s));
  CHECK(holds("com.speed <= 0.2", s));
  CHECK(holds("com.in_support", s));
  CHECK_FALSE(holds("not com.in_support", s));
  CHECK(holds("contact.feet", s));
  CHECK(holds("not contact.hip", s));
  CHECK(holds("up.y > 0.7 and facing.y > -0.5", s));
  CHECK_FALSE(holds("up.y > 0.97", s));
  CHECK(holds("up.y > 0.97 or contact.feet", s));
  CHECK(holds("not (up.y > 0.97 or contact.hip)", s));
  CHECK(holds("-0.5 < facing.y < 0.25", s));
  CHECK_FALSE(holds("-0.5 < facing.y < 0.1", s));
  CHECK(holds("abs(up.z) > 0.2", s));
  CHECK(holds("com.x == 0.05", s));
  CHECK(holds("com.y != 2", s));
  CHECK(holds("true", s));
  CHECK_FALSE(holds("false", s));
  // Posture: (1/n) Σ |q_i − q0_i| over the 5 DOFs of thigh, knee, waist = (0.3 + 0.2 + 0.2) / 5.
  CHECK(holds("posture(thigh, knee, waist) < 0.15", s));
  CHECK_FALSE(holds("posture(thigh, knee, waist) < 0.13", s));
  // With targets q0: knees at 0.2 exactly, thighs 0.3 and 0 away from -0.3 → 0.3 / 4.
  CHECK(holds("posture(thigh=-0.3, knee=0.2) < 0.08", s));
  CHECK_FALSE(holds("posture(thigh=-0.3, knee=0.2) < 0.07", s));
  CHECK(holds("q(knee_l.flex) > 0.19", s));
  CHECK(holds("asymmetry(hip_l, hip_r) > 0.29", s));
  CHECK_FALSE(holds("asymmetry(hip_l, hip_r) > 0.31", s));
}

TEST_CASE("conditions read time, phase, goal arguments and controller values", "[core][conditions]") {
  const Sensors s = standing();
  const double args[] = {30.0};
  const double custom[] = {5.0};
  ConditionInputs in;
  in.time = 3.0;
  in.phaseTime = 0.5;
  in.phase = "kneel";
  in.args = args;
  in.custom = custom;
  CHECK(holds("time < 4", s, in));
  CHECK_FALSE(holds("time < 2", s, in));
  CHECK(holds("phase.time >= 0.5", s, in));
  CHECK(holds("arg1 == 30", s, in));
  CHECK(holds("steps.done >= 5", s, in));
  CHECK(holds("steps.done", s, in));  // a controller value alone: ≠ 0
  // A guard: only in the kneel phase must up.y exceed 0.97.
  CHECK_FALSE(holds("phase == kneel: up.y > 0.97", s, in));
  CHECK(holds("phase == stand: up.y > 0.97", s, in));
  CHECK(holds("phase != stand", s, in));
  // A missing argument is NaN: every comparison with it is false.
  CHECK_FALSE(holds("arg2 < 1", s, in));
  CHECK_FALSE(holds("arg2 >= 1", s, in));
  CHECK_FALSE(holds("arg2 != 1", s, in));
}

TEST_CASE("a condition list reports which condition failed", "[core][conditions]") {
  const ConditionList list = parse("[com.speed < 0.3, com.in_support, 'posture(thigh, knee, waist) < 0.1', contact.feet]");
  REQUIRE(list.size() == 4);
  Sensors s = standing();
  ConditionInputs in;
  in.sensors = &s;
  CHECK(list.firstFailing(in) == 2);
  CHECK(list.explain(2, in) == "posture(thigh, knee, waist) < 0.1 (posture(thigh, knee, waist) = 0.14)");
  s.q.setZero();
  CHECK(list.firstFailing(in) == -1);
  s.comSpeed = 0.41;
  CHECK(list.firstFailing(in) == 0);
  CHECK(list.explain(0, in) == "com.speed < 0.3 (com.speed = 0.41)");
  s.comSpeed = 0.0;
  s.ground[static_cast<int>(BodyGroup::Feet)].active = false;
  CHECK(list.explain(3, in) == "contact.feet (contact.feet = false)");
  // An empty list holds.
  CHECK(ConditionList().holds(in));
}

TEST_CASE("conditions parse from YAML in every form", "[core][conditions]") {
  // An unquoted "A: B" is what YAML makes a mapping of: it is the guard.
  const ConditionList guard = parse("- phase == kneel: up.y > 0.7\n- com.speed < 0.1\n");
  REQUIRE(guard.size() == 2);
  CHECK(guard.text(0) == "phase == kneel: up.y > 0.7");
  // A lone string is a list of one; null is empty.
  CHECK(parse("com.speed < 0.1").size() == 1);
  CHECK(parse("~").empty());
  // Locations: line and key path of each item.
  const ConditionList l = parse("- com.speed < 0.1\n- contact.feet\n");
  CHECK(l.where(1).line == 2);
  CHECK(l.where(1).keyPath == "preconditions[1]");
}

TEST_CASE("a malformed condition is refused with the file, line and unknown word", "[core][conditions]") {
  SECTION("an unknown sensor, with a did-you-mean") {
    const SceneError e = errorOf("- com.speed < 0.3\n- com.sped < 0.3\n");
    CHECK(e.where().file == "ctrl.yaml");
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 3);
    CHECK(e.where().keyPath == "preconditions[1]");
    CHECK_THAT(e.what(), Catch::StartsWith("ctrl.yaml:2:3") &&
                             Catch::Contains("unknown sensor 'com.sped', did you mean 'com.speed'?"));
  }
  SECTION("the column of the word inside the condition") {
    const SceneError e = errorOf("- 'up.y > 0.7 and contct.feet'\n");
    CHECK(e.where().column == 4 + 15);
    CHECK_THAT(e.what(), Catch::Contains("unknown sensor 'contct.feet', did you mean 'contact.feet'?"));
  }
  SECTION("a value used as a flag") {
    CHECK_THAT(errorOf("[com.speed]").what(), Catch::Contains("'com.speed' is a value, not a flag"));
  }
  SECTION("an unknown posture role") {
    CHECK_THAT(errorOf("['posture(thigh, kneee) < 0.1']").what(), Catch::Contains("kneee") && Catch::Contains("did you mean"));
  }
  SECTION("an unknown DOF") {
    CHECK_THAT(errorOf("['q(knee_x.flex) > 0']").what(), Catch::Contains("unknown DOF or joint 'knee_x.flex'"));
  }
  SECTION("an unknown function") {
    CHECK_THAT(errorOf("['postur(thigh) < 0.1']").what(), Catch::Contains("did you mean 'posture'?"));
  }
  SECTION("syntax") {
    CHECK_THAT(errorOf("['com.speed < ']").what(), Catch::Contains("expected a sensor, a number or a function"));
    CHECK_THAT(errorOf("['com.speed < 0.3 0.4']").what(), Catch::Contains("expected the end of the condition"));
    CHECK_THAT(errorOf("['(com.in_support']").what(), Catch::Contains("expected ')'"));
    CHECK_THAT(errorOf("['!com.in_support']").what(), Catch::Contains("write 'not'"));
    CHECK_THAT(errorOf("[{a: [1]}]").what(), Catch::Contains("expected a condition"));
  }
  SECTION("an unknown phase, when the phases are declared") {
    ConditionVocabulary v = vocabulary();
    v.phases = {"kneel", "stand"};
    ConditionList list;
    CHECK_THROWS_WITH(list.add("phase == knel: up.y > 0.7", v), Catch::Contains("did you mean 'kneel'?"));
    CHECK(list.empty());  // a refused item leaves the list unchanged
  }
}
