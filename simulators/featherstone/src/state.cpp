// State snapshots and the FNV-1a state hash (Fowler, Noll, Vo; the 64-bit prime 2^40 + 2^8 + 0xb3).
#include "stuntman/featherstone/state.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace stuntman::fs {

void saveState(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v, double time,
               State& out) {
  out.q = q;
  out.v = v;
  out.time = time;
}

void restoreState(const State& saved, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v, double& time) {
  q = saved.q;
  v = saved.v;
  time = saved.time;
}

std::uint64_t hashDoubles(std::uint64_t hash, const double* x, std::size_t n) {
  constexpr std::uint64_t kPrime = 0x100000001b3ull;
  for (std::size_t k = 0; k < n; ++k) {
    double value = x[k];
    if (value == 0.0) value = 0.0;  // -0.0 == 0.0: both hash as +0.0
    if (std::isnan(value)) value = std::numeric_limits<double>::quiet_NaN();
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
    for (int b = 0; b < 8; ++b) {
      hash ^= (bits >> (8 * b)) & 0xffu;
      hash *= kPrime;
    }
  }
  return hash;
}

std::uint64_t stateHash(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::uint64_t h = hashDoubles(kFnvOffsetBasis, q.data(), static_cast<std::size_t>(q.size()));
  return hashDoubles(h, v.data(), static_cast<std::size_t>(v.size()));
}

}  // namespace stuntman::fs
