// Sensors of both characters (assets/models/robot.yaml, skeleton.yaml) in poses the paper's
// controllers test for: standing, one-foot stance, supine, prone, seated on a 40 cm chair.
// Contacts are made by hand at the feet's contact points.
#include "stuntman/model_io.hpp"
#include "stuntman/sensors.hpp"
#include "stuntman/world.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <new>
#include <random>
#include <set>
#include <sstream>

using namespace stuntman;

// Counts heap allocations, to check that SensorState::update does not allocate once warm.
#include "../support/allocation_counter.hpp"

namespace {

const std::string kModels = std::string(STUNTMAN_SOURCE_DIR) + "/assets/models/";
constexpr double kG = 9.81;

const ModelDescription& robot() {
  static const ModelDescription m = loadModelFile(kModels + "robot.yaml");
  return m;
}
const ModelDescription& skeleton() {
  static const ModelDescription m = loadModelFile(kModels + "skeleton.yaml");
  return m;
}

struct Character : System {
  explicit Character(const ModelDescription& m) : description(&m) {
    q = Eigen::VectorXd::Zero(m.positionCount());
    v = Eigen::VectorXd::Zero(m.dofCount());
    if (m.joints[0].type == JointType::Free) q[6] = 1.0;  // identity quaternion (x, y, z, w)
    q[1] = m.standingRootHeight;
    setIdentity(m.name, "test_character");
  }
  const ModelDescription* model() const override { return description; }
  const ModelDescription* description;

  // The root's orientation: the planar pitch, or the free joint's quaternion.
  void setRootRotation(const Quat& r) {
    if (description->joints[0].type == JointType::Planar) {
      const Eigen::AngleAxisd aa(r);
      q[2] = aa.angle() * aa.axis().z();
    } else {
      q.segment<4>(3) = r.coeffs();
    }
  }
  void setDof(const std::string& name, double value) {
    for (size_t j = 0, iq = 0; j < description->joints.size(); ++j) {
      const JointDescription& joint = description->joints[j];
      for (size_t k = 0; k < joint.dofs.size(); ++k)
        if (joint.dofs[k].name == name) {
          q[static_cast<Eigen::Index>(iq + k)] = value;
          return;
        }
      iq += static_cast<size_t>(jointPositionCount(joint.type));
    }
    FAIL("no DOF " << name);
  }
  // Commits body states as a simulator would.
  void commit() { bodies = poseBodies(*description, q, v); }
};

struct NamedGeometry : Geometry {
  explicit NamedGeometry(const std::string& name) { setIdentity(name, "test_geometry"); }
  SurfaceSample sample(const Vec3& p) const override { return {p.y(), Vec3::UnitY(), Vec3(p.x(), 0, p.z())}; }
};

// Ground contact records at the named contact points (body "foot_l", point "foot_l.heel"...),
// each carrying an equal share of `totalForce`.
std::vector<ContactRecord> contactsAt(const Character& c, const std::vector<std::string>& points,
                                      const Vec3& totalForce, const Object* other = nullptr) {
  const ModelDescription& m = *c.description;
  std::vector<ContactRecord> out;
  for (const std::string& name : points) {
    bool found = false;
    for (size_t b = 0; b < m.bodies.size(); ++b)
      for (const ContactPointDescription& cp : m.bodies[b].contactPoints)
        if (cp.name == name) {
          ContactRecord r;
          r.system = &c;
          r.body = static_cast<int>(b);
          r.label = cp.name.c_str();
          r.point = c.bodies[b].toWorld(cp.position);
          r.force = totalForce / static_cast<double>(points.size());
          r.other = other;
          out.push_back(r);
          found = true;
        }
    REQUIRE(found);
  }
  return out;
}

std::vector<std::string> footPoints(const ModelDescription& m, const std::string& foot) {
  std::vector<std::string> names;
  for (const ContactPointDescription& cp : m.bodies[m.bodyIndex(foot)].contactPoints) names.push_back(cp.name);
  return names;
}
std::vector<std::string> feetPoints(const ModelDescription& m) {
  std::vector<std::string> l = footPoints(m, "foot_l"), r = footPoints(m, "foot_r");
  l.insert(l.end(), r.begin(), r.end());
  return l;
}

Sensors sense(const Character& c, const std::vector<ContactRecord>& contacts, double time = 0.0,
              const SensorMapping& mapping = {}) {
  SensorState state(SensorConfig::fromModel(*c.description, mapping));
  state.update(contacts, c, time);
  return state.sensors();
}

// Central difference of a function of the configuration along velocity v: q(±h) integrated on
// the joints' own manifolds (free: p' = R v_lin, Q' = Q exp(ω/2)).
Eigen::VectorXd integrate(const ModelDescription& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double h) {
  Eigen::VectorXd out = q;
  int iq = 0, iv = 0;
  for (const JointDescription& j : m.joints) {
    if (j.type == JointType::Free) {
      const Quat Q = Quat(q.segment<4>(iq + 3)).normalized();
      out.segment<3>(iq) += h * (Q * Vec3(v.segment<3>(iv + 3)));
      const Vec3 w = v.segment<3>(iv);
      const Quat dQ(Eigen::AngleAxisd(h * w.norm(), w.normalized()));
      out.segment<4>(iq + 3) = (Q * dQ).coeffs();
    } else {
      out.segment(iq, jointDofCount(j.type)) += h * v.segment(iv, jointDofCount(j.type));
    }
    iq += jointPositionCount(j.type);
    iv += jointDofCount(j.type);
  }
  return out;
}

}  // namespace

