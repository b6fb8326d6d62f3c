// Model files: the two characters of the paper, the YAML errors with their lines, URDF round trips.
#include "stuntman/model_io.hpp"

#include "stuntman/error.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

using namespace stuntman;

namespace {

const std::string kModels = std::string(STUNTMAN_SOURCE_DIR) + "/assets/models/";

// A small valid model; the error tests replace one line and expect the error on that line.
const char* kTiny = R"(name: tiny
bodies:
  - name: base
    mass: 2.0
    inertia: [0.1, 0.1, 0.1]
  - name: arm
    mass: 1.0
    com: [0, -0.2, 0]
    inertia: [0.02, 0.001, 0.02]
  - name: hand
    mass: 0.5
    inertia: [0.001, 0.001, 0.001]
    contact_points:
      tip: [0, -0.1, 0]
joints:
  - name: root
    type: free
    child: base
  - name: shoulder
    type: rot2
    parent: base
    child: arm
    position: [0, 0.5, 0]
    axes: [[0, 0, 1], [1, 0, 0]]
    dofs:
      - {name: shoulder.flex, lower: -1, upper: 1}
      - {name: shoulder.abd, lower: -0.5, upper: 2, kp: 100}
  - name: wrist
    type: revolute
    parent: arm
    child: hand
    position: [0, -0.4, 0]
    axis: [0, 0, 1]
groups:
  hands: {bodies: [hand], points: [hand.tip]}
)";

// kTiny with line `line` (1-based) replaced; an empty replacement deletes the line.
std::string withLine(int line, const std::string& replacement) {
  std::istringstream in(kTiny);
  std::string out, l;
  for (int n = 1; std::getline(in, l); ++n) {
    if (n != line) out += l + "\n";
    else if (!replacement.empty()) out += replacement + "\n";
  }
  return out;
}

// Parses `text` and expects a ModelError at `line` whose message contains every fragment.
void expectModelError(const std::string& text, int line, std::initializer_list<std::string> fragments) {
  try {
    parseModelYaml(text, "tiny.yaml");
    FAIL("expected a ModelError");
  } catch (const ModelError& e) {
    INFO(e.what());
    CHECK(e.where().file == "tiny.yaml");
    CHECK(e.where().line == line);
    for (const std::string& f : fragments) CHECK_THAT(e.message(), Catch::Contains(f));
  }
}

const DofDescription& dof(const ModelDescription& m, const std::string& name) {
  for (const auto& j : m.joints)
    for (const auto& d : j.dofs)
      if (d.name == name) return d;
  FAIL("no DOF " << name);
  throw 0;
}

// Compares two models field by field (the URDF round trip must reproduce everything it carries).
void requireSameModel(const ModelDescription& a, const ModelDescription& b) {
  const double tol = 1e-12;
  REQUIRE(a.name == b.name);
  REQUIRE(a.standingRootHeight == Approx(b.standingRootHeight).margin(tol));
  REQUIRE(a.bodies.size() == b.bodies.size());
  REQUIRE(a.joints.size() == b.joints.size());
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    const BodyDescription &x = a.bodies[i], &y = b.bodies[i];
    INFO("body " << x.name);
    REQUIRE(x.name == y.name);
    CHECK(x.mass == Approx(y.mass).margin(tol));
    CHECK((x.com - y.com).norm() < tol);
    CHECK((x.inertia - y.inertia).norm() < tol);
    REQUIRE(x.collision.size() == y.collision.size());
    REQUIRE(x.visual.size() == y.visual.size());
    for (size_t k = 0; k < x.collision.size(); ++k) {
      CHECK(x.collision[k].type == y.collision[k].type);
      CHECK((x.collision[k].position - y.collision[k].position).norm() < 1e-9);
      CHECK(x.collision[k].rotation.angularDistance(y.collision[k].rotation) < 1e-9);
      CHECK(x.collision[k].radius == Approx(y.collision[k].radius));
      CHECK(x.collision[k].length == Approx(y.collision[k].length));
      CHECK((x.collision[k].size - y.collision[k].size).norm() < 1e-12);
    }
    for (size_t k = 0; k < x.visual.size(); ++k) CHECK(x.visual[k].mesh == y.visual[k].mesh);
    REQUIRE(x.contactPoints.size() == y.contactPoints.size());
    for (size_t k = 0; k < x.contactPoints.size(); ++k) {
      CHECK(x.contactPoints[k].name == y.contactPoints[k].name);
      CHECK((x.contactPoints[k].position - y.contactPoints[k].position).norm() < tol);
    }
  }
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const JointDescription &x = a.joints[i], &y = b.joints[i];
    INFO("joint " << x.name);
    REQUIRE(x.name == y.name);
    CHECK(x.type == y.type);
    CHECK(x.parent == y.parent);
    CHECK(x.child == y.child);
    CHECK((x.parentPosition - y.parentPosition).norm() < tol);
    CHECK(x.parentRotation.angularDistance(y.parentRotation) < 1e-9);
    for (int k = 0; k < jointAxisCount(x.type); ++k) CHECK((x.axes[k] - y.axes[k]).norm() < tol);
    REQUIRE(x.dofs.size() == y.dofs.size());
    for (size_t k = 0; k < x.dofs.size(); ++k) {
      CHECK(x.dofs[k].name == y.dofs[k].name);
      CHECK(x.dofs[k].lower == y.dofs[k].lower);
      CHECK(x.dofs[k].upper == y.dofs[k].upper);
      CHECK(x.dofs[k].kp == y.dofs[k].kp);
      CHECK(x.dofs[k].kd == y.dofs[k].kd);
      CHECK(x.dofs[k].torqueLimit == y.dofs[k].torqueLimit);
      CHECK(x.dofs[k].armature == y.dofs[k].armature);
      CHECK(x.dofs[k].rest == y.dofs[k].rest);
    }
  }
  REQUIRE(a.groups.size() == b.groups.size());
  for (size_t i = 0; i < a.groups.size(); ++i) {
    CHECK(a.groups[i].name == b.groups[i].name);
    CHECK(a.groups[i].bodies == b.groups[i].bodies);
    CHECK(a.groups[i].points == b.groups[i].points);
  }
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// The characters

