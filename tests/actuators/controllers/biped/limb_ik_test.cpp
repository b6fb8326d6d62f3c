// Leg and arm IK against forward kinematics (poseBodies): a pose drawn at random inside the
// joints' ranges, its ankle (wrist) and foot read off the bodies, solved back.
#include "stuntman/biped/limb_ik.hpp"

#include "biped_test_models.hpp"
#include "stuntman/sensors.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <random>

using namespace stuntman;
using namespace stuntman::biped;
using stuntman::test::Character;

namespace {

// A random pose: root orientation and every actuated DOF inside the inner 80 % of its range
// (knees bent at least 0.1 rad, away from the straight leg's double root).
Eigen::VectorXd randomPose(const Character& c, std::mt19937& rng) {
  const ModelDescription& m = c.model;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.positionCount());
  if (m.joints.front().type == JointType::Free) {
    const Quat r = Quat(Eigen::AngleAxisd(u(rng) * 6.28, Vec3::UnitY())) *
                   Quat(Eigen::AngleAxisd(u(rng) - 0.5, Vec3(u(rng) - 0.5, 0.0, u(rng) - 0.5).normalized()));
    q.segment<3>(0) = Vec3(u(rng), 1.0, u(rng));
    q[3] = r.x(), q[4] = r.y(), q[5] = r.z(), q[6] = r.w();
  } else {
    q[0] = u(rng), q[1] = 1.0, q[2] = u(rng) - 0.5;  // planar x, y, pitch
  }
  const ControlOutput& out = c.channels;
  for (size_t i = 0; i < out.size(); ++i) {
    const int j = m.jointIndex(out[i].name.substr(0, out[i].name.find('.')));
    double lo = -1.0, hi = 1.0;
    for (const DofDescription& d : m.joints[static_cast<size_t>(j)].dofs)
      if (d.name == out[i].name) lo = std::max(d.lower, -2.5), hi = std::min(d.upper, 2.5);
    if (out[i].name.rfind("knee", 0) == 0 || out[i].name.rfind("elbow", 0) == 0) lo = std::max(lo, 0.1);
    q[out[i].q] = lo + (hi - lo) * (0.1 + 0.8 * u(rng));
  }
  return q;
}

}  // namespace

TEST_CASE("leg IK puts the ankle and the foot where forward kinematics had them", "[biped]") {
  for (const Character* c : {&stuntman::test::skeleton(), &stuntman::test::robot()}) {
    INFO(c->model.name);
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd q = randomPose(*c, rng);
      const std::vector<BodyState> bodies = poseBodies(c->model, q);
      for (int s = 0; s < 2; ++s) {
        const LegModel& leg = c->body.leg[static_cast<size_t>(s)];
        checkLegIk(c->model, leg);
        const BodyState& foot = bodies[static_cast<size_t>(leg.foot)];
        const LegAngles3 a = solveLeg(c->model, leg, bodies[static_cast<size_t>(c->body.pelvis)], foot.p, foot.R);
        CHECK(a.reached);
        // The solved angles are the drawn ones (one solution inside the ranges).
        CHECK(a.knee == Approx(q[leg.knee[0].q]).margin(1e-8));
        for (int i = 0; i < leg.hip.count; ++i)
          CHECK(a.hip[static_cast<size_t>(i)] == Approx(q[leg.hip[i].q]).margin(1e-8));
        for (int i = 0; i < leg.ankle.count; ++i)
          CHECK(a.ankle[static_cast<size_t>(i)] == Approx(q[leg.ankle[i].q]).margin(1e-8));
      }
    }
  }
}

TEST_CASE("leg IK: a foot out of reach gives the straight leg toward it, flagged", "[biped]") {
  const Character& c = stuntman::test::skeleton();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(c.model.positionCount());
  q[6] = 1.0, q[1] = 1.0;
  const std::vector<BodyState> bodies = poseBodies(c.model, q);
  const LegModel& leg = c.body.leg[0];
  const Vec3 hip = bodies[0].toWorld(leg.hipOffset);
  const LegAngles3 a = solveLeg(c.model, leg, bodies[0], hip - Vec3(0, 1.5, 0), Mat3::Identity());
  CHECK_FALSE(a.reached);
  CHECK(a.knee == Approx(0.0).margin(1e-9));
  CHECK(a.hip[0] == Approx(0.0).margin(1e-9));
}

TEST_CASE("arm IK puts the wrist where forward kinematics had it, the elbow on the hinted side", "[biped]") {
  const Character& c = stuntman::test::skeleton();
  std::mt19937 rng(5);
  int reached = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomPose(c, rng);
    const std::vector<BodyState> bodies = poseBodies(c.model, q);
    for (int s = 0; s < 2; ++s) {
      const ArmModel& arm = c.body.arm[static_cast<size_t>(s)];
      const BodyState& trunk = bodies[static_cast<size_t>(arm.trunk)];
      const Vec3 shoulder = trunk.toWorld(arm.shoulderOffset);
      const Vec3 elbow = bodies[static_cast<size_t>(arm.forearm)].p;
      const Vec3 wrist = bodies[static_cast<size_t>(arm.hand)].p;
      const ArmAngles a = solveArm(c.model, arm, trunk, wrist, elbow - shoulder);
      // Forward kinematics of the solution.
      Eigen::VectorXd qs = q;
      for (int i = 0; i < arm.shoulder.count; ++i) qs[arm.shoulder[i].q] = a.shoulder[static_cast<size_t>(i)];
      qs[arm.elbow[0].q] = a.elbow;
      const std::vector<BodyState> solved = poseBodies(c.model, qs);
      if (!a.reached) continue;  // the same wrist by another shoulder triple out of range
      ++reached;
      CHECK((solved[static_cast<size_t>(arm.hand)].p - wrist).norm() < 1e-9);
      CHECK((solved[static_cast<size_t>(arm.forearm)].p - elbow).norm() < 1e-9);
    }
  }
  CHECK(reached > 300);
}
