// sinCos against libm: within about an ulp over the range of joint angles and far beyond, exact
// at the quadrant boundaries' neighbours, and libm's own answers outside its range.
#include "stuntman/featherstone/sincos.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using stuntman::fs::sinCos;
using stuntman::fs::sinCos2;

TEST_CASE("sinCos is within an ulp of libm's sin and cos", "[featherstone][sincos]") {
  std::mt19937_64 rng(7);
  double worst = 0.0;
  auto check = [&](double x) {
    double s = 0.0, c = 0.0;
    sinCos(x, s, c);
    // 2.3e-16: one ulp at 1 (2.2e-16) and the reference's own half ulp.
    const double es = std::fabs(s - std::sin(x)), ec = std::fabs(c - std::cos(x));
    worst = std::max(worst, std::max(es, ec));
    INFO("x = " << x);
    REQUIRE(es <= 2.3e-16);
    REQUIRE(ec <= 2.3e-16);
  };
  for (double range : {1e-3, 1.0, 4.0, 50.0, 1e4, 9.9e4}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int k = 0; k < 100000; ++k) check(u(rng));
  }
  // Around the multiples of π/4 where the reduction switches quadrant and polynomial.
  for (int k = -400; k <= 400; ++k) {
    const double x = k * (M_PI / 4.0);
    for (double d = -1e-9; d <= 1e-9; d += 2.5e-10) check(x + d);
    check(std::nextafter(x, 1e9));
    check(std::nextafter(x, -1e9));
  }
  check(0.0);
  check(-0.0);
  check(1e-300);
  WARN("largest difference from libm: " << worst);
  double s = 1.0, c = 1.0;
  sinCos(-0.0, s, c);
  CHECK(s == 0.0);  // (its sign is not kept: a joint angle's -0 and +0 are the same pose)
  CHECK(c == 1.0);
}

TEST_CASE("sinCos leaves large and non-finite arguments to libm", "[featherstone][sincos]") {
  for (double x : {1e5, -3e7, 1e300}) {
    double s = 0.0, c = 0.0;
    sinCos(x, s, c);
    CHECK(s == std::sin(x));
    CHECK(c == std::cos(x));
  }
  double s = 0.0, c = 0.0;
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
  sinCos(std::numeric_limits<double>::infinity(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
}

TEST_CASE("sinCos2 gives sinCos's bits for both lanes", "[featherstone][sincos]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (int k = 0; k < 20000; ++k) {
    // One lane beyond libm's threshold now and then: both then go the scalar way.
    const double x[2] = {u(rng), k % 97 == 0 ? 3e6 : u(rng)};
    double s[2], c[2], s0, c0, s1, c1;
    sinCos2(x, s, c);
    sinCos(x[0], s0, c0);
    sinCos(x[1], s1, c1);
    INFO("x = " << x[0] << ", " << x[1]);
    REQUIRE(same(s[0], s0));
    REQUIRE(same(c[0], c0));
    REQUIRE(same(s[1], s1));
    REQUIRE(same(c[1], c1));
  }
}