TEST_CASE("the robot is the paper's 16-DOF planar character", "[model]") {
  ModelDescription m = loadModelFile(kModels + "robot.yaml");
  CHECK(m.dofCount() == 16);
  CHECK(m.positionCount() == 16);
  CHECK(m.bodies.size() == 14);
  CHECK(m.joints[0].type == JointType::Planar);
  // Every other joint is a hinge about +-z: motion stays in the x-y plane.
  for (size_t i = 1; i < m.joints.size(); ++i) {
    INFO(m.joints[i].name);
    CHECK(m.joints[i].type == JointType::Revolute);
    CHECK(std::abs(std::abs(m.joints[i].axes[0].z()) - 1.0) < 1e-12);
    // Only the ankles carry an armature (docs/model_format.md: the foot under its toe and heel).
    CHECK((m.joints[i].dofs[0].armature > 0.0) == (m.joints[i].name.rfind("ankle", 0) == 0));
  }
  CHECK_NOTHROW(validateModel(m));
}

TEST_CASE("the skeleton is the paper's 37-DOF character", "[model]") {
  ModelDescription m = loadModelFile(kModels + "skeleton.yaml");
  CHECK(m.dofCount() == 37);
  CHECK(m.positionCount() == 38);  // free root: 3 + quaternion 4
  CHECK(m.bodies.size() == 16);
  CHECK(m.joints[0].type == JointType::Free);
  CHECK(m.dofCount() - 6 == 31);
  CHECK_NOTHROW(validateModel(m));
}

TEST_CASE("both characters weigh 89.57 kg, stand on y = 0 and have the reference COM height", "[model]") {
  for (const char* file : {"robot.yaml", "skeleton.yaml"}) {
    INFO(file);
    ModelDescription m = loadModelFile(kModels + file);
    CHECK(std::abs(m.totalMass() - 89.57) < 1e-6);
    CHECK(m.standingRootHeight == Approx(0.954));  // hip joint centres at 0.530 H (Winter Fig. 4.1)

    StandingPose pose = computeStandingPose(m);
    // Reference section 1b: standing whole-body COM 1.024 m = 0.569 H for this segment table. The
    // test admits +-1 cm for our own choices (hand COM from de Leva, foot COM ahead of the ankle).
    CHECK(pose.com.y() == Approx(1.024).margin(0.01));
    CHECK(std::abs(pose.com.z()) < 1e-12);  // left-right symmetric

    // Soles: every foot contact point at y = 0, everything else above the ground.
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      const BodyDescription& body = m.bodies[b];
      bool foot = body.name.rfind("foot_", 0) == 0;
      for (const auto& c : body.contactPoints) {
        double y = (pose.X_world_body[b] * c.position).y();
        INFO(c.name << " at y = " << y);
        if (foot) CHECK(std::abs(y) < 1e-9);
        else CHECK(y > 0.05);
      }
      // The foot boxes rest flat on the ground.
      if (foot) {
        const ShapeDescription& box = body.collision.at(0);
        double bottom = (pose.X_world_body[b] * box.position).y() - box.size.y() / 2;
        CHECK(std::abs(bottom) < 1e-9);
      }
    }
    CHECK(std::abs(pose.lowestContactHeight) < 1e-9);

    // Every body has a render mesh, and the file exists next to the model.
    for (const BodyDescription& body : m.bodies) {
      REQUIRE(body.visual.size() == 1);
      CHECK(std::filesystem::exists(std::filesystem::path(kModels) / body.visual[0].mesh));
    }

    // The groups the sensors report on.
    for (const char* g : {"feet", "hands", "knees", "elbows", "head", "pelvis", "thighs", "back", "shoulders"}) {
      INFO(g);
      CHECK(m.group(g) != nullptr);
    }
  }
}

