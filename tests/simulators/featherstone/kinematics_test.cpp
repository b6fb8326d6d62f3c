// Forward kinematics against analytic poses and finite differences.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

namespace {

// Positions q ⊕ ε e_k, the velocity coordinate k perturbed by ε.
Eigen::VectorXd perturbed(const Model& model, const Eigen::VectorXd& q, int k, double eps) {
  Eigen::VectorXd dv = Eigen::VectorXd::Zero(model.nv), out(model.nq);
  dv[k] = eps;
  integrate(model, q, dv, 1.0, out);
  return out;
}

}  // namespace

TEST_CASE("Two-link arm: tip position and velocity are the analytic ones", "[featherstone][kinematics]") {
  ModelDescription d;
  d.name = "arm";
  for (int i = 0; i < 2; ++i) {
    BodyDescription b;
    b.name = "link" + std::to_string(i);
    b.mass = 1.0;
    b.inertia = Mat3::Identity() * 0.01;
    JointDescription j;
    j.name = "j" + std::to_string(i);
    j.type = JointType::Revolute;
    j.parent = i == 0 ? "" : "link0";
    j.child = b.name;
    j.parentPosition = i == 0 ? Vec3::Zero() : Vec3(0.7, 0, 0);
    j.axes[0] = Vec3::UnitZ();
    d.bodies.push_back(b);
    d.joints.push_back(j);
  }
  const Model model = buildModel(d);
  Data data(model);
  Eigen::VectorXd q(2), v(2);
  q << 0.3, -1.1;
  v << 0.5, 2.0;
  forwardKinematics(model, data, q, v);
  const double l1 = 0.7, l2 = 0.4;
  const Vec3 tip(l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]), l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1]), 0);
  CHECK((pointPosition(data, 1, Vec3(l2, 0, 0)) - tip).norm() < 1e-14);
  const Vec3 tipVel(-l1 * std::sin(q[0]) * v[0] - l2 * std::sin(q[0] + q[1]) * (v[0] + v[1]),
                    l1 * std::cos(q[0]) * v[0] + l2 * std::cos(q[0] + q[1]) * (v[0] + v[1]), 0);
  CHECK((pointVelocity(data, 1, Vec3(l2, 0, 0)) - tipVel).norm() < 1e-14);
  CHECK((bodyRotation(data, 1) - axisRotation(Vec3::UnitZ(), q[0] + q[1])).norm() < 1e-14);
}

TEST_CASE("Point Jacobian equals finite differences of the point position", "[featherstone][kinematics]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model);
    Eigen::VectorXd q, v(model.nv);
    randomConfiguration(model, 11, q);
    randomVector(12, v);
    forwardKinematics(model, data, q, v);
    Matrix3X J(3, model.nv);
    Data dp(model), dm(model);
    const double eps = 1e-6;
    for (int body = 0; body < model.nBodies; ++body) {
      const Vec3 p = model.I[body].com() + Vec3(0.1, -0.2, 0.3);
      pointJacobian(model, data, body, p, J);
      for (int k = 0; k < model.nv; ++k) {
        forwardKinematics(model, dp, perturbed(model, q, k, eps));
        forwardKinematics(model, dm, perturbed(model, q, k, -eps));
        const Vec3 fd = (pointPosition(dp, body, p) - pointPosition(dm, body, p)) / (2 * eps);
        CHECK((J.col(k) - fd).norm() < 1e-7);
      }
      // And J v is the point velocity of the velocity recursion.
      CHECK((J * v - pointVelocity(data, body, p)).norm() < 1e-12);
    }
  }
}