TEST_CASE("poseBodies matches computeStandingPose and hand-computed joint placements", "[sensors]") {
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    Character c(*m);
    c.commit();
    const StandingPose pose = computeStandingPose(*m);
    for (size_t i = 0; i < m->bodies.size(); ++i) {
      CHECK((c.bodies[i].p - pose.X_world_body[i].translation()).norm() < 1e-12);
      CHECK((c.bodies[i].R - pose.X_world_body[i].linear()).norm() < 1e-12);
    }
    CHECK((centreOfMass(*m, c.bodies) - pose.com).norm() < 1e-12);

    // Hip flexion −1.5 (thigh forward), knee +1.5: knee centre in front of the hip at thigh
    // length 0.441 m, ankle straight below the knee (docs: hip flexion negative, knee positive).
    c.setDof("hip_l.flex", -1.5);
    c.setDof("knee_l.flex", 1.5);
    c.commit();
    const Vec3 hip = c.bodies[m->bodyIndex("thigh_l")].p;
    const Vec3 knee = c.bodies[m->bodyIndex("shank_l")].p;
    const Vec3 ankle = c.bodies[m->bodyIndex("foot_l")].p;
    CHECK((knee - hip - Vec3(0.441 * std::sin(1.5), -0.441 * std::cos(1.5), 0)).norm() < 1e-12);
    CHECK((ankle - knee - Vec3(0, -0.4428, 0)).norm() < 1e-12);
  }
}

TEST_CASE("poseBodies velocities match finite differences of the poses", "[sensors]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    Character c(*m);
    for (Eigen::Index i = 0; i < c.v.size(); ++i) c.v[i] = u(rng);
    Eigen::VectorXd q = c.q;
    for (Eigen::Index i = 7; i < q.size(); ++i) q[i] = 0.5 * u(rng);
    if (m->joints[0].type == JointType::Free)
      q.segment<4>(3) = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())).coeffs();
    else
      q[2] = 0.4;
    const double h = 1e-6;
    const std::vector<BodyState> b0 = poseBodies(*m, q, c.v);
    const std::vector<BodyState> bp = poseBodies(*m, integrate(*m, q, c.v, h), {});
    const std::vector<BodyState> bm = poseBodies(*m, integrate(*m, q, c.v, -h), {});
    for (size_t i = 0; i < b0.size(); ++i) {
      const Vec3 vFd = (bp[i].p - bm[i].p) / (2 * h);
      const Mat3 Rdot = (bp[i].R - bm[i].R) / (2 * h);
      const Mat3 W = Rdot * b0[i].R.transpose();  // [ω]×
      const Vec3 wFd(W(2, 1), W(0, 2), W(1, 0));
      CHECK((b0[i].v - vFd).norm() < 1e-6);
      CHECK((b0[i].omega - wFd).norm() < 1e-6);
    }
    // The sensors' ċ is the derivative of c.
    c.q = q;
    const Sensors s = sense(c, {});
    Character cp(*m), cm(*m);
    cp.q = integrate(*m, q, c.v, h);
    cm.q = integrate(*m, q, c.v, -h);
    const Vec3 comFd = (centreOfMass(*m, poseBodies(*m, cp.q)) - centreOfMass(*m, poseBodies(*m, cm.q))) / (2 * h);
    CHECK((s.comVelocity - comFd).norm() < 1e-6);
  }
}

