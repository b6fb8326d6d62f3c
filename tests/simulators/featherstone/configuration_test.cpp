// integrate / difference / tangentRate on the configuration manifold.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

TEST_CASE("difference inverts integrate and keeps quaternions unit", "[featherstone][configuration]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Eigen::VectorXd q, v(model.nv), q1(model.nq), dv(model.nv), back(model.nq);
    randomConfiguration(model, 61, q);
    randomVector(62, v, 1.0);
    integrate(model, q, v, 0.7, q1);
    difference(model, q, q1, dv);
    CHECK((dv - 0.7 * v).norm() < 1e-12);
    integrate(model, q, dv, 1.0, back);
    CHECK((back - q1).norm() < 1e-12);
    for (const Joint& j : model.joints) {
      if (j.type == JointType::Ball) CHECK(q1.segment<4>(j.idxQ).norm() == Approx(1.0).epsilon(1e-15));
      if (j.type == JointType::Free) CHECK(q1.segment<4>(j.idxQ + 3).norm() == Approx(1.0).epsilon(1e-15));
    }
    // In place.
    Eigen::VectorXd qq = q;
    integrate(model, qq, v, 0.7, qq);
    CHECK((qq - q1).norm() < 1e-15);
  }
}

TEST_CASE("integrate follows the body velocity: FK of q ⊕ h v moves bodies at v", "[featherstone][configuration]") {
  // Constant body twist of a free body: the exponential map is its exact flow, so poses at
  // q ⊕ t v satisfy Ṙ = R ω×, ṗ = R v at every t, not just t = 0.
  RandomTreeOptions options;
  options.bodies = 1;
  const Model model = makeRandomTree(3, options);
  Data d0(model), dp(model), dm(model);
  Eigen::VectorXd q, v(6), qt(7), qp(7), qm(7);
  randomConfiguration(model, 4, q);
  randomVector(5, v, 2.0);
  integrate(model, q, v, 1.3, qt);
  integrate(model, q, v, 1.3 + 1e-6, qp);
  integrate(model, q, v, 1.3 - 1e-6, qm);
  forwardKinematics(model, d0, qt);
  forwardKinematics(model, dp, qp);
  forwardKinematics(model, dm, qm);
  const Mat3 R = bodyRotation(d0, 0);
  const Mat3 W = R.transpose() * (bodyRotation(dp, 0) - bodyRotation(dm, 0)) / 2e-6;
  CHECK((W - skew(v.head<3>())).norm() < 1e-7);
  CHECK(((bodyPosition(dp, 0) - bodyPosition(dm, 0)) / 2e-6 - R * v.tail<3>()).norm() < 1e-7);
}

TEST_CASE("tangentRate is dexp⁻¹: q0 ⊕ ξ(t) moves at the body velocity v", "[featherstone][configuration]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Eigen::VectorXd q0, xi(model.nv), v(model.nv), xiDot(model.nv);
    Eigen::VectorXd qa(model.nq), qb(model.nq), dv(model.nv);
    randomConfiguration(model, 71, q0);
    randomVector(72, xi, 0.05);
    randomVector(73, v, 1.0);
    tangentRate(model, xi, v, xiDot);
    const double eps = 1e-6;
    integrate(model, q0, Eigen::VectorXd(xi - eps * xiDot), 1.0, qa);
    integrate(model, q0, Eigen::VectorXd(xi + eps * xiDot), 1.0, qb);
    // The body velocity from qa to qb, over 2ε, is v (to the O(|ξ|⁶) truncation of the series).
    difference(model, qa, qb, dv);
    CHECK((dv / (2 * eps) - v).norm() < 1e-8);
  }
}
