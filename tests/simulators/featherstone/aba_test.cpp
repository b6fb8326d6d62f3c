// Forward dynamics by ABA against independent computations: CRBA-then-solve, the RNEA round trip,
// the power balance dE/dt = τ·v + external power, and the analytic pendulum.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

using namespace stuntman;
using namespace stuntman::fs;

namespace {

BodyForces randomForces(const Model& model, std::uint64_t seed) {
  BodyForces fext(model.nBodies, Vec6::Zero());
  Eigen::VectorXd r(3 * model.nBodies);
  randomVector(seed, r, 5.0);
  for (int i = 0; i < model.nBodies; i += 2) {
    addWorldForceAtPoint(fext, i, r.segment<3>(3 * i), Vec3(0.1 * i, 0.2, -0.3));
  }
  return fext;
}

}  // namespace

TEST_CASE("ABA equals CRBA-then-solve and round-trips through RNEA", "[featherstone][aba]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model);
    for (std::uint64_t s = 1; s <= 3; ++s) {
      Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv), C(model.nv), tauBack(model.nv);
      randomConfiguration(model, 100 + s, q);
      randomVector(200 + s, v, 2.0);
      randomVector(300 + s, tau, 10.0);
      const BodyForces fext = randomForces(model, 400 + s);

      aba(model, data, q, v, tau, &fext, qdd);

      // H q̈ = τ - C(q, v, fext)
      const Eigen::MatrixXd H = crba(model, data, q);
      biasForces(model, data, q, v, &fext, C);
      const Eigen::VectorXd qddCrba = H.llt().solve(tau - C);
      CHECK(testing::relativeError(qdd, qddCrba) < 1e-9);
      CHECK((H * qdd - (tau - C)).norm() < 1e-9 * (1.0 + tau.norm() + C.norm()));

      // RNEA(q, v, ABA(q, v, τ)) = τ
      rnea(model, data, q, v, qdd, &fext, tauBack);
      CHECK(testing::relativeError(tauBack, tau) < 1e-9);

      // And without external forces.
      aba(model, data, q, v, tau, nullptr, qdd);
      rnea(model, data, q, v, qdd, nullptr, tauBack);
      CHECK(testing::relativeError(tauBack, tau) < 1e-9);
    }
  }
}

TEST_CASE("ABA obeys the power balance dE/dt = τ·v + external power", "[featherstone][aba]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model), dp(model), dm(model);
    Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv);
    randomConfiguration(model, 7, q);
    randomVector(8, v, 2.0);
    randomVector(9, tau, 10.0);
    // A force at the world origin point of body 0's frame, to include external power.
    BodyForces fext(model.nBodies, Vec6::Zero());
    forwardKinematics(model, data, q, v);
    const Vec3 F(3.0, -2.0, 1.0), p_body(0.1, 0.2, 0.3);
    const int body = model.nBodies - 1;
    addWorldForceAtPoint(fext, body, F, pointPosition(data, body, p_body));
    aba(model, data, q, v, tau, &fext, qdd);
    const double power = tau.dot(v) + F.dot(pointVelocity(data, body, p_body));

    // Central differences along q(t) = q ⊕ (t v + t²/2 q̈), v(t) = v + t q̈, whose first derivatives
    // at t = 0 are the true ones; accelerations reach 1e3-1e4 on the light random bodies, so the
    // O(ε²) error is removed by Richardson extrapolation.
    auto rate = [&](double eps) {
      Eigen::VectorXd qp(model.nq), qm(model.nq);
      integrate(model, q, Eigen::VectorXd(eps * v + 0.5 * eps * eps * qdd), 1.0, qp);
      integrate(model, q, Eigen::VectorXd(-eps * v + 0.5 * eps * eps * qdd), 1.0, qm);
      forwardKinematics(model, dp, qp, Eigen::VectorXd(v + eps * qdd));
      forwardKinematics(model, dm, qm, Eigen::VectorXd(v - eps * qdd));
      const double Ep = kineticEnergy(model, dp, Eigen::VectorXd(v + eps * qdd)) + potentialEnergy(model, dp);
      const double Em = kineticEnergy(model, dm, Eigen::VectorXd(v - eps * qdd)) + potentialEnergy(model, dm);
      return (Ep - Em) / (2 * eps);
    };
    const double extrapolated = (4.0 * rate(1e-6) - rate(2e-6)) / 3.0;
    CHECK(extrapolated == Approx(power).margin(1e-7).epsilon(1e-7));
  }
}

