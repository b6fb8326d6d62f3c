// Integrators against analytic solutions and conservation laws: pendulum periods, RK4's fourth
// order on the group, energy and momentum, unit quaternions, the divergence guard, determinism.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <thread>

using namespace stuntman;
using namespace stuntman::fs;

namespace {

// A chain of n links swinging in 3D: revolute and ball joints, offsets off the axes.
ModelDescription chainDescription(int n, bool withBalls) {
  ModelDescription d;
  d.name = "chain";
  for (int i = 0; i < n; ++i) {
    BodyDescription b;
    b.name = "link" + std::to_string(i);
    b.mass = 1.0 + 0.3 * i;
    b.com = Vec3(0.05, -0.25, 0.02 * i);
    b.inertia = Vec3(0.02, 0.005, 0.02 + 0.001 * i).asDiagonal();
    JointDescription j;
    j.name = "j" + std::to_string(i);
    j.type = (withBalls && i % 2 == 1) ? JointType::Ball : JointType::Revolute;
    j.parent = i == 0 ? "" : "link" + std::to_string(i - 1);
    j.child = b.name;
    j.parentPosition = i == 0 ? Vec3::Zero() : Vec3(0.0, -0.5, 0.0);
    j.axes[0] = i % 3 == 0 ? Vec3::UnitZ() : Vec3(1, 0, 1).normalized();
    d.bodies.push_back(b);
    d.joints.push_back(j);
  }
  return d;
}

double energy(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  forwardKinematics(model, data, q, v);
  return kineticEnergy(model, data, v) + potentialEnergy(model, data);
}

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double ellipticK(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2.0 * a);
}

// Time of the first return of θ̇ to zero from above (one full period from rest at θ0 > 0).
double measuredPeriod(const Model& model, double theta0, double h) {
  Rk4Integrator rk4(model);
  Eigen::VectorXd q(1), v(1);
  q << theta0;
  v << 0.0;
  double t = 0.0;
  bool wasPositive = false;
  for (int n = 0; n < 10000000; ++n) {
    const double before = v[0];
    REQUIRE(rk4.step(t, h, q, v, NoLoads{}).ok());
    t += h;
    if (before > 0.0) wasPositive = true;
    if (wasPositive && before > 0.0 && v[0] <= 0.0) return t - h + h * before / (before - v[0]);
  }
  return -1.0;
}

template <class Integrator>
void simulate(const Model& model, Eigen::VectorXd& q, Eigen::VectorXd& v, double T, double h) {
  Integrator integrator(model);
  const int n = static_cast<int>(std::llround(T / h));
  for (int k = 0; k < n; ++k) REQUIRE(integrator.step(k * h, h, q, v, NoLoads{}).ok());
}

}  // namespace

TEST_CASE("RK4 pendulum period: small-amplitude formula and exact elliptic period", "[featherstone][integrators]") {
  const double m = 1.5, l = 0.9, Izz = 0.02;
  const Model model = buildModel(testing::pendulumDescription(m, l, Izz));
  // T = 4 sqrt(I_p / (m g l)) K(sin(θ0/2)), I_p = I_zz + m l² (compound pendulum).
  const double omega0 = std::sqrt(m * 9.81 * l / (Izz + m * l * l));
  const double small = measuredPeriod(model, 0.01, 1e-3);
  CHECK(small == Approx(2.0 * M_PI / omega0).epsilon(2e-5));  // the O(θ0²/16) correction is 6e-6
  const double theta0 = 2.0;
  const double exact = 4.0 / omega0 * ellipticK(std::sin(0.5 * theta0));
  CHECK(measuredPeriod(model, theta0, 1e-3) == Approx(exact).epsilon(1e-8));
  // And the large-amplitude period is measurably longer than the small-amplitude one.
  CHECK(exact > 1.2 * 2.0 * M_PI / omega0);
}

