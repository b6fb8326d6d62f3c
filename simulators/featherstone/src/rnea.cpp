// Recursive Newton-Euler algorithm: inverse dynamics τ = ID(q, q̇, q̈, f_ext).
//
// Reference: RBDA §5.3, Table 5.1 (p. 96). Body-i coordinates throughout:
//   forward:  v_i, c_i from forwardKinematics;  a_i = ^iX_λ a_λ + S_i q̈_i + c_i,  a_{-1} = -a_g
//             f_i = I_i a_i + v_i ×* I_i v_i - ^iX_0^* f_ext,i
//   backward: τ_i = S_i^T f_i;  f_λ += ^iX_λ^T f_i
// Gravity enters as the fictitious base acceleration -a_g, so every a_i carries that offset.
#include "stuntman/featherstone/rnea.hpp"

#include <stdexcept>

namespace stuntman::fs {

void rnea(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, ConstVecRef qdd, const BodyForces* fext,
          VecRef tau) {
  if (qdd.size() != model.nv || tau.size() != model.nv) {
    throw std::invalid_argument("featherstone: rnea qdd/tau size does not match the model");
  }
  if (fext && static_cast<int>(fext->size()) != model.nBodies) {
    throw std::invalid_argument("featherstone: rnea needs one external force per body");
  }
  forwardKinematics(model, data, q, v);
  const int n = model.nBodies;

  // Forward: accelerations and the net force each body needs.
  Vec6 aBase;
  aBase << Vec3::Zero(), -model.gravity;
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const int p = model.parent[i];
    Vec6 a = data.X_lambda[i].applyMotion(p < 0 ? aBase : data.a[p]) + data.c[i];
    for (int k = 0; k < joint.nv; ++k) a += data.S.col(joint.idxV + k) * qdd[joint.idxV + k];
    data.a[i] = a;
    const Inertia& I = model.I[i];
    data.f[i] = I.apply(a) + crossForce(data.v[i], I.apply(data.v[i]));
    if (fext) data.f[i] -= data.X_0[i].applyForce((*fext)[i]);
  }

  // Backward: project on the joint subspace, pass the rest to the parent.
  for (int i = n - 1; i >= 0; --i) {
    const Joint& joint = model.joints[i];
    for (int k = 0; k < joint.nv; ++k) {
      const int iv = joint.idxV + k;
      tau[iv] = data.S.col(iv).dot(data.f[i]) + model.armature[iv] * qdd[iv];
    }
    const int p = model.parent[i];
    if (p >= 0) data.f[p] += data.X_lambda[i].transposeApplyForce(data.f[i]);
  }
}

void biasForces(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, const BodyForces* fext, VecRef C) {
  rnea(model, data, q, v, data.zeroV, fext, C);
}

void gravityForces(const Model& model, Data& data, ConstVecRef q, VecRef G) {
  rnea(model, data, q, data.zeroV, data.zeroV, nullptr, G);
}

}  // namespace stuntman::fs
