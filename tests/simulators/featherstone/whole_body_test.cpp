// Centre of mass, energies and momentum against sums written out by hand and finite differences.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

TEST_CASE("Centre of mass, its velocity and momentum against manual sums", "[featherstone][whole_body]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model), dp(model), dm(model);
    Eigen::VectorXd q, v(model.nv), qp(model.nq), qm(model.nq);
    randomConfiguration(model, 51, q);
    randomVector(52, v, 2.0);
    forwardKinematics(model, data, q, v);
    // Manual: Σ m_i (R_i c_i + p_i) / M from the world poses.
    Vec3 sum = Vec3::Zero();
    double mass = 0.0, T = 0.0, V = 0.0;
    Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
    for (int i = 0; i < model.nBodies; ++i) {
      const double m = model.I[i].m;
      const Vec3 c = bodyRotation(data, i) * model.I[i].com() + bodyPosition(data, i);
      const Vec3 vc = pointVelocity(data, i, model.I[i].com());
      const Vec3 w = bodyRotation(data, i) * data.v[i].head<3>();
      const Mat3 R = bodyRotation(data, i);
      const Vec3 cb = model.I[i].com();
      const Mat3 Ic = R * (model.I[i].Ibar + m * skew(cb) * skew(cb)) * R.transpose();
      sum += m * c;
      mass += m;
      T += 0.5 * m * vc.squaredNorm() + 0.5 * w.dot(Ic * w);
      V -= m * model.gravity.dot(c);
      linear += m * vc;
      angular += c.cross(m * vc) + Ic * w;
    }
    CHECK(mass == Approx(model.totalMass));
    CHECK((centreOfMass(model, data) - sum / mass).norm() < 1e-12);
    // The armature's energy: ½ a v² per DOF (the rotor turning with its joint).
    for (int k = 0; k < model.nv; ++k) T += 0.5 * model.armature[k] * v[k] * v[k];
    CHECK(kineticEnergy(model, data, v) == Approx(T).epsilon(1e-12));
    CHECK(potentialEnergy(model, data) == Approx(V).margin(1e-12).epsilon(1e-12));
    const Vec6 h = spatialMomentum(model, data);
    CHECK((h.tail<3>() - linear).norm() < 1e-11);
    CHECK((h.head<3>() - angular).norm() < 1e-11);
    // COM velocity against the finite difference of the COM position.
    const double eps = 1e-6;
    integrate(model, q, v, eps, qp);
    integrate(model, q, v, -eps, qm);
    forwardKinematics(model, dp, qp);
    forwardKinematics(model, dm, qm);
    const Vec3 fd = (centreOfMass(model, dp) - centreOfMass(model, dm)) / (2 * eps);
    CHECK((centreOfMassVelocity(model, data) - fd).norm() < 1e-7);
  }
}
