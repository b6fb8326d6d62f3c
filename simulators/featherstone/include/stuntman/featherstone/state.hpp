// Saving and restoring the dynamic state as plain vectors, and a run-to-run stable state hash.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace stuntman::fs {

struct State {
  Eigen::VectorXd q, v;  // sizes nq, nv
  double time = 0.0;     // s
};

// Copies (q, v, t) into `out`; allocates only if out's sizes differ from q's and v's.
void saveState(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
               double time, State& out);
// Copies the saved state back (q and v must already have the saved sizes).
void restoreState(const State& saved, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v, double& time);

// FNV-1a (64-bit) over the IEEE-754 bit patterns of q then v, each double fed as 8 little-endian
// bytes, with -0.0 taken as +0.0 and every NaN as one quiet NaN. The same numbers give the same
// hash on every run and platform; any bit of difference changes it.
std::uint64_t stateHash(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);
// Continue a hash with more doubles (start from kFnvOffsetBasis).
constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;
std::uint64_t hashDoubles(std::uint64_t hash, const double* x, std::size_t n);

}  // namespace stuntman::fs