TEST_CASE("RK4 is fourth order, also on quaternions (halving h cuts the error ~16x)", "[featherstone][integrators]") {
  RandomTreeOptions options;
  options.bodies = 8;
  options.rootType = JointType::Free;
  for (std::uint64_t seed : {3u, 4u}) {
    INFO("seed " << seed);
    const Model model = makeRandomTree(seed, options);
    Eigen::VectorXd q0, v0(model.nv);
    randomConfiguration(model, seed, q0);
    randomVector(seed + 1, v0, 1.0);
    const double T = 0.4;
    Eigen::VectorXd qRef = q0, vRef = v0;
    simulate<Rk4Integrator>(model, qRef, vRef, T, 0.02 / 32);
    double errors[2];
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd q = q0, v = v0, dq(model.nv);
      simulate<Rk4Integrator>(model, q, v, T, 0.02 / (1 << k));
      difference(model, qRef, q, dq);
      errors[k] = dq.norm() + (v - vRef).norm();
    }
    INFO("errors " << errors[0] << " " << errors[1]);
    CHECK(errors[0] / errors[1] >= 12.0);
    CHECK(errors[0] / errors[1] <= 20.0);
  }
}

TEST_CASE("Semi-implicit Euler is first order", "[featherstone][integrators]") {
  const Model model = buildModel(chainDescription(4, true));
  Eigen::VectorXd q0 = neutralConfiguration(model), v0(model.nv);
  randomVector(5, v0, 1.0);
  Eigen::VectorXd qRef = q0, vRef = v0;
  simulate<Rk4Integrator>(model, qRef, vRef, 0.5, 1e-4);
  double errors[2];
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd q = q0, v = v0, dq(model.nv);
    simulate<SemiImplicitEulerIntegrator>(model, q, v, 0.5, 1e-3 / (1 << k));
    difference(model, qRef, q, dq);
    errors[k] = dq.norm() + (v - vRef).norm();
  }
  CHECK(errors[0] / errors[1] == Approx(2.0).margin(0.3));
}

TEST_CASE("Energy of an undamped chain: RK4 drift tiny, semi-implicit Euler error first order",
          "[featherstone][integrators]") {
  const Model model = buildModel(chainDescription(5, false));
  Data data(model);
  Eigen::VectorXd q0(model.nv), v0 = Eigen::VectorXd::Zero(model.nv);
  q0 << 1.2, -0.5, 0.8, 0.3, -1.0;
  const double E0 = energy(model, data, q0, v0);
  const double scale = model.totalMass * 9.81 * 2.5;  // m g × chain length

  SECTION("RK4") {
    Rk4Integrator rk4(model);
    Eigen::VectorXd q = q0, v = v0;
    double worst = 0.0;
    for (int k = 0; k < 5000; ++k) {
      REQUIRE(rk4.step(k * 1e-3, 1e-3, q, v, NoLoads{}).ok());
      worst = std::max(worst, std::abs(energy(model, data, q, v) - E0));
    }
    CHECK(worst / scale < 1e-7);
  }
  SECTION("semi-implicit Euler") {
    // The velocity-first form is symplectic only for a constant mass matrix (next test); on a
    // chain, whose H(q) varies, its energy error drifts at O(h): check that order and a bound.
    double worst[2] = {0.0, 0.0};
    for (int r = 0; r < 2; ++r) {
      const double h = 2e-4 / (1 << r);
      SemiImplicitEulerIntegrator euler(model);
      Eigen::VectorXd q = q0, v = v0;
      for (int k = 0; k < static_cast<int>(std::lround(2.0 / h)); ++k) {
        REQUIRE(euler.step(k * h, h, q, v, NoLoads{}).ok());
        worst[r] = std::max(worst[r], std::abs(energy(model, data, q, v) - E0));
      }
    }
    INFO("worst " << worst[0] << " " << worst[1]);
    CHECK(worst[0] / scale < 2e-3);
    CHECK(worst[0] / worst[1] == Approx(2.0).margin(0.4));
  }
}