TEST_CASE("standing: COM over S, upright, posture 0, feet in contact", "[sensors]") {
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    INFO(m->name);
    Character c(*m);
    c.commit();
    const double weight = m->totalMass() * kG;
    const Sensors s = sense(c, contactsAt(c, feetPoints(*m), {0, weight, 0}));
    CHECK(s.up.isApprox(Vec3::UnitY(), 1e-12));
    CHECK(s.facing.isApprox(Vec3::UnitX(), 1e-12));
    CHECK(s.comInSupport);
    CHECK(s.comSupportDistance > 0.04);
    // Neutral stance puts c above the ankles, a few cm in front of the heels: inside S but behind
    // the middle half of the foot that S_s keeps.
    CHECK(s.comShrunkDistance < s.comSupportDistance);
    CHECK(s.pelvisInSupport);
    CHECK(s.posture(s.config->posture({{"thigh", 0}, {"knee", 0}, {"waist", 0}})) == Approx(0.0).margin(1e-15));
    CHECK(s.value("posture(thigh, knee, waist)") == Approx(0.0).margin(1e-15));
    CHECK(s.flag("contact.feet"));
    CHECK(s.flag("contact.both_feet"));
    CHECK_FALSE(s.flag("contact.hip"));
    CHECK_FALSE(s.flag("contact.hands"));
    CHECK(s.value("contact.feet.force.y") == Approx(weight));
    CHECK(s.value("contact.left_foot.force.y") == Approx(weight / 2));
    CHECK(s.value("com.speed") == 0.0);
    CHECK(s.legAsymmetry == 0.0);
    // The robot's feet project onto its sagittal line (a segment along x), the skeleton's make a
    // rectangle; S_s keeps half of the heel-to-toe length.
    const double footLength = 0.21888 + 0.05472;
    if (m == &robot()) {
      CHECK(s.support.shape() == SupportPolygon::Shape::Segment);
      CHECK(s.comSupportDistance == Approx(std::min(s.com.x() + 0.05472, 0.21888 - s.com.x())));
    } else {
      CHECK(s.support.vertices().size() == 4);
      CHECK(s.support.area() == Approx(footLength * (0.18 + 0.099)));
    }
    CHECK(s.value("support.length") == Approx(footLength));
    CHECK(s.supportShrunk.extent({1, 0}) == Approx(0.5 * footLength));
  }
}

TEST_CASE("one-foot stance: the planar robot stays balanced on its line, the skeleton does not", "[sensors]") {
  {
    Character c(robot());
    c.commit();
    const Sensors s = sense(c, contactsAt(c, footPoints(robot(), "foot_l"), {0, 800, 0}));
    CHECK(s.flag("contact.left_foot"));
    CHECK_FALSE(s.flag("contact.right_foot"));
    CHECK_FALSE(s.flag("contact.both_feet"));
    CHECK(s.comInSupport);
  }
  {
    Character c(skeleton());
    c.commit();
    const Sensors s = sense(c, contactsAt(c, footPoints(skeleton(), "foot_l"), {0, 800, 0}));
    CHECK_FALSE(s.comInSupport);
    // The COM (z ≈ 0) is beside the left foot's inner edge at z = −0.09 + 0.0495.
    CHECK(s.comSupportDistance == Approx(-(0.09 - 0.0495 - std::abs(s.com.z()))).margin(1e-9));
  }
}

