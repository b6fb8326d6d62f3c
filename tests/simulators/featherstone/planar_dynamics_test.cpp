// The flat planar pipeline against the general 6-D kinematics and ABA on planar trees (every
// planar joint type, out-of-plane inertia products and depth offsets, armature, a fixed base), and
// its contract: poses, repeatable accelerations, models it refuses.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

namespace {

// World loads [n; f] per body (out-of-plane parts too), packed as the simulator's wrenches are.
std::vector<double> randomLoads(const Model& model, std::uint64_t seed, BodyForces& fext) {
  fext.assign(model.nBodies, Vec6::Zero());
  Eigen::VectorXd r(6 * model.nBodies);
  randomVector(seed, r, 5.0);
  for (int i = 0; i < model.nBodies; i += 2) {
    addWorldForceAtPoint(fext, i, r.segment<3>(6 * i), Vec3(0.1 * i - 3.0, 0.2, -0.3));
    addWorldTorque(fext, i, r.segment<3>(6 * i + 3));
  }
  std::vector<double> packed(6 * model.nBodies);
  for (int i = 0; i < model.nBodies; ++i)
    for (int k = 0; k < 6; ++k) packed[6 * i + k] = fext[i][k];
  return packed;
}

std::vector<testing::NamedModel> models() {
  std::vector<testing::NamedModel> out = testing::planarModels();
  // A fixed base: the planar random tree's joints on a hinge about z at the world origin.
  RandomTreeOptions options;
  options.bodies = 9;
  options.rootType = JointType::Revolute;
  options.jointTypes = {JointType::Revolute, JointType::Prismatic, JointType::Fixed, JointType::Revolute};
  ModelDescription d = randomTreeDescription(5, options);
  for (size_t i = 0; i < d.joints.size(); ++i) {
    JointDescription& j = d.joints[i];
    j.parentRotation = Quat(Eigen::AngleAxisd(0.6 * static_cast<double>(i) + 0.2, Vec3::UnitZ()));
    if (j.type == JointType::Revolute) j.axes[0] = i % 2 ? Vec3::UnitZ() : Vec3(0.0, 0.0, -1.0);
    if (j.type == JointType::Prismatic) j.axes[0] = Vec3(std::cos(0.3 * i), std::sin(0.3 * i), 0.0);
  }
  d.joints[0].parentPosition = Vec3(0.4, -1.2, 0.25);
  out.push_back({"fixed-base planar tree", buildModel(d)});
  return out;
}

}  // namespace

TEST_CASE("PlanarDynamics equals the 6-D kinematics and ABA on planar trees", "[featherstone][planar_dynamics]") {
  for (auto& [name, model] : models()) {
    INFO(name);
    REQUIRE(model.planar);
    Model spatial = model;
    spatial.planar = false;
    Data data(spatial);
    PlanarDynamics planar(model);
    REQUIRE(planar.bodyCount() == model.nBodies);
    for (std::uint64_t s = 1; s <= 5; ++s) {
      INFO("state " << s);
      Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv), expected(model.nv);
      randomConfiguration(model, 10 + s, q, 2.5);
      // A root far from the world origin (F follows body 0), when it can move.
      if (model.joints[0].type == JointType::Planar) q[0] += 30.0 * static_cast<double>(s);
      randomVector(20 + s, v, 3.0);
      randomVector(30 + s, tau, 20.0);
      BodyForces fext;
      const std::vector<double> loads = randomLoads(model, 40 + s, fext);

      planar.kinematics(q.data(), v.data());
      forwardKinematics(spatial, data, q, v);
      for (int i = 0; i < model.nBodies; ++i) {
        const Mat3 R = bodyRotation(data, i);
        CHECK(std::abs(planar.cosine(i) - R(0, 0)) < 1e-13);
        CHECK(std::abs(planar.sine(i) - R(1, 0)) < 1e-13);
        CHECK((planar.position(i) - bodyPosition(data, i)).norm() < 1e-12 * (1.0 + bodyPosition(data, i).norm()));
        const Vec3 w = R * data.v[i].head<3>();
        CHECK(std::abs(planar.angularVelocity(i) - w.z()) < 1e-12);
        const Vec3 origin = pointVelocity(data, i, Vec3::Zero());
        CHECK((planar.originVelocity(i) - origin).norm() < 1e-11 * (1.0 + origin.norm()));
        const PlanarDynamics::Pose pose = planar.pose(i);
        CHECK((pose.c == planar.cosine(i) && pose.s == planar.sine(i) && pose.p == planar.position(i) &&
               pose.w == planar.angularVelocity(i) && pose.v == planar.originVelocity(i)));
      }

      planar.accelerations(tau.data(), loads.data(), 6, qdd.data());
      aba(spatial, data, q, v, tau, &fext, expected);
      CHECK(testing::relativeError(qdd, expected) <= 1e-10);

      // Again on the same kinematics, without loads: the passes start from the kinematics' terms.
      planar.accelerations(tau.data(), nullptr, 6, qdd.data());
      aba(spatial, data, q, v, tau, nullptr, expected);
      CHECK(testing::relativeError(qdd, expected) <= 1e-10);
    }
  }
}

TEST_CASE("PlanarDynamics gives the compound pendulum's analytic acceleration", "[featherstone][planar_dynamics]") {
  // A bob of mass m with its centre of mass l below a hinge about z, inertia I about it:
  // θ̈ = -m g l sin θ / (I + m l²).
  const Model model = buildModel(testing::pendulumDescription(2.0, 0.5, 0.04));
  PlanarDynamics planar(model);
  const double q = 0.3, v = 0.0, tau = 0.0;
  double qdd = 0.0;
  planar.kinematics(&q, &v);
  planar.accelerations(&tau, nullptr, 6, &qdd);
  CHECK(qdd == Approx(-(2.0 * 9.81 * 0.5) * std::sin(q) / (0.04 + 2.0 * 0.25)).epsilon(1e-14));
}

TEST_CASE("PlanarDynamics refuses models that are not planar", "[featherstone][planar_dynamics]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    if (model.planar) continue;
    CHECK_THROWS_AS(PlanarDynamics(model), std::invalid_argument);
  }
  Model tilted = buildModel(planarRobotDescription());
  tilted.gravity = Vec3(0.0, -9.81, 1.0);
  CHECK_THROWS_AS(PlanarDynamics(tilted), std::invalid_argument);
}