TEST_CASE("Semi-implicit Euler on a pendulum: symplectic, energy error bounded and not growing",
          "[featherstone][integrators]") {
  // One hinge: constant inertia about the axis, a separable Hamiltonian, for which velocity-first
  // Euler is the symplectic Euler method.
  const Model model = buildModel(testing::pendulumDescription(1.5, 0.9, 0.02));
  Data data(model);
  Eigen::VectorXd q(1), v(1);
  q << 2.0;
  v << 0.0;
  const double E0 = energy(model, data, q, v);
  SemiImplicitEulerIntegrator euler(model);
  const int n = 200000;  // 200 s, about 90 periods
  double worstEarly = 0.0, worstLate = 0.0;
  for (int k = 0; k < n; ++k) {
    REQUIRE(euler.step(k * 1e-3, 1e-3, q, v, NoLoads{}).ok());
    const double err = std::abs(energy(model, data, q, v) - E0);
    if (k < n / 10) worstEarly = std::max(worstEarly, err);
    if (k >= n - n / 10) worstLate = std::max(worstLate, err);
  }
  INFO("early " << worstEarly << " late " << worstLate);
  CHECK(worstLate / std::abs(E0) < 1e-2);
  CHECK(worstLate < 1.2 * worstEarly);
}

TEST_CASE("A free-floating tree without gravity conserves its spatial momentum", "[featherstone][integrators]") {
  RandomTreeOptions options;
  options.bodies = 10;
  options.rootType = JointType::Free;
  Model model = makeRandomTree(8, options);
  model.gravity.setZero();
  Data data(model);
  Eigen::VectorXd q, v(model.nv);
  randomConfiguration(model, 9, q);
  randomVector(10, v, 1.0);
  // Internal joint torques (a PD servo on every DOF) do not change the momentum either.
  auto servo = [&](double, const Eigen::VectorXd&, const Eigen::VectorXd& vs, const Data&, Eigen::VectorXd& tau,
                   BodyForces&) {
    for (const Joint& j : model.joints) {
      if (j.type != JointType::Free) {
        for (int k = 0; k < j.nv; ++k) tau[j.idxV + k] = -0.5 * vs[j.idxV + k];
      }
    }
  };
  forwardKinematics(model, data, q, v);
  const Vec6 h0 = spatialMomentum(model, data);
  Rk4Integrator rk4(model);
  for (int k = 0; k < 2000; ++k) REQUIRE(rk4.step(k * 1e-3, 1e-3, q, v, servo).ok());
  forwardKinematics(model, data, q, v);
  CHECK((spatialMomentum(model, data) - h0).norm() < 1e-9 * (1.0 + h0.norm()));
}

TEST_CASE("Quaternions stay unit over a long tumbling run", "[featherstone][integrators]") {
  RandomTreeOptions options;
  options.bodies = 6;
  options.rootType = JointType::Free;
  options.jointTypes = {JointType::Ball, JointType::Free, JointType::Revolute};  // no unbounded slides
  Model model = makeRandomTree(12, options);
  model.gravity.setZero();
  Eigen::VectorXd q, v(model.nv);
  randomConfiguration(model, 13, q);
  randomVector(14, v, 8.0);
  Rk4Integrator rk4(model);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    REQUIRE(rk4.step(k * 1e-3, 1e-3, q, v, NoLoads{}).ok());
    for (const Joint& j : model.joints) {
      if (j.type == JointType::Ball) worst = std::max(worst, std::abs(q.segment<4>(j.idxQ).norm() - 1.0));
      if (j.type == JointType::Free) worst = std::max(worst, std::abs(q.segment<4>(j.idxQ + 3).norm() - 1.0));
    }
  }
  CHECK(worst < 1e-14);
}