TEST_CASE("lying supine and prone: facing vector of the paper's tests", "[sensors]") {
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    INFO(m->name);
    Character c(*m);
    c.q[1] = 0.15;
    // Supine: the pelvis front (+x) rotated to face up, its up (+y) pointing along −x.
    c.setRootRotation(Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ())));
    c.commit();
    Sensors s = sense(c, contactsAt(c, {m == &robot() ? "pelvis.seat" : "pelvis.seat_l"}, {0, 300, 0}));
    CHECK(s.facing.y() > 0.97);
    CHECK(s.value("facing.y") > 0.97);
    CHECK(std::abs(s.up.y()) < 1e-12);
    CHECK(s.up.x() == Approx(-1.0));
    CHECK(s.flag("contact.hip"));
    CHECK(s.flag("contact.pelvis"));
    CHECK_FALSE(s.flag("contact.feet"));
    CHECK(s.support.empty());
    CHECK(s.comSupportDistance == -std::numeric_limits<double>::infinity());
    CHECK_FALSE(s.flag("com.in_support"));
    // Prone: front facing down.
    c.setRootRotation(Quat(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitZ())));
    c.commit();
    s = sense(c, contactsAt(c, {"pelvis.front"}, {0, 300, 0}));
    CHECK(s.facing.y() < -0.3);
    CHECK(s.value("facing.y") == Approx(-1.0));
  }
  // A skeleton lying on its side: neither supine nor prone, up.z shows the lean.
  Character c(skeleton());
  c.setRootRotation(Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())));
  c.commit();
  const Sensors s = sense(c, {});
  CHECK(std::abs(s.value("facing.y")) < 1e-12);
  CHECK(std::abs(s.value("up.z")) == Approx(1.0));
}

TEST_CASE("seated on a 40 cm chair: sitting posture, COM outside the feet, hip on the chair", "[sensors]") {
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    INFO(m->name);
    Character c(*m);
    for (const char* side : {"_l", "_r"}) {
      c.setDof(std::string("hip") + side + ".flex", -1.5);
      c.setDof(std::string("knee") + side + ".flex", 1.5);
    }
    // Pelvis at seat height, soles on the floor: the seat point is then at the chair top.
    c.commit();
    double lowest = 1e9;
    for (const std::string& p : feetPoints(*m))
      lowest = std::min(lowest, contactsAt(c, {p}, Vec3::Zero())[0].point.y());
    c.q[1] -= lowest;
    c.commit();
    const std::string seatPoint = m == &robot() ? "pelvis.seat" : "pelvis.seat_l";
    const NamedGeometry chair("chair");
    const double seatHeight = contactsAt(c, {seatPoint}, Vec3::Zero())[0].point.y();
    INFO("seat height " << seatHeight);
    CHECK(seatHeight > 0.40);  // the models' shanks + feet are 0.513 m: a 40 cm seat plus cushion
    CHECK(seatHeight < 0.50);

    std::vector<ContactRecord> contacts = contactsAt(c, feetPoints(*m), {0, 200, 0});
    const std::vector<ContactRecord> seat = contactsAt(c, {seatPoint}, {0, 680, 0}, &chair);
    contacts.insert(contacts.end(), seat.begin(), seat.end());
    SensorMapping mapping;
    mapping.notGround = {"chair"};
    const Sensors s = sense(c, contacts, 0.0, mapping);

    // Sit-to-crouch P (§4.2.3): sitting posture < 0.5, up.y > 0.7, COM ∉ S, hip not on ground.
    CHECK(s.value("posture(thigh=-1.5, knee=1.5, waist=0)") < 0.5);
    CHECK(s.posture(s.config->posture({{"thigh", -1.5}, {"knee", 1.5}, {"waist", 0.0}})) == Approx(0.0).margin(1e-15));
    CHECK(s.value("posture(thigh, knee, waist)") == Approx(6.0 / 5.0));  // upright metric: far off
    CHECK(s.value("up.y") > 0.7);
    CHECK_FALSE(s.flag("com.in_support"));
    CHECK(s.comSupportDistance < -0.1);
    CHECK_FALSE(s.flag("contact.hip"));
    CHECK(s.flag("touch.hip"));
    CHECK(s.value("touch.hip.force") == Approx(680));
    CHECK(s.flag("contact.feet"));
  }
}