TEST_CASE("hip flexion is a negative thigh angle and knee flexion positive", "[model]") {
  for (const char* file : {"robot.yaml", "skeleton.yaml"}) {
    INFO(file);
    ModelDescription m = loadModelFile(kModels + file);
    const JointDescription& hip = m.joints[m.jointIndex("hip_l")];
    const JointDescription& knee = m.joints[m.jointIndex("knee_l")];
    // Thigh -0.5 swings the knee forward (+x, the facing direction).
    Vec3 kneeAt = Eigen::AngleAxisd(-0.5, hip.axes[0]) * knee.parentPosition;
    CHECK(kneeAt.x() > 0.1);
    // Knee +0.5 swings the ankle backwards.
    Vec3 ankle = m.joints[m.jointIndex("ankle_l")].parentPosition;
    CHECK((Eigen::AngleAxisd(0.5, knee.axes[0]) * ankle).x() < -0.1);
    // The paper's postures are inside the limits: sitting (thigh -1.5, knee 1.5), upright 0.
    CHECK(dof(m, "hip_l.flex").lower < -1.5);
    CHECK(dof(m, "knee_l.flex").upper > 1.5);
    CHECK(dof(m, "waist.flex").lower < 0.0);
    CHECK(dof(m, "waist.flex").upper > 0.0);
  }
  // The robot can reach the paper's kneeling posture q0 = (thigh -1.43, knee 2.92).
  ModelDescription robot = loadModelFile(kModels + "robot.yaml");
  CHECK(dof(robot, "knee_r.flex").upper >= 2.92);
  CHECK(dof(robot, "hip_r.flex").lower <= -1.43);
}

TEST_CASE("describeModel summarises a character", "[model]") {
  ModelDescription m = loadModelFile(kModels + "skeleton.yaml");
  std::string text = describeModel(m);
  CHECK_THAT(text, Catch::Contains("37 DOFs"));
  CHECK_THAT(text, Catch::Contains("89.570 kg"));
  CHECK_THAT(text, Catch::Contains("COM height 1.02"));
  CHECK_THAT(text, Catch::Contains("0.954"));
  CHECK_THAT(text, Catch::Contains("hip_l.flex"));
  CHECK_THAT(text, Catch::Contains("[-2.090, 0.350]"));
  // Gains below 10 keep their decimals (the skeleton's ankle inversion servo: kd 1.18).
  CHECK_THAT(text, Catch::Contains("kp 113  kd 1.180"));
}

// ------------------------------------------------------------------------------------------------
// YAML format

TEST_CASE("the tiny model loads, sorted parents first", "[model]") {
  ModelDescription m = parseModelYaml(kTiny, "tiny.yaml");
  REQUIRE(m.bodies.size() == 3);
  CHECK(m.joints[1].type == JointType::Rot2);
  CHECK(m.joints[2].dofs[0].name == "wrist");  // default DOF name of a one-DOF joint
  CHECK(dof(m, "shoulder.abd").kp == 100);
  CHECK(m.bodies[2].contactPoints[0].name == "hand.tip");
  CHECK(m.group("hands")->points == std::vector<std::string>{"hand.tip"});

  ModelDescription shuffled = m;
  std::swap(shuffled.bodies[1], shuffled.bodies[2]);
  std::swap(shuffled.joints[1], shuffled.joints[2]);
  try {
    validateModel(shuffled);
    FAIL("expected a ModelError");
  } catch (const ModelError& e) {
    CHECK_THAT(e.message(), Catch::Contains("parents first"));
  }
  sortModel(shuffled);
  CHECK_NOTHROW(validateModel(shuffled));
  CHECK(shuffled.bodies[1].name == "arm");
}

