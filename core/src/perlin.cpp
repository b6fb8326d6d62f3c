// 1-D Perlin gradient noise: see perlin.hpp for the method and references.
#include "stuntman/perlin.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman {

namespace {
// splitmix64 (Steele, Lea, Flood 2014): a well-mixed stream from any seed, for the shuffle.
uint64_t splitmix(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
}  // namespace

PerlinNoise::PerlinNoise(uint64_t seed) {
  // A Fisher–Yates shuffle of 0..255, repeated so that perm_[i + 1] never wraps.
  std::array<uint8_t, 256> p{};
  for (int i = 0; i < 256; ++i) p[static_cast<size_t>(i)] = static_cast<uint8_t>(i);
  uint64_t state = seed;
  for (size_t i = 255; i > 0; --i) std::swap(p[i], p[splitmix(state) % (i + 1)]);
  for (size_t i = 0; i < 512; ++i) perm_[i] = p[i & 255];
}

double PerlinNoise::noise(double t) const {
  // Lattice cell [i0, i0 + 1] and the offset inside it.
  const double cell = std::floor(t);
  const double x = t - cell;
  const int i0 = static_cast<int>(static_cast<int64_t>(cell) & 255);
  // Gradients in [-1, 1] from the permutation (16 levels, never 0), dotted with the offsets.
  auto gradient = [&](int i) { return (static_cast<double>(perm_[static_cast<size_t>(i)] & 15) - 7.5) / 7.5; };
  const double g0 = gradient(i0) * x;
  const double g1 = gradient(i0 + 1) * (x - 1.0);
  // Quintic blend; the 2× scale brings the 1-D range to about [-1, 1].
  return 2.0 * (g0 + fade(x) * (g1 - g0));
}

double PerlinNoise::fractal(double t, int octaves, double persistence) const {
  double sum = 0.0, amplitude = 1.0, norm = 0.0, frequency = 1.0;
  for (int k = 0; k < std::max(1, octaves); ++k) {
    // Each octave is shifted so that the lattice zeros of the octaves do not line up.
    sum += amplitude * noise(t * frequency + 17.31 * k);
    norm += amplitude;
    amplitude *= persistence;
    frequency *= 2.0;
  }
  return sum / norm;
}

double PerlinNoise::range(double t, double frequencyHz, double lo, double hi, int octaves) const {
  const double n = std::clamp(fractal(t * frequencyHz, octaves), -1.0, 1.0);
  return lo + (hi - lo) * 0.5 * (1.0 + n);
}

uint64_t mixSeed(uint64_t seed, const char* name) {
  // FNV-1a of the name, folded into the seed by one splitmix round.
  uint64_t h = 1469598103934665603ull;
  for (const char* c = name; *c; ++c) {
    h ^= static_cast<unsigned char>(*c);
    h *= 1099511628211ull;
  }
  uint64_t state = seed ^ h;
  return splitmix(state);
}

}  // namespace stuntman