TEST_CASE("capture point: c + ċ √(h/g) above the lowest foot contact, against S", "[sensors]") {
  Character c(robot());
  c.commit();
  const double weight = robot().totalMass() * kG;
  {
    // At rest it is the COM's projection.
    const Sensors s = sense(c, contactsAt(c, feetPoints(robot()), {0, weight, 0}));
    CHECK(s.capturePoint.x() == Approx(s.com.x()));
    CHECK(s.captureSupportDistance == Approx(s.comSupportDistance));
    CHECK(s.flag("capture.in_support"));
  }
  // Moving forward at 1 m/s (root x): √(h/g) ahead, h from the lowest foot contact; the COM is
  // still over the feet, the capture point beyond the toes.
  c.v[0] = 1.0;
  c.commit();
  const std::vector<ContactRecord> contacts = contactsAt(c, feetPoints(robot()), {0, weight, 0});
  double ground = 1e9;
  for (const ContactRecord& r : contacts) ground = std::min(ground, r.point.y());
  const Sensors s = sense(c, contacts);
  const double h = s.com.y() - ground;
  CHECK(s.capturePoint.x() == Approx(s.com.x() + 1.0 * std::sqrt(h / 9.81)));
  CHECK(s.capturePoint.y() == Approx(ground));
  CHECK(s.comInSupport);
  CHECK_FALSE(s.captureInSupport);
  CHECK(s.value("capture.support_distance") == Approx(0.21888 - s.capturePoint.x()));
  CHECK(s.value("capture.x") == Approx(s.capturePoint.x()));
  // Without foot contacts there is no S.
  const Sensors air = sense(c, {});
  CHECK_FALSE(air.flag("capture.in_support"));
}

TEST_CASE("COM velocity components and accelerations", "[sensors]") {
  Character c(skeleton());
  // Yawed +90° about y: facing −z, the character's right is +x.
  c.setRootRotation(Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY())));
  c.commit();
  SensorState state(SensorConfig::fromModel(skeleton()));
  // Root twist in child coordinates: world velocity (0.3, 0, −1) = R (v_child).
  const Mat3 R = c.bodies[0].R;
  c.v.segment<3>(3) = R.transpose() * Vec3(0.3, -0.2, -1.0);
  c.commit();
  state.update(std::span<const ContactRecord>(), c, 1.0);
  const Sensors& s = state.sensors();
  CHECK(s.facing.isApprox(Vec3(0, 0, -1), 1e-12));
  CHECK(s.comSagittalVelocity == Approx(1.0));
  CHECK(s.comLateralVelocity == Approx(0.3));
  CHECK(s.value("com.vertical_velocity") == Approx(-0.2));
  CHECK(s.value("com.horizontal_speed") == Approx(std::hypot(0.3, 1.0)));
  CHECK(s.value("com.speed") == Approx(std::sqrt(0.09 + 0.04 + 1.0)));
  CHECK(s.comAcceleration.norm() == 0.0);  // first update

  // Finite difference of ċ between updates: +0.1 m/s along y in 0.01 s.
  c.v.segment<3>(3) = R.transpose() * Vec3(0.3, -0.1, -1.0);
  c.commit();
  state.update(std::span<const ContactRecord>(), c, 1.01);
  CHECK(s.comAcceleration.isApprox(Vec3(0, 10, 0), 1e-9));
  CHECK(s.pelvisComAcceleration.isApprox(Vec3(0, 10, 0), 1e-9));

  // The simulator's body accelerations take precedence (free fall).
  c.comAccelerations.assign(c.bodies.size(), Vec3(0, -kG, 0));
  state.update(std::span<const ContactRecord>(), c, 1.02);
  CHECK(s.value("com.vertical_acceleration") == Approx(-kG));
  CHECK(s.value("pelvis.acceleration.y") == Approx(-kG));

  // Time since the controller started.
  state.startController(1.0);
  state.update(std::span<const ContactRecord>(), c, 1.5);
  CHECK(s.value("controller.time") == Approx(0.5));
  CHECK(s.value("world.time") == Approx(1.5));
}

TEST_CASE("leg asymmetry and posture roles resolve to the hip flexion DOFs", "[sensors]") {
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    Character c(*m);
    c.setDof("hip_l.flex", -0.5);
    c.setDof("hip_r.flex", 0.1);
    c.commit();
    const Sensors s = sense(c, {});
    CHECK(s.value("legs.asymmetry") == Approx(0.6));
    CHECK(s.value("posture(left_thigh=-0.5)") == Approx(0.0).margin(1e-15));
    CHECK(s.value("posture(hip_r.flex=0.1, hip_l)") == Approx(0.25));
    const std::vector<int>* thigh = s.config->role("thigh");
    REQUIRE(thigh);
    CHECK(thigh->size() == 2);
    CHECK(s.config->missing.empty());  // both characters have every default role's joints
  }
}