TEST_CASE("ABA of a compound pendulum is the analytic θ̈", "[featherstone][aba]") {
  ModelDescription d;
  d.name = "pendulum";
  BodyDescription b;
  b.name = "bob";
  b.mass = 2.0;
  b.com = Vec3(0, -0.8, 0);
  b.inertia = Vec3(0.03, 0.01, 0.05).asDiagonal();
  JointDescription j;
  j.name = "pivot";
  j.type = JointType::Revolute;
  j.child = "bob";
  j.parentPosition = Vec3(0.2, 1.0, 0.0);
  j.axes[0] = Vec3::UnitZ();
  d.bodies.push_back(b);
  d.joints.push_back(j);
  const Model model = buildModel(d);
  Data data(model);
  Eigen::VectorXd q(1), v(1), tau(1), qdd(1);
  q << 0.7;
  v << 1.3;
  tau << 0.4;
  aba(model, data, q, v, tau, nullptr, qdd);
  // (I_zz + m l²) θ̈ = τ - m g l sin θ
  const double Ip = 0.05 + 2.0 * 0.8 * 0.8;
  CHECK(qdd[0] == Approx((0.4 - 2.0 * 9.81 * 0.8 * std::sin(0.7)) / Ip).epsilon(1e-13));

  // An armature a adds to the inertia the joint drives: (I_p + a) θ̈ = τ - m g l sin θ.
  d.joints[0].dofs = {DofDescription{.name = "pivot.angle", .armature = 0.3}};
  const Model geared = buildModel(d);
  REQUIRE(geared.hasArmature);
  Data gearedData(geared);
  aba(geared, gearedData, q, v, tau, nullptr, qdd);
  CHECK(qdd[0] == Approx((0.4 - 2.0 * 9.81 * 0.8 * std::sin(0.7)) / (Ip + 0.3)).epsilon(1e-13));
  Eigen::VectorXd tauBack(1);
  rnea(geared, gearedData, q, v, qdd, nullptr, tauBack);
  CHECK(tauBack[0] == Approx(0.4).epsilon(1e-13));
}

TEST_CASE("ABA of a free body is free fall plus the Euler equations", "[featherstone][aba]") {
  RandomTreeOptions options;
  options.bodies = 1;
  options.rootType = JointType::Free;
  const Model model = makeRandomTree(5, options);
  Data data(model);
  Eigen::VectorXd q, v(6), qdd(6), tau = Eigen::VectorXd::Zero(6);
  randomConfiguration(model, 1, q);
  randomVector(2, v, 3.0);
  aba(model, data, q, v, tau, nullptr, qdd);
  // The centre of mass falls with g whatever the rotation.
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, 6);
  const Vec3 c = model.I[0].com();
  forwardKinematics(model, data, q, v, qdd);
  CHECK((pointAcceleration(data, 0, c) - model.gravity).norm() < 1e-12);
  // Euler: I_c ω̇ + ω × I_c ω = 0 about the centre of mass.
  const Mat3 Ic = model.I[0].Ibar + model.I[0].m * skew(c) * skew(c);
  const Vec3 w = v.head<3>(), wd = qdd.head<3>();
  CHECK((Ic * wd + w.cross(Ic * w)).norm() < 1e-12);
}

TEST_CASE("ABA of a lone free body (Newton-Euler path) equals CRBA-then-solve", "[featherstone][aba]") {
  RandomTreeOptions options;
  options.bodies = 1;
  options.rootType = JointType::Free;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Model model = makeRandomTree(seed, options);
    Data data(model);
    Eigen::VectorXd q, v(6), tau(6), qdd(6), C(6), tauBack(6);
    randomConfiguration(model, 10 + seed, q);
    q.head<3>() += Vec3(20.0, -3.0, 5.0);
    randomVector(20 + seed, v, 3.0);
    randomVector(30 + seed, tau, 10.0);
    BodyForces fext(1, Vec6::Zero());
    addWorldForceAtPoint(fext, 0, Vec3(3.0, -2.0, 1.0), q.head<3>() + Vec3(0.1, 0.2, 0.3));
    addWorldTorque(fext, 0, Vec3(-0.5, 0.4, 0.2));
    aba(model, data, q, v, tau, &fext, qdd);
    const Eigen::MatrixXd H = crba(model, data, q);
    biasForces(model, data, q, v, &fext, C);
    CHECK(testing::relativeError(qdd, H.llt().solve(tau - C)) < 1e-10);
    rnea(model, data, q, v, qdd, &fext, tauBack);
    CHECK(testing::relativeError(tauBack, tau) < 1e-10);
  }
}
