// Composite-rigid-body algorithm: the joint-space inertia matrix H(q).
//
// Reference: RBDA §6.2, Table 6.2 (p. 109). Body-i coordinates:
//   I^c_i = I_i + Σ_{children j} ^jX_i^T I^c_j ^jX_i       composite inertia of the subtree at i
//   F = I^c_i S_i;  H_ii = S_i^T F
//   walking j up from i to the root:  F = ^jX_λ(j)^T F;  H_{λ(j) i} = S_λ(j)^T F (and symmetric)
// Composite inertias of rigid bodies are rigid-body inertias, so I^c stays in compact (m, h, Ī)
// form and is moved with the formula of RBDA Table 2.5 instead of 6×6 products.
#include "stuntman/featherstone/crba.hpp"

#include <array>

namespace stuntman::fs {

const Eigen::MatrixXd& crba(const Model& model, Data& data, ConstVecRef q) {
  forwardKinematics(model, data, q);
  const int n = model.nBodies;
  Eigen::MatrixXd& H = data.H;

  // Composite inertias, leaves to root.
  for (int i = 0; i < n; ++i) data.Ic[i] = model.I[i];
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    if (p >= 0) data.Ic[p] += data.Ic[i].transposeTransformed(data.X_lambda[i]);
  }

  // H by columns of each joint, propagating F = I^c S up the ancestors.
  std::array<Vec6, 6> F;
  for (int i = 0; i < n; ++i) {
    const Joint& ji = model.joints[i];
    const int ki = ji.nv;
    if (ki == 0) continue;
    for (int k = 0; k < ki; ++k) F[k] = data.Ic[i].apply(data.S.col(ji.idxV + k));
    for (int r = 0; r < ki; ++r) {
      for (int k = 0; k < ki; ++k) H(ji.idxV + r, ji.idxV + k) = data.S.col(ji.idxV + r).dot(F[k]);
      H(ji.idxV + r, ji.idxV + r) += model.armature[ji.idxV + r];
    }
    for (int j = i; model.parent[j] >= 0;) {
      for (int k = 0; k < ki; ++k) F[k] = data.X_lambda[j].transposeApplyForce(F[k]);
      j = model.parent[j];
      const Joint& jj = model.joints[j];
      for (int r = 0; r < jj.nv; ++r) {
        for (int k = 0; k < ki; ++k) {
          const double h = data.S.col(jj.idxV + r).dot(F[k]);
          H(jj.idxV + r, ji.idxV + k) = h;
          H(ji.idxV + k, jj.idxV + r) = h;
        }
      }
    }
  }
  return H;
}

}  // namespace stuntman::fs