TEST_CASE("lookup by name: flags, values, errors with did-you-mean", "[sensors]") {
  Character c(robot());
  c.commit();
  const Sensors s = sense(c, contactsAt(c, feetPoints(robot()), {0, 800, 0}));
  CHECK(s.flag("com.in_support"));
  CHECK(s.value("com.in_support") == 1.0);
  CHECK(s.tryValue("com.sped") == std::nullopt);
  CHECK(s.tryFlag("com.speed") == std::nullopt);
  try {
    (void)s.value("com.sped");
    FAIL("no error");
  } catch (const SensorError& e) {
    const std::string what = e.what();
    CHECK(what.find("unknown sensor 'com.sped'") != std::string::npos);
    CHECK(what.find("did you mean 'com.speed'") != std::string::npos);
    CHECK(what.find("contact.hands") != std::string::npos);
  }
  CHECK_THROWS_WITH(s.flag("com.speed"), Catch::Contains("is a value (m/s), not a flag"));
  CHECK_THROWS_WITH(s.value("posture(thihg=-1.5)"), Catch::Contains("did you mean 'thigh'"));
  CHECK_THROWS_WITH(s.value("posture(thigh=abc)"), Catch::Contains("should be a number"));
  CHECK_THROWS_WITH(s.value("posture()"), Catch::Contains("empty term"));
  // Every name is unique and documented in docs/sensors.md.
  std::ifstream doc(std::string(STUNTMAN_SOURCE_DIR) + "/docs/sensors.md");
  REQUIRE(doc);
  std::stringstream text;
  text << doc.rdbuf();
  std::set<std::string> seen;
  for (const SensorInfo& info : sensorCatalogue()) {
    INFO(info.name);
    CHECK(seen.insert(info.name).second);
    CHECK(text.str().find("`" + info.name + "`") != std::string::npos);
    CHECK_NOTHROW(s.value(info.name));
  }
}

TEST_CASE("mapping: strict mode names what the model lacks; ball/free DOFs are not posture angles", "[sensors]") {
  SensorMapping mapping;
  mapping.strict = true;
  mapping.groups[static_cast<int>(BodyGroup::Hands)] = "hnads";
  CHECK_THROWS_WITH(SensorConfig::fromModel(skeleton(), mapping), Catch::Contains("did you mean 'hands'"));
  SensorMapping free;
  free.roles = {{"root", {"root"}}};
  CHECK_THROWS_WITH(SensorConfig::fromModel(skeleton(), free), Catch::Contains("not an angle"));
  SensorMapping lax;
  lax.roles = {{"tail", {"tail_joint"}}};
  const SensorConfig config = SensorConfig::fromModel(skeleton(), lax);
  REQUIRE(config.missing.size() == 1);
  CHECK(config.missing[0].find("tail_joint") != std::string::npos);
  CHECK_THROWS_WITH(config.posture({{"tail", 0.0}}), Catch::Contains("has no DOFs"));
}

TEST_CASE("update is one pass without allocation once warm, through the World's contact list", "[sensors]") {
  for (const ModelDescription* m : {&robot(), &skeleton()}) {
    Character c(*m);
    c.commit();
    World world;
    world.contacts() = contactsAt(c, feetPoints(*m), {0, 800, 0});
    SensorState state(SensorConfig::fromModel(*m));
    state.update(world, c, 0.0);
    const long before = stuntman::test::allocationCount();
    for (int k = 1; k <= 10; ++k) state.update(world, c, 0.005 * k);
    // Without committed bodies the state runs its own forward kinematics, also without allocating
    // after the first time.
    c.bodies.clear();
    state.update(world, c, 0.06);
    const long warm = stuntman::test::allocationCount();
    state.update(world, c, 0.065);
    CHECK(stuntman::test::allocationCount() == warm);
    CHECK(warm - before <= 1);  // the FK scratch buffer, once
    CHECK(state.sensors().comInSupport);
  }
}
