// sin and cos of one angle together, inline: the joint angles of the planar pipeline
// (planar_dynamics.cpp), where libm's sincos was ~15 % of the robot's dynamics.
//
// Method (the classic one, e.g. Muller, Elementary Functions, 2016, ch. 11): reduce x by
// k = round(x 2/π) with π/2 split in three parts (Cody & Waite 1980) — the first two with 33
// significant bits, so k·P1 and k·P2 are exact for |k| < 2^20 — then the Taylor series of sin
// and cos on |r| <= π/4, to r^17 and r^16 (the next terms are below 1e-19), and the quadrant's
// signs. Within about one ulp of the correctly rounded values for |x| < 1e5 (checked against libm
// in sincos_test.cpp); larger, infinite or NaN arguments go to libm.
#pragma once

#include <cmath>
#include <cstdint>

namespace stuntman::fs {

namespace detail {

// π/2 = P1 + P2 + P3 (digits of π; P1 and P2 truncated to 33 bits).
constexpr double kP1 = 0x1.921fb544p+0, kP2 = 0x1.0b4611a6p-34, kP3 = 0x1.3198a2e037073p-69;
constexpr double kTwoOverPi = 0.63661977236758134308;
// Rounds to nearest by the 1.5·2^52 shift (|x 2/π| < 2^51; no -ffast-math in this build).
constexpr double kShift = 0x1.8p52;

// k = round(x 2/π), the reduced r and the series of sin r and cos r, for a double or a vector of
// them (GCC's vector extension: the same IEEE operations lane by lane, so the same bits).
template <class T>
inline void reducedSinCos(T x, T& k, T& sr, T& cr) {
  k = (x * kTwoOverPi + kShift) - kShift;
  const T r = ((x - k * kP1) - k * kP2) - k * kP3;
  // The series in z = r², evaluated in Estrin's scheme (pairs, then pairs of pairs) rather than
  // Horner's: a third of the dependent multiplications, so the two series overlap with the rest.
  const T z = r * r, z2 = z * z, z4 = z2 * z2;
  const T s01 = -1.0 / 6.0 + z * (1.0 / 120.0), s23 = -1.0 / 5040.0 + z * (1.0 / 362880.0);
  const T s45 = -1.0 / 39916800.0 + z * (1.0 / 6227020800.0);
  const T s67 = -1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0);
  const T sPoly = (s01 + z2 * s23) + z4 * (s45 + z2 * s67);  // Σ (-1)^k z^(k-1) / (2k+1)!, k = 1..8
  sr = r + (r * z) * sPoly;
  const T c01 = 1.0 / 24.0 - z * (1.0 / 720.0), c23 = 1.0 / 40320.0 - z * (1.0 / 3628800.0);
  const T c45 = 1.0 / 479001600.0 - z * (1.0 / 87178291200.0);
  const T cPoly = (c01 + z2 * c23) + z4 * (c45 + z2 * (1.0 / 20922789888000.0));  // k = 2..8
  cr = (1.0 - 0.5 * z) + z2 * cPoly;
}

// The quadrant's signs and swap.
inline void quadrant(double k, double sr, double cr, double& s, double& c) {
  switch (static_cast<std::int64_t>(k) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace detail

inline void sinCos(double x, double& s, double& c) {
  if (!(std::fabs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double k, sr, cr;
  detail::reducedSinCos(x, k, sr, cr);
  detail::quadrant(k, sr, cr, s, c);
}

// sinCos of x[0] and x[1] at once, in the two lanes of an SSE2 register: bitwise the same as two
// sinCos calls in half the instructions.
inline void sinCos2(const double* x, double* s, double* c) {
  if (!(std::fabs(x[0]) < 1e5 && std::fabs(x[1]) < 1e5)) {
    sinCos(x[0], s[0], c[0]);
    sinCos(x[1], s[1], c[1]);
    return;
  }
  typedef double Pair __attribute__((vector_size(16)));
  const Pair xv = {x[0], x[1]};
  Pair k, sr, cr;
  detail::reducedSinCos(xv, k, sr, cr);
  detail::quadrant(k[0], sr[0], cr[0], s[0], c[0]);
  detail::quadrant(k[1], sr[1], cr[1], s[1], c[1]);
}

}  // namespace stuntman::fs