TEST_CASE("inertia forms: diagonal, full matrix, diagonal with products", "[model]") {
  ModelDescription full = parseModelYaml(withLine(5, "    inertia: [[0.1, 0.01, 0], [0.01, 0.1, 0], [0, 0, 0.1]]"), "t.yaml");
  ModelDescription products = parseModelYaml(withLine(5, "    inertia: {diagonal: [0.1, 0.1, 0.1], products: [0.01, 0, 0]}"), "t.yaml");
  CHECK(full.bodies[0].inertia(0, 1) == 0.01);
  CHECK((full.bodies[0].inertia - products.bodies[0].inertia).norm() == 0.0);
}

TEST_CASE("malformed models fail with specific messages and lines", "[model]") {
  SECTION("negative mass") {
    expectModelError(withLine(4, "    mass: -2.0"), 4, {"mass of body 'base' must be positive", "found -2"});
  }
  SECTION("inertia not positive-definite") {
    expectModelError(withLine(5, "    inertia: [0.1, -0.1, 0.1]"), 5, {"not positive-definite", "principal moments > 0"});
  }
  SECTION("inertia not symmetric") {
    expectModelError(withLine(5, "    inertia: [[0.1, 0.01, 0], [0, 0.1, 0], [0, 0, 0.1]]"), 5, {"not symmetric"});
  }
  SECTION("inertia breaks the triangle inequality") {
    expectModelError(withLine(9, "    inertia: [0.01, 0.001, 0.02]"), 9,
                     {"body 'arm'", "triangle inequality", "0.001 + 0.01 < 0.02"});
  }
  SECTION("duplicate body names") {
    expectModelError(withLine(6, "  - name: base"), 6, {"duplicate body name 'base'", "line 3"});
  }
  SECTION("duplicate DOF names") {
    expectModelError(withLine(27, "      - {name: shoulder.flex, lower: -0.5, upper: 2, kp: 100}"), 27,
                     {"duplicate DOF name 'shoulder.flex'"});
  }
  SECTION("two roots") {
    // The second root is the shoulder joint, whose entry starts on line 19.
    expectModelError(withLine(21, "    parent: ~"), 19, {"two root joints, 'root' and 'shoulder'"});
  }
  SECTION("a cycle") {
    expectModelError(withLine(21, "    parent: hand"), 21, {"cycle", "arm -> hand -> arm"});
  }
  SECTION("negative armature") {
    expectModelError(withLine(26, "      - {name: shoulder.flex, lower: -0.5, upper: 2, armature: -0.01}"), 26,
                     {"DOF 'shoulder.flex'", "expected a finite armature >= 0", "found -0.01"});
  }
  SECTION("lower >= upper") {
    expectModelError(withLine(26, "      - {name: shoulder.flex, lower: 1, upper: 1}"), 26,
                     {"DOF 'shoulder.flex'", "expected lower < upper", "lower = 1, upper = 1"});
  }
  SECTION("a group naming a missing body") {
    expectModelError(withLine(35, "  hands: {bodies: [hnd], points: [hand.tip]}"), 35,
                     {"group 'hands' names body 'hnd', which does not exist", "did you mean 'hand'?"});
  }
  SECTION("a group naming a missing contact point") {
    expectModelError(withLine(35, "  hands: {bodies: [hand], points: [hand.tap]}"), 35, {"contact point 'hand.tap'"});
  }
  SECTION("an unknown key, with a suggestion") {
    expectModelError(withLine(7, "    mas: 1.0"), 7, {"unknown key 'mas'", "did you mean 'mass'?"});
  }
  SECTION("an unknown joint type, with a suggestion") {
    expectModelError(withLine(29, "    type: revolut"), 29, {"unknown joint type 'revolut'", "did you mean 'revolute'?"});
  }
  SECTION("wrong axis count") {
    expectModelError(withLine(24, "    axes: [[0, 0, 1]]"), 24, {"a rot2 joint takes 2 axes, found 1"});
  }
  SECTION("an axis on a free joint") {
    expectModelError(withLine(17, "    type: free\n    axis: [1, 0, 0]"), 18, {"a free joint takes 0 axes"});
  }
  SECTION("wrong DOF count") {
    expectModelError(withLine(27, ""), 25, {"a rot2 joint has 2 DOFs", "found 1"});
  }
  SECTION("a parent that does not exist") {
    expectModelError(withLine(21, "    parent: bse"), 21, {"parent body 'bse', which does not exist", "did you mean 'base'?"});
  }
  SECTION("a body moved by two joints") {
    expectModelError(withLine(31, "    child: base"), 31, {"body 'base' is moved by two joints, 'root' and 'wrist'"});
  }
  SECTION("not a number") {
    expectModelError(withLine(4, "    mass: heavy"), 4, {"expected a number, found 'heavy'"});
  }
  SECTION("a YAML syntax error") {
    expectModelError(withLine(4, "    mass: [2.0"), 5, {"YAML syntax error"});
  }
}

