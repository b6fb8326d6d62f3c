// One-dimensional Perlin gradient noise over time, for the balance controller's gaze (§4.2.1 of
// The Virtual Stuntman: "we apply Perlin noise [Perlin 1985] to the degrees of freedom of the
// neck that makes the character look around").
//
// noise(t): a smooth (C²) function of t with noise(k) = 0 at every integer k, values in about
// [-1, 1], and a gradient at each integer lattice point drawn from a permutation table shuffled
// by a seed, so two generators with the same seed give the same signal (runs stay deterministic;
// seed it from WorldSettings::seed). Interpolation uses Perlin's 2002 quintic fade
// 6t⁵ − 15t⁴ + 10t³ (Perlin, "Improving Noise", SIGGRAPH 2002).
//
// fractal(t): a sum of `octaves` noises, each at twice the frequency and `persistence` times the
// amplitude of the last, normalised back to about [-1, 1].
#pragma once

#include <array>
#include <cstdint>

namespace stuntman {

class PerlinNoise {
 public:
  explicit PerlinNoise(uint64_t seed = 1);

  // Noise at time t (in lattice units: one unit = one gradient cell), about [-1, 1].
  double noise(double t) const;
  // Octave sum, normalised to about [-1, 1].
  double fractal(double t, int octaves = 3, double persistence = 0.5) const;
  // A signal for a joint: lo + (hi − lo) · ½ (1 + fractal(t · frequencyHz)), in [lo, hi].
  double range(double t, double frequencyHz, double lo, double hi, int octaves = 2) const;

 private:
  std::array<uint8_t, 512> perm_{};
};

// A 64-bit mix of a seed and a name, so that each user of a world seed gets its own stream.
uint64_t mixSeed(uint64_t seed, const char* name);

}  // namespace stuntman
