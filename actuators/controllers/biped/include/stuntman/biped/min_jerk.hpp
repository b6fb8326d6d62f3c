// The min-jerk blend s(x) = 10x³ − 15x⁴ + 6x⁵ from 0 to 1 over x ∈ [0, 1] (clamped outside): zero
// velocity and acceleration at both ends (Flash & Hogan 1985). The blend of both characters'
// controllers for poses, goals and hand-overs.
#pragma once

#include <algorithm>

namespace stuntman::biped {

inline double smooth(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
}

}  // namespace stuntman::biped
