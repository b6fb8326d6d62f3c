// The algorithms and integrator steps do not allocate: a counting global operator new.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../../support/allocation_counter.hpp"

using namespace stuntman;
using namespace stuntman::fs;

TEST_CASE("Algorithms and steps allocate nothing", "[featherstone][allocation]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model);
    Eigen::VectorXd q, v(model.nv), tau(model.nv), out(model.nv), q1(model.nq);
    randomConfiguration(model, 1, q);
    randomVector(2, v);
    randomVector(3, tau);
    BodyForces fext(model.nBodies, Vec6::Zero());
    Matrix3X J(3, model.nv);
    Rk4Integrator rk4(model);
    SemiImplicitEulerIntegrator euler(model);
    auto loads = [](double, const Eigen::VectorXd&, const Eigen::VectorXd& vs, const Data& d, Eigen::VectorXd& t,
                    BodyForces& f) {
      t = -0.1 * vs;
      addWorldForceAtPoint(f, 0, Vec3(1, 2, 3), pointPosition(d, 0, Vec3(0.1, 0, 0)));
    };

    const long before = stuntman::test::allocationCount();
    forwardKinematics(model, data, q, v, tau);
    aba(model, data, q, v, tau, &fext, out);
    rnea(model, data, q, v, out, &fext, tau);
    crba(model, data, q);
    biasForces(model, data, q, v, nullptr, out);
    pointJacobian(model, data, model.nBodies - 1, Vec3(0.1, 0.2, 0.3), J);
    integrate(model, q, v, 0.01, q1);
    difference(model, q, q1, out);
    (void)centreOfMass(model, data);
    (void)spatialMomentum(model, data);
    Eigen::VectorXd qs = q, vs = v;
    for (int k = 0; k < 3; ++k) {
      REQUIRE(rk4.step(0.001 * k, 0.001, qs, vs, loads).ok());
      REQUIRE(euler.step(0.001 * k, 0.001, qs, vs, loads).ok());
    }
    (void)stateHash(qs, vs);
    CHECK(stuntman::test::allocationCount() - before == 0);
  }
}

TEST_CASE("The planar pipeline allocates nothing after construction", "[featherstone][allocation]") {
  for (const auto& [name, model] : testing::planarModels()) {
    INFO(name);
    PlanarDynamics planar(model);
    Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv);
    randomConfiguration(model, 1, q);
    randomVector(2, v);
    randomVector(3, tau);
    std::vector<double> loads(6 * static_cast<size_t>(model.nBodies), 1.0);
    const long before = stuntman::test::allocationCount();
    planar.kinematics(q.data(), v.data());
    planar.accelerations(tau.data(), loads.data(), 6, qdd.data());
    (void)planar.originVelocity(model.nBodies - 1);
    CHECK(stuntman::test::allocationCount() - before == 0);
  }
}

TEST_CASE("The flat 3-D ABA allocates nothing after construction", "[featherstone][allocation]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model);
    SpatialDynamics fast(model);
    Eigen::VectorXd q, v(model.nv), tau(model.nv), qdd(model.nv);
    randomConfiguration(model, 1, q);
    randomVector(2, v);
    randomVector(3, tau);
    std::vector<double> loads(6 * static_cast<size_t>(model.nBodies), 1.0);
    forwardKinematicsForDynamics(model, data, q, v);
    const long before = stuntman::test::allocationCount();
    fast.accelerations(data, tau.data(), loads.data(), 6, qdd.data());
    fast.accelerations(data, tau.data(), nullptr, 6, qdd.data());
    fast.kinematics(q.data(), v.data());
    fast.accelerations(tau.data(), loads.data(), 6, qdd.data());
    (void)fast.pose(model.nBodies - 1);
    CHECK(stuntman::test::allocationCount() - before == 0);
  }
}
