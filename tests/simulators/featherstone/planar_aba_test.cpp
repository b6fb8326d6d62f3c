// The planar ABA against the general 6-D one on planar trees: random trees of every planar joint
// type (with out-of-plane inertia products, depth offsets and loads) and the robot, at random
// states; and the planarity test on models that are not planar.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

namespace {

// World loads with out-of-plane parts too, on every other body.
BodyForces randomForces(const Model& model, std::uint64_t seed) {
  BodyForces fext(model.nBodies, Vec6::Zero());
  Eigen::VectorXd r(6 * model.nBodies);
  randomVector(seed, r, 5.0);
  for (int i = 0; i < model.nBodies; i += 2) {
    addWorldForceAtPoint(fext, i, r.segment<3>(6 * i), Vec3(0.1 * i, 0.2, -0.3));
    addWorldTorque(fext, i, r.segment<3>(6 * i + 3));
  }
  return fext;
}

}  // namespace

TEST_CASE("Planar ABA equals the 6-D ABA on planar trees", "[featherstone][planar_aba]") {
  std::vector<testing::NamedModel> models = testing::planarModels();
  for (auto& [name, model] : models) {
    INFO(name);
    REQUIRE(model.planar);
    Model spatial = model;
    spatial.planar = false;
    Data dataPlanar(model), dataSpatial(spatial);
    for (std::uint64_t s = 1; s <= 5; ++s) {
      Eigen::VectorXd q, v(model.nv), tau(model.nv), qddPlanar(model.nv), qddSpatial(model.nv);
      randomConfiguration(model, 10 + s, q, 2.0);
      // A root far from the world origin: F follows the root.
      q[0] += 30.0 * static_cast<double>(s);
      randomVector(20 + s, v, 3.0);
      randomVector(30 + s, tau, 20.0);
      const BodyForces fext = randomForces(model, 40 + s);

      aba(model, dataPlanar, q, v, tau, &fext, qddPlanar);
      aba(spatial, dataSpatial, q, v, tau, &fext, qddSpatial);
      CHECK((qddPlanar - qddSpatial).norm() <= 1e-10 * (1.0 + qddSpatial.norm()));
      for (int i = 0; i < model.nBodies; ++i) {
        CHECK((dataPlanar.a_F[i] - dataSpatial.a_F[i]).norm() <= 1e-10 * (1.0 + dataSpatial.a_F[i].norm()));
      }

      aba(model, dataPlanar, q, v, tau, nullptr, qddPlanar);
      aba(spatial, dataSpatial, q, v, tau, nullptr, qddSpatial);
      CHECK((qddPlanar - qddSpatial).norm() <= 1e-10 * (1.0 + qddSpatial.norm()));
    }
  }
}

TEST_CASE("Planar ABA is used only for planar models under in-plane gravity", "[featherstone][planar_aba]") {
  // Not planar: the general random trees, a hinge about x, a placement tilted out of the plane.
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    CHECK(model.planar == (name == "planar robot"));
  }
  ModelDescription d = planarRobotDescription();
  CHECK(isPlanar(buildModel(d)));
  d.joints[3].axes[0] = Vec3::UnitX();
  CHECK_FALSE(isPlanar(buildModel(d)));
  d = planarRobotDescription();
  d.joints[2].parentRotation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitY()));
  CHECK_FALSE(isPlanar(buildModel(d)));

  // Gravity with a z part: the 6-D path, whose accelerations then leave the plane's dynamics.
  Model model = buildModel(planarRobotDescription());
  model.gravity = Vec3(0.0, -9.81, 2.0);
  Model spatial = model;
  spatial.planar = false;
  Data dataPlanar(model), dataSpatial(spatial);
  Eigen::VectorXd q, v(model.nv), tau = Eigen::VectorXd::Zero(model.nv), qddPlanar(model.nv), qddSpatial(model.nv);
  randomConfiguration(model, 3, q);
  randomVector(4, v, 1.0);
  aba(model, dataPlanar, q, v, tau, nullptr, qddPlanar);
  aba(spatial, dataSpatial, q, v, tau, nullptr, qddSpatial);
  CHECK(qddPlanar == qddSpatial);
}
