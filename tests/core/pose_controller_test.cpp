// Pose controllers: a state machine of poses read from YAML steps through its states on time and
// on sensor transitions, writes each state's targets and gains, and ends with a status.
#include "stuntman/model_io.hpp"
#include "stuntman/pose_controller.hpp"
#include "stuntman/world.hpp"

#include <catch2/catch.hpp>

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
ConditionVocabulary vocabulary() {
  ConditionVocabulary v;
  v.config = &robotConfig();
  return v;
}

// A stand-to-sit-like machine: lower for 0.5 s, then sit when the hip touches, fail after 3 s.
const char* kSit = R"(
poses:
  crouch: {thigh: -1.2, knee: 2.0}
states:
  - name: lower
    pose: crouch
    gain_scale: 0.5
    transitions:
      - {after: 0.5}
  - name: reach
    targets: {waist: 0.4}
    gains: {knee: 2}
    limp: [shoulder_l]
    transitions:
      - {when: [contact.hip], to: sit}
      - {after: 3, status: failed}
  - name: sit
    pose: {thigh: -1.5, knee: 1.5}
    transitions:
      - {after: 1, when: com.speed < 0.1, status: succeeded}
)";

PoseMachine load(const std::string& yaml, const ControlOutput& out) {
  PoseMachine m;
  m.load(YAML::Load(yaml), "sit.yaml", vocabulary(), out, &robotConfig());
  return m;
}

SceneError loadError(const std::string& yaml) {
  const ControlOutput out(robot());
  try {
    load(yaml, out);
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("loaded without an error");
  return SceneError("");
}

}  // namespace

TEST_CASE("a pose machine steps through its states on time and on sensors", "[core][pose]") {
  ControlOutput out(robot());
  PoseMachine m = load(kSit, out);
  REQUIRE(m.stateCount() == 3);
  const size_t hipL = static_cast<size_t>(out.find("hip_l.flex")), kneeR = static_cast<size_t>(out.find("knee_r.flex"));
  const size_t waist = static_cast<size_t>(out.find("waist.flex")), shoulder = static_cast<size_t>(out.find("shoulder_l.flex"));

  Sensors s;
  s.comSpeed = 0.5;
  ConditionInputs in;
  in.sensors = &s;

  m.start(0.0, out);
  CHECK(m.currentName() == "lower");
  CHECK(out[hipL].target == -1.2);
  CHECK(out[kneeR].target == 2.0);
  CHECK(out[kneeR].kp == Approx(0.5 * 700));
  // Time transition: still lowering at 0.49 s, reaching at 0.5 s.
  CHECK(m.step(0.49, in, out) == ControlStatus::Nominal);
  CHECK(m.currentName() == "lower");
  CHECK(m.step(0.5, in, out) == ControlStatus::Nominal);
  CHECK(m.currentName() == "reach");
  CHECK(m.lastReason() == "lower -> reach: after 0.5 s");
  // The reach state adds a waist target, doubles the knee gains, lets the left shoulder go, and
  // keeps the crouch targets it does not name.
  CHECK(out[waist].target == 0.4);
  CHECK(out[kneeR].kp == Approx(2 * 700));
  CHECK(out[kneeR].target == 2.0);
  CHECK_FALSE(out[shoulder].servo);
  // Sensor transition: nothing until the hip touches.
  CHECK(m.step(1.0, in, out) == ControlStatus::Nominal);
  CHECK(m.currentName() == "reach");
  s.ground[static_cast<int>(BodyGroup::Hip)].active = true;
  CHECK(m.step(1.2, in, out) == ControlStatus::Nominal);
  CHECK(m.currentName() == "sit");
  CHECK(m.lastReason() == "reach -> sit: when contact.hip");
  CHECK(out[hipL].target == -1.5);
  CHECK(m.enteredAt() == 1.2);
  // Time and sensors together: 1 s in the state and quiet.
  s.comSpeed = 0.05;
  CHECK(m.step(2.1, in, out) == ControlStatus::Nominal);
  CHECK(m.step(2.2, in, out) == ControlStatus::Succeeded);
  CHECK(m.lastReason() == "sit -> succeeded: after 1 s and when com.speed < 0.1");
}

TEST_CASE("a pose machine fails on its time limit", "[core][pose]") {
  ControlOutput out(robot());
  PoseMachine m = load(kSit, out);
  Sensors s;
  ConditionInputs in;
  in.sensors = &s;
  m.start(0.0, out);
  m.step(0.5, in, out);
  REQUIRE(m.currentName() == "reach");
  CHECK(m.step(3.0, in, out) == ControlStatus::Nominal);
  CHECK(m.step(3.5, in, out) == ControlStatus::Failed);
}

TEST_CASE("a pose controller runs its machine and names its phase", "[core][pose]") {
  PoseController c;
  c.loadSpec(YAML::Load(std::string("priority: 2\npreconditions: [true]\n") + kSit), "sit.yaml", robotConfig());
  ControlOutput out(robot());
  World world;
  System system;
  Sensors sensors;
  const Goal goal;
  const std::string sup = "sup";
  const ControlContext ctx0{world, system, robot(), sensors, robotConfig(), goal, sup, 0.0, 0.0, 0.005, 1};
  c.setup(ctx0, out);
  c.beginActivity(0.0);
  c.start(ctx0, out);
  CHECK(c.phase() == "lower");
  const ControlContext ctx1{world, system, robot(), sensors, robotConfig(), goal, sup, 0.6, 0.6, 0.005, 1};
  CHECK(c.step(ctx1, out) == ControlStatus::Nominal);
  CHECK(c.phase() == "reach");
  CHECK(c.phaseStart() == 0.6);
}

TEST_CASE("pose machine errors say where and what", "[core][pose]") {
  CHECK_THAT(loadError("states: [{name: a, pose: {kneee: 1}}]").what(), Catch::Contains("did you mean 'knee"));
  CHECK_THAT(loadError("states: [{name: a, transitions: [{after: 1, to: b}]}]").what(), Catch::Contains("no state named 'b'"));
  CHECK_THAT(loadError("states: [{name: a, pose: crouh}]\nposes: {crouch: {knee: 1}}").what(),
             Catch::Contains("no pose named 'crouh', did you mean 'crouch'?"));
  CHECK_THAT(loadError("states: [{name: a, transitions: [{to: a}]}]").what(), Catch::Contains("needs 'after'"));
  CHECK_THAT(loadError("states: [{name: a, transitions: [{after: 1}]}]").what(), Catch::Contains("last state"));
  CHECK_THAT(loadError("states: [{name: a, transitons: []}]").what(), Catch::Contains("did you mean 'transitions'?"));
  const SceneError e = loadError("states:\n  - name: a\n    transitions:\n      - {when: [contact.hop], to: a}\n");
  CHECK(e.where().line == 4);
  CHECK_THAT(e.what(), Catch::Contains("unknown sensor 'contact.hop', did you mean 'contact.hip'?"));
  CHECK_THAT(loadError("states: []").what(), Catch::Contains("needs a list of 'states'"));
}