TEST_CASE("the unknown-key error points at the key's column", "[model]") {
  try {
    parseModelYaml(withLine(7, "    mas: 1.0"), "tiny.yaml");
    FAIL("expected a ModelError");
  } catch (const ModelError& e) {
    CHECK(e.where().column == 5);
    CHECK(e.where().keyPath == "bodies[1].mas");
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("tiny.yaml:7:5 (bodies[1].mas): unknown key"));
  }
}

TEST_CASE("loadModelFile refuses unknown extensions and missing files", "[model]") {
  CHECK_THROWS_AS(loadModelFile(kModels + "robot.json"), ModelError);
  CHECK_THROWS_WITH(loadModelFile(kModels + "no_such_model.yaml"), Catch::Contains("cannot open model file"));
}

// ------------------------------------------------------------------------------------------------
// URDF

TEST_CASE("URDF export then import reproduces the characters", "[model][urdf]") {
  for (const char* file : std::initializer_list<const char*>{"robot.yaml", "skeleton.yaml", nullptr}) {
    ModelDescription m = file ? loadModelFile(kModels + file) : parseModelYaml(kTiny, "tiny.yaml");
    INFO(m.name);
    std::string urdf = modelToUrdf(m);
    ModelDescription back = parseUrdf(urdf, "exported.urdf");
    requireSameModel(m, back);
    CHECK_NOTHROW(validateModel(back));
    if (m.name == "skeleton") {
      // rot3 and rot2 joints travel as chains of revolute joints through massless links.
      CHECK_THAT(urdf, Catch::Contains("<link name=\"hip_l__dof1\">"));
      CHECK_THAT(urdf, Catch::Contains("<link name=\"hip_l__dof2\">"));
      CHECK_THAT(urdf, Catch::Contains("<joint name=\"ankle_r__dof1\" type=\"revolute\">"));
      CHECK_THAT(urdf, !Catch::Contains("ankle_r__dof2"));
      CHECK(std::abs(back.totalMass() - 89.57) < 1e-6);  // the chain links are not bodies
    }
  }
}

TEST_CASE("writeUrdf keeps mesh paths pointing at the same files", "[model][urdf]") {
  ModelDescription m = loadModelFile(kModels + "robot.yaml");
  std::filesystem::path dir = std::filesystem::path(STUNTMAN_BINARY_DIR) / "model_io_test";
  std::filesystem::create_directories(dir);
  std::string path = (dir / "robot.urdf").string();
  writeUrdf(m, path);
  ModelDescription back = loadModelFile(path);
  CHECK(back.dofCount() == 16);
  const std::string& mesh = back.bodies[0].visual.at(0).mesh;
  CHECK(std::filesystem::exists(dir / mesh));
}

TEST_CASE("a plain URDF without Stuntman extensions imports with a floating base", "[model][urdf]") {
  const char* urdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 0.2" rpy="0 0 1.5707963267948966"/><mass value="1"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <joint name="j1" type="continuous">
    <origin xyz="0 0 0.1"/><parent link="base"/><child link="link1"/><axis xyz="0 1 0"/>
  </joint>
</robot>
)";
  ModelDescription m = parseUrdf(urdf, "arm.urdf");
  REQUIRE(m.joints.size() == 2);
  CHECK(m.joints[0].type == JointType::Free);
  CHECK(m.joints[1].type == JointType::Revolute);
  CHECK(m.joints[1].dofs[0].lower <= -1e9);
  // The inertial frame is rotated 90 degrees about z: Ixx and Iyy swap.
  CHECK(m.bodies[1].inertia(0, 0) == Approx(0.01));
  CHECK(m.bodies[1].inertia(1, 1) == Approx(0.02));
  CHECK(m.bodies[1].collision.at(0).type == ShapeType::Capsule);
}

TEST_CASE("URDF errors carry the XML line", "[model][urdf]") {
  const char* urdf = "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial><mass value=\"-1\"/>"
                     "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\"/></inertial>\n  </link>\n"
                     "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n";
  try {
    parseUrdf(urdf, "bad.urdf");
    FAIL("expected a ModelError");
  } catch (const ModelError& e) {
    CHECK(e.where().line == 5);
    CHECK_THAT(e.message(), Catch::Contains("child link 'b' does not exist"));
  }
}
