// The min-jerk blend against its closed form's properties: 0 and 1 at the ends (clamped beyond),
// symmetric about (½, ½), and zero velocity and acceleration at both ends (finite differences).
#include "stuntman/biped/min_jerk.hpp"

#include <catch2/catch.hpp>

using stuntman::biped::smooth;

TEST_CASE("min-jerk blend: ends, symmetry and flat ends", "[biped][min_jerk]") {
  CHECK(smooth(0.0) == 0.0);
  CHECK(smooth(1.0) == 1.0);
  CHECK(smooth(-0.3) == 0.0);
  CHECK(smooth(1.7) == 1.0);
  CHECK(smooth(0.5) == Approx(0.5).margin(1e-15));
  for (double x : {0.1, 0.25, 0.4}) CHECK(smooth(x) + smooth(1.0 - x) == Approx(1.0).margin(1e-14));
  const double h = 1e-5;
  for (double x : {0.0, 1.0}) {
    const double v = (smooth(x + h) - smooth(x - h)) / (2 * h);
    const double a = (smooth(x + h) - 2 * smooth(x) + smooth(x - h)) / (h * h);
    CHECK(v == Approx(0.0).margin(1e-7));
    CHECK(a == Approx(0.0).margin(1e-3));
  }
  // Peak velocity 15/8 at the middle (ds/dx = 30x²(1 − x)²).
  CHECK((smooth(0.5 + h) - smooth(0.5 - h)) / (2 * h) == Approx(1.875).margin(1e-6));
}
