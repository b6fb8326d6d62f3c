// Joint-space inertia: kinetic energy, symmetry and definiteness, and columns by RNEA.
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

using namespace stuntman;
using namespace stuntman::fs;

TEST_CASE("CRBA: ½ v^T H v is the kinetic energy, H is SPD and its columns are RNEA differences",
          "[featherstone][crba]") {
  for (const auto& [name, model] : testing::crossCheckModels()) {
    INFO(name);
    Data data(model);
    Eigen::VectorXd q, v(model.nv), G(model.nv), col(model.nv), e(model.nv);
    randomConfiguration(model, 41, q);
    randomVector(42, v, 2.0);
    const Eigen::MatrixXd H = crba(model, data, q);
    CHECK((H - H.transpose()).norm() < 1e-12 * H.norm());
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff() > 0.0);
    forwardKinematics(model, data, q, v);
    CHECK(0.5 * v.dot(H * v) == Approx(kineticEnergy(model, data, v)).epsilon(1e-12));
    gravityForces(model, data, q, G);
    for (int k = 0; k < model.nv; ++k) {
      e.setZero();
      e[k] = 1.0;
      rnea(model, data, q, data.zeroV, e, nullptr, col);
      CHECK((col - G - H.col(k)).norm() < 1e-11 * (1.0 + H.norm()));
    }
  }
}
