// The flat 3-D ABA against the general one (aba.cpp) at random states: random trees of every joint
// type and root type (armature on some), the skeleton, far from the world origin, with and without
// external loads; and a lone free body against the Newton-Euler path.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

namespace {

// World loads [n; f] per body, packed as the simulator's wrenches are.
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

// The fast q̈ against aba.cpp's. The two differ only by round-off: to 1e-12 on the characters;
// the random trees are worse conditioned (aba.cpp itself is 1e-13..1e-10 from CRBA-then-solve
// on them), so there the fast q̈ must be as close to CRBA-then-solve as aba.cpp is, within 10×.
void check(const Model& model, Data& reference, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
           const Eigen::VectorXd& tau, const BodyForces* fext, const Eigen::VectorXd& qdd,
           const Eigen::VectorXd& expected, bool character) {
  const double vsAba = testing::relativeError(qdd, expected);
  INFO("relative difference from aba " << vsAba);
  if (character) CHECK(vsAba <= 1e-12);
  crba(model, reference, q);
  Eigen::VectorXd C(model.nv);
  biasForces(model, reference, q, v, fext, C);
  const Eigen::VectorXd qddCrba = reference.H.llt().solve(tau - C);
  const double abaVsCrba = testing::relativeError(expected, qddCrba), fastVsCrba = testing::relativeError(qdd, qddCrba);
  INFO("from CRBA-then-solve: aba " << abaVsCrba << ", fast " << fastVsCrba);
  CHECK(fastVsCrba <= 10.0 * abaVsCrba + 1e-12);
}

}  // namespace

TEST_CASE("SpatialDynamics equals the general ABA at random states", "[featherstone][spatial_dynamics]") {
  std::vector<testing::NamedModel> models = testing::crossCheckModels();
  // A lone free body (aba.cpp takes its Newton-Euler path) and a fixed-base chain.
  RandomTreeOptions lone;
  lone.bodies = 1;
  models.push_back({"lone free body", makeRandomTree(77, lone)});
  for (auto& [name, model0] : models) {
    INFO(name);
    Model model = model0;
    model.planar = false;  // the general path of aba.cpp, not its planar one
    model.gravity = Vec3(0.3, -9.81, 0.2);
    const bool character = name.rfind("skeleton", 0) == 0 || name == "planar robot" || name == "lone free body";
    Data data(model), reference(model);
    SpatialDynamics fast(model);
    REQUIRE(fast.bodyCount() == model.nBodies);
    for (std::uint64_t s = 1; s <= 5; ++s) {
      INFO("state " << s);
      Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv), expected(model.nv);
      randomConfiguration(model, 10 + s, q, 2.5);
      // A root far from the world origin (F follows body 0), when it can move.
      if (model.joints[0].type == JointType::Free) q.head<3>() += Vec3(30.0, -4.0, 12.0) * static_cast<double>(s);
      randomVector(20 + s, v, 3.0);
      randomVector(30 + s, tau, 20.0);
      BodyForces fext;
      const std::vector<double> loads = randomLoads(model, 40 + s, fext);

      forwardKinematicsForDynamics(model, data, q, v);
      fast.accelerations(data, tau.data(), loads.data(), 6, qdd.data());
      aba(model, reference, q, v, tau, &fext, expected);
      check(model, reference, q, v, tau, &fext, qdd, expected, character);

      // Again on the same kinematics, without loads: the passes start from the kinematics' terms.
      fast.accelerations(data, tau.data(), nullptr, 6, qdd.data());
      aba(model, reference, q, v, tau, nullptr, expected);
      check(model, reference, q, v, tau, nullptr, qdd, expected, character);
    }
  }
}

TEST_CASE("SpatialDynamics' own kinematics equal the general ones, and its q̈ aba's",
          "[featherstone][spatial_dynamics]") {
  std::vector<testing::NamedModel> models = testing::crossCheckModels();
  RandomTreeOptions lone;
  lone.bodies = 1;
  models.push_back({"lone free body", makeRandomTree(77, lone)});
  for (auto& [name, model0] : models) {
    INFO(name);
    Model model = model0;
    model.planar = false;
    model.gravity = Vec3(0.3, -9.81, 0.2);
    const bool character = name.rfind("skeleton", 0) == 0 || name == "planar robot" || name == "lone free body";
    Data data(model), reference(model);
    SpatialDynamics fast(model);
    for (std::uint64_t s = 1; s <= 5; ++s) {
      INFO("state " << s);
      Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv), expected(model.nv);
      randomConfiguration(model, 60 + s, q, 2.5);
      if (model.joints[0].type == JointType::Free) q.head<3>() += Vec3(-20.0, 3.0, 40.0) * static_cast<double>(s);
      randomVector(70 + s, v, 3.0);
      randomVector(80 + s, tau, 20.0);
      BodyForces fext;
      const std::vector<double> loads = randomLoads(model, 90 + s, fext);

      fast.kinematics(q.data(), v.data());
      forwardKinematics(model, data, q, v);
      for (int i = 0; i < model.nBodies; ++i) {
        const SpatialDynamics::Pose x = fast.pose(i);
        const Vec3 p = bodyPosition(data, i);
        CHECK((x.R - bodyRotation(data, i)).norm() < 1e-13);
        CHECK((x.p - p).norm() < 1e-13 * (1.0 + p.norm()));
        const Vec3 w = bodyRotation(data, i) * data.v[i].head<3>();
        CHECK((x.omega - w).norm() < 1e-12 * (1.0 + w.norm()));
        const Vec3 origin = pointVelocity(data, i, Vec3::Zero());
        CHECK((x.v - origin).norm() < 1e-12 * (1.0 + origin.norm() + w.norm() * p.norm()));
      }
      fast.accelerations(tau.data(), loads.data(), 6, qdd.data());
      aba(model, reference, q, v, tau, &fext, expected);
      check(model, reference, q, v, tau, &fext, qdd, expected, character);
      fast.accelerations(tau.data(), nullptr, 6, qdd.data());
      aba(model, reference, q, v, tau, nullptr, expected);
      check(model, reference, q, v, tau, nullptr, qdd, expected, character);
    }
  }
}

TEST_CASE("SpatialDynamics reads loads at any stride", "[featherstone][spatial_dynamics]") {
  const Model model = buildModel(skeletonDescription());
  Data data(model);
  SpatialDynamics fast(model);
  Eigen::VectorXd q, v(model.nv), tau(model.nv), packed(model.nv), strided(model.nv);
  randomConfiguration(model, 3, q);
  randomVector(4, v);
  randomVector(5, tau);
  BodyForces fext;
  const std::vector<double> loads = randomLoads(model, 6, fext);
  std::vector<double> wide(9 * static_cast<size_t>(model.nBodies), 123.0);
  for (int i = 0; i < model.nBodies; ++i)
    for (int k = 0; k < 6; ++k) wide[9 * i + k] = loads[6 * i + k];
  forwardKinematics(model, data, q, v);
  fast.accelerations(data, tau.data(), loads.data(), 6, packed.data());
  fast.accelerations(data, tau.data(), wide.data(), 9, strided.data());
  CHECK(packed == strided);
}

TEST_CASE("SpatialDynamics refuses an empty model", "[featherstone][spatial_dynamics]") {
  CHECK_THROWS_AS(SpatialDynamics(Model{}), std::invalid_argument);
}
