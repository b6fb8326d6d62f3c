// State snapshots and the state hash.
#include "stuntman/featherstone/state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace stuntman::fs;

TEST_CASE("stateHash is FNV-1a over the doubles, -0.0 as 0.0, sensitive to one ulp", "[featherstone][state]") {
  Eigen::VectorXd q(3), v(2);
  q << 1.0, -2.5, 0.0;
  v << 3.25, 1e-300;
  const std::uint64_t h = stateHash(q, v);
  CHECK(h == stateHash(q, v));
  // The empty hash is the FNV offset basis; one zero double is 8 zero bytes.
  CHECK(stateHash(Eigen::VectorXd(0), Eigen::VectorXd(0)) == kFnvOffsetBasis);
  std::uint64_t zero = kFnvOffsetBasis;
  for (int b = 0; b < 8; ++b) zero = (zero ^ 0u) * 0x100000001b3ull;
  CHECK(stateHash(Eigen::VectorXd::Zero(1), Eigen::VectorXd(0)) == zero);
  Eigen::VectorXd qn = q;
  qn[2] = -0.0;
  CHECK(stateHash(qn, v) == h);
  qn[2] = std::nextafter(0.0, 1.0);
  CHECK(stateHash(qn, v) != h);
  Eigen::VectorXd vn = v;
  vn[0] = std::nextafter(v[0], 10.0);
  CHECK(stateHash(q, vn) != h);
  // q and v are not interchangeable.
  CHECK(stateHash(v, q) != h);
  // Every NaN hashes alike.
  Eigen::VectorXd a(1), b(1);
  a << std::numeric_limits<double>::quiet_NaN();
  b << -std::numeric_limits<double>::quiet_NaN();
  CHECK(stateHash(a, v) == stateHash(b, v));
}

TEST_CASE("saveState / restoreState round trip", "[featherstone][state]") {
  Eigen::VectorXd q = Eigen::VectorXd::Random(7), v = Eigen::VectorXd::Random(6);
  State s;
  saveState(q, v, 1.25, s);
  const Eigen::VectorXd q0 = q, v0 = v;
  q.setZero();
  v.setOnes();
  double t = 0.0;
  restoreState(s, q, v, t);
  CHECK(q == q0);
  CHECK(v == v0);
  CHECK(t == 1.25);
}
