// The paper's exponential joint-limit springs (Faloutsos et al. 2001, §3) against hand values.
#include "exponential_spring.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace stuntman::joint_limits;

TEST_CASE("exponential spring: the paper's force for a violation and a velocity", "[joint_limits]") {
  const ExponentialSpringSettings s;  // k_s^l 10, k_s^e 1, k_d 10, ε 0
  const double lower = -1.0, upper = 1.0;
  // 0.5 rad below the lower limit, still moving down at -0.5 rad/s: 10 (e^0.5 - 1) + 5 N*m, up.
  CHECK(exponentialSpringTorque(s, -1.5, -0.5, lower, upper) == Approx(10 * (std::exp(0.5) - 1) + 5));
  // Same violation, moving back up at +0.5 rad/s: the damper now opposes the return.
  CHECK(exponentialSpringTorque(s, -1.5, 0.5, lower, upper) == Approx(10 * (std::exp(0.5) - 1) - 5));
  // 0.3 rad above the upper limit, at rest: pushes down with 10 (e^0.3 - 1) N*m.
  CHECK(exponentialSpringTorque(s, 1.3, 0.0, lower, upper) == Approx(-10 * (std::exp(0.3) - 1)));
  // ... moving further up at 0.2 rad/s: the damper adds -2 N*m.
  CHECK(exponentialSpringTorque(s, 1.3, 0.2, lower, upper) == Approx(-10 * (std::exp(0.3) - 1) - 2));
  // Inside the range: nothing, even moving fast.
  CHECK(exponentialSpringTorque(s, 0.9, 5.0, lower, upper) == 0.0);
  CHECK(exponentialSpringTorque(s, -0.99, -5.0, lower, upper) == 0.0);
}

TEST_CASE("exponential spring: restoring on both sides, exponential growth, ε dead band", "[joint_limits]") {
  ExponentialSpringSettings s;
  s.stiffness = 20;
  s.exponent = 3;
  s.damping = 0;
  // Restoring: beyond the lower limit it pushes q up, beyond the upper it pushes q down.
  for (double x : {0.01, 0.1, 0.5, 1.0}) {
    CHECK(exponentialSpringTorque(s, -1 - x, 0, -1, 1) > 0);
    CHECK(exponentialSpringTorque(s, 1 + x, 0, -1, 1) < 0);
    // Symmetric in the violation.
    CHECK(exponentialSpringTorque(s, -1 - x, 0, -1, 1) == Approx(-exponentialSpringTorque(s, 1 + x, 0, -1, 1)));
  }
  // Small violations: ~ k_s^l k_s^e x; doubling a large violation more than doubles the force.
  CHECK(exponentialSpringTorque(s, 1.001, 0, -1, 1) == Approx(-20 * 3 * 0.001).epsilon(2e-3));
  CHECK(std::abs(exponentialSpringTorque(s, 2.0, 0, -1, 1)) > 2 * std::abs(exponentialSpringTorque(s, 1.5, 0, -1, 1)));
  // ε: violations up to ε do nothing.
  s.epsilon = 0.1;
  CHECK(exponentialSpringTorque(s, 1.05, -3, -1, 1) == 0.0);
  CHECK(exponentialSpringTorque(s, 1.15, 0, -1, 1) == Approx(-20 * (std::exp(3 * 0.15) - 1)));
}
