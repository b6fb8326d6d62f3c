// Inverse dynamics: static equilibrium against the point Jacobian (J^T F), and the analytic pendulum.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

TEST_CASE("RNEA at rest: gravity and external forces are J^T of the forces", "[featherstone][rnea]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model);
    Eigen::VectorXd q, tau(model.nv), G(model.nv);
    randomConfiguration(model, 3, q);
    forwardKinematics(model, data, q);
    // τ = Σ_i -J_ci^T m_i g (gravity at each centre of mass) - J_p^T F (the external force).
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(model.nv);
    Matrix3X J(3, model.nv);
    for (int i = 0; i < model.nBodies; ++i) {
      pointJacobian(model, data, i, model.I[i].com(), J);
      expected -= J.transpose() * (model.I[i].m * model.gravity);
    }
    gravityForces(model, data, q, G);
    CHECK(testing::relativeError(G, expected) < 1e-12);

    BodyForces fext(model.nBodies, Vec6::Zero());
    const int body = model.nBodies / 2;
    const Vec3 F(1.0, 2.0, -3.0), p(0.2, -0.1, 0.05);
    addWorldForceAtPoint(fext, body, F, pointPosition(data, body, p));
    pointJacobian(model, data, body, p, J);
    expected -= J.transpose() * F;
    rnea(model, data, q, data.zeroV, data.zeroV, &fext, tau);
    CHECK(testing::relativeError(tau, expected) < 1e-12);
  }
}

TEST_CASE("RNEA of a compound pendulum is the analytic torque", "[featherstone][rnea]") {
  RandomTreeOptions options;
  options.bodies = 1;
  options.rootType = JointType::Revolute;
  const Model model = makeRandomTree(9, options);
  Data data(model);
  Eigen::VectorXd q(1), v(1), a(1), tau(1);
  q << 0.4;
  v << -2.0;
  a << 1.5;
  rnea(model, data, q, v, a, nullptr, tau);
  // About the fixed axis: τ = I_axis θ̈ - (m c × g)·axis, with c the world centre of mass offset.
  const Vec3 axis = model.joints[0].axes[0];
  forwardKinematics(model, data, q);
  const Mat3 R = bodyRotation(data, 0);
  const double Iaxis = axis.dot(model.I[0].Ibar * axis);  // about the joint origin
  const Vec3 cWorld = R * model.I[0].com();
  const double gravityTorque = (model.I[0].m * cWorld.cross(model.gravity)).dot(R * axis);
  CHECK(tau[0] == Approx(Iaxis * 1.5 - gravityTorque).epsilon(1e-12));
}