TEST_CASE("The divergence guard reports a NaN or a blow-up and keeps the last finite state",
          "[featherstone][integrators]") {
  const Model model = buildModel(skeletonDescription());
  Eigen::VectorXd q = neutralConfiguration(model), v = Eigen::VectorXd::Zero(model.nv);
  const int knee = model.bodyIndex("shank_l");
  const int kneeDof = model.joints[knee].idxV;

  SECTION("NaN torque") {
    Rk4Integrator rk4(model);
    auto loads = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, const Data&, Eigen::VectorXd& tau,
                     BodyForces&) {
      if (t >= 0.047) tau[kneeDof] = std::nan("");
    };
    double t = 0.0;
    StepStatus status;
    Eigen::VectorXd qLast, vLast;
    for (int k = 0; k < 100 && status.ok(); ++k, t += 0.01) {
      qLast = q;
      vLast = v;
      status = rk4.step(t, 0.01, q, v, loads);
      if (!status.ok()) break;
    }
    REQUIRE_FALSE(status.ok());
    CHECK(status.time == Approx(0.04));  // the step whose last stage reaches t = 0.05 > 0.047
    CHECK(std::string(status.reason) == "not finite");
    CHECK(status.body >= 0);
    CHECK(status.bodyName == model.bodyNames[status.body]);
    CHECK(q == qLast);
    CHECK(v == vLast);
    CHECK(q.allFinite());
  }
  SECTION("exploding velocity") {
    SemiImplicitEulerIntegrator euler(model, IntegratorSettings{100.0});
    auto loads = [&](double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Data&, Eigen::VectorXd& tau,
                     BodyForces&) { tau[kneeDof] = 1e7; };
    const Eigen::VectorXd q0 = q, v0 = v;
    const StepStatus status = euler.step(0.0, 0.01, q, v, loads);
    REQUIRE_FALSE(status.ok());
    CHECK(std::string(status.reason) == "speed above bound");
    CHECK(q == q0);
    CHECK(v == v0);
  }
}

TEST_CASE("Same run twice gives the same state hash, also on concurrent Data", "[featherstone][integrators]") {
  const Model model = buildModel(skeletonDescription());
  auto run = [&model](double push) {
    Eigen::VectorXd q = neutralConfiguration(model), v = Eigen::VectorXd::Zero(model.nv);
    q[1] = 1.0;
    // A PD servo to rest and a penalty floor at y = 0 under each foot: state-dependent loads.
    const int feet[] = {model.bodyIndex("foot_l"), model.bodyIndex("foot_r")};
    auto loads = [&](double, const Eigen::VectorXd& qs, const Eigen::VectorXd& vs, const Data& data,
                     Eigen::VectorXd& tau, BodyForces& fext) {
      for (int k = 6; k < model.nv; ++k) tau[k] = -50.0 * qs[k + 1] - 1.0 * vs[k];
      for (int foot : feet) {
        const Vec3 p = pointPosition(data, foot, Vec3(0.1, -0.06, 0));
        if (p.y() < 0.0) {
          const Vec3 vel = pointVelocity(data, foot, Vec3(0.1, -0.06, 0));
          addWorldForceAtPoint(fext, foot, Vec3(-50.0 * vel.x(), -2e4 * p.y() - 500.0 * vel.y(), -50.0 * vel.z()), p);
        }
      }
      addWorldForceAtPoint(fext, 0, Vec3(push, 0, 0), bodyPosition(data, 0));
    };
    Rk4Integrator rk4(model);
    for (int k = 0; k < 1000; ++k) {
      if (!rk4.step(k * 1e-3, 1e-3, q, v, loads).ok()) return std::uint64_t{0};  // no REQUIRE: threads
    }
    return stateHash(q, v);
  };
  const std::uint64_t a = run(10.0), b = run(10.0), c = run(10.000001);
  CHECK(a != 0);
  CHECK(a == b);
  CHECK(a != c);
  std::uint64_t t1 = 0, t2 = 0;
  std::thread th1([&] { t1 = run(10.0); });
  std::thread th2([&] { t2 = run(10.000001); });
  th1.join();
  th2.join();
  CHECK(t1 == a);
  CHECK(t2 == c);
}