TEST_CASE("Body accelerations (c_J of every joint type) equal finite differences of velocities",
          "[featherstone][kinematics]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model), dp(model), dm(model);
    Eigen::VectorXd q, v(model.nv), qdd(model.nv);
    randomConfiguration(model, 21, q);
    randomVector(22, v, 2.0);
    randomVector(23, qdd, 2.0);
    forwardKinematics(model, data, q, v, qdd);
    // Along q(t) = q ⊕ (t v + t²/2 q̈), v(t) = v + t q̈ (exact to O(t³)).
    const double eps = 1e-5;
    Eigen::VectorXd qp(model.nq), qm(model.nq);
    integrate(model, q, Eigen::VectorXd(eps * v + 0.5 * eps * eps * qdd), 1.0, qp);
    integrate(model, q, Eigen::VectorXd(-eps * v + 0.5 * eps * eps * qdd), 1.0, qm);
    forwardKinematics(model, dp, qp, Eigen::VectorXd(v + eps * qdd));
    forwardKinematics(model, dm, qm, Eigen::VectorXd(v - eps * qdd));
    for (int body = 0; body < model.nBodies; ++body) {
      for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0.3, 0, 0), Vec3(0, 0.2, -0.4)}) {
        const Vec3 fd = (pointVelocity(dp, body, p) - pointVelocity(dm, body, p)) / (2 * eps);
        CHECK((pointAcceleration(data, body, p) - fd).norm() < 1e-6 * (1.0 + fd.norm()));
      }
      // Angular acceleration in world coordinates.
      const Vec3 wp = bodyRotation(dp, body) * dp.v[body].head<3>();
      const Vec3 wm = bodyRotation(dm, body) * dm.v[body].head<3>();
      const Vec3 alpha = bodyRotation(data, body) * data.a[body].head<3>();
      CHECK((alpha - (wp - wm) / (2 * eps)).norm() < 1e-6 * (1.0 + alpha.norm()));
    }
  }
}

TEST_CASE("Body velocities equal finite differences of body poses", "[featherstone][kinematics]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model), dp(model), dm(model);
    Eigen::VectorXd q, v(model.nv), qp(model.nq), qm(model.nq);
    randomConfiguration(model, 31, q);
    randomVector(32, v, 2.0);
    forwardKinematics(model, data, q, v);
    const double eps = 1e-6;
    integrate(model, q, v, eps, qp);
    integrate(model, q, v, -eps, qm);
    forwardKinematics(model, dp, qp);
    forwardKinematics(model, dm, qm);
    for (int body = 0; body < model.nBodies; ++body) {
      // Ṙ = R ω×, ṗ = R v_O in body coordinates.
      const Mat3 Rdot = (bodyRotation(dp, body) - bodyRotation(dm, body)) / (2 * eps);
      const Mat3 W = bodyRotation(data, body).transpose() * Rdot;
      CHECK((W - skew(data.v[body].head<3>())).norm() < 1e-7);
      const Vec3 pdot = (bodyPosition(dp, body) - bodyPosition(dm, body)) / (2 * eps);
      CHECK((pdot - bodyRotation(data, body) * data.v[body].tail<3>()).norm() < 1e-7);
    }
  }
}

TEST_CASE("Planar forward kinematics equals the general pass on planar trees", "[featherstone][kinematics]") {
  std::vector<testing::NamedModel> models = testing::planarModels();
  for (auto& [name, model] : models) {
    INFO(name);
    REQUIRE(model.planar);
    Model general = model;
    general.planar = false;
    Data dataPlanar(model), dataGeneral(general);
    for (std::uint64_t s = 1; s <= 5; ++s) {
      Eigen::VectorXd q, v(model.nv);
      randomConfiguration(model, 50 + s, q, 3.0);
      q[0] += 40.0 * static_cast<double>(s);
      randomVector(60 + s, v, 4.0);
      forwardKinematics(model, dataPlanar, q, v);
      forwardKinematics(general, dataGeneral, q, v);
      CHECK((dataPlanar.S - dataGeneral.S).norm() < 1e-14);
      for (int i = 0; i < model.nBodies; ++i) {
        INFO("body " << i);
        CHECK((dataPlanar.X_lambda[i].E - dataGeneral.X_lambda[i].E).norm() < 1e-14);
        CHECK((dataPlanar.X_lambda[i].r - dataGeneral.X_lambda[i].r).norm() < 1e-13);
        CHECK((dataPlanar.X_0[i].E - dataGeneral.X_0[i].E).norm() < 1e-13);
        CHECK((dataPlanar.X_0[i].r - dataGeneral.X_0[i].r).norm() < 1e-12 * (1.0 + dataGeneral.X_0[i].r.norm()));
        CHECK((dataPlanar.v[i] - dataGeneral.v[i]).norm() < 1e-12 * (1.0 + dataGeneral.v[i].norm()));
        CHECK((dataPlanar.c[i] - dataGeneral.c[i]).norm() < 1e-12 * (1.0 + dataGeneral.c[i].norm()));
      }
      // Positions only.
      forwardKinematics(model, dataPlanar, q);
      forwardKinematics(general, dataGeneral, q);
      CHECK((dataPlanar.X_0[model.nBodies - 1].r - dataGeneral.X_0[model.nBodies - 1].r).norm() < 1e-11);
    }
  }
}
