// Articulated-body algorithm: forward dynamics q̈ = FD(q, q̇, τ, f_ext).
//
// Reference: Featherstone, Rigid Body Dynamics Algorithms (RBDA), 2008, §7.3, Table 7.1 (p. 132).
// Symbols, for body i:
//   X_lambda = ^iX_λ(i)   parent to body transform (data.X_lambda, from forwardKinematics)
//   S_i                   joint motion subspace, 6×k_i
//   v_i, c_i              body velocity; velocity-product acceleration c_J + v_i × v_J
//   IA_i, pA_i            articulated-body inertia and bias force of the subtree rooted at i
//   U_i = IA_i S_i        D_i = S_i^T U_i (k×k)        u_i = τ_i - S_i^T pA_i
//   Ia, pa                what the subtree passes to its parent through joint i:
//                         Ia = IA_i - U_i D_i^{-1} U_i^T,  pa = pA_i + Ia c_i + U_i D_i^{-1} u_i
// Pass 1 (forwardKinematics + the first loop here): v_i, c_i; IA_i = I_i,
//        pA_i = v_i ×* I_i v_i - f_ext,i.
// Pass 2 (leaves to root): U, D, u; IA_λ += Ia, pA_λ += pa.
// Pass 3 (root to leaves): a'_i = a_λ + c_i, q̈_i = D_i^{-1}(u_i - U_i^T a'_i),
//        a_i = a'_i + S_i q̈_i, with a_{-1} = -a_g (gravity as a base acceleration, RBDA §5.3).
//
// Coordinates. The book writes each body's quantities in its own frame, so that passes 2 and 3
// move them with ^iX_λ (X^T Ia X costs ~20 3×3 products per body). The recurrences relate spatial
// vectors and hold in any single coordinate frame: here every quantity of passes 2-3 is in F, a frame with the world's axes and its origin at body 0's origin, so the
// transforms drop out (IA_λ += Ia is a sum) and only pass 1 changes frame, once per body:
//   S_i^F = ^FX_i S_i,  v_i^F = ^FX_i v_i,  c_i^F = ^FX_i c_i,
//   I_i^F: Ī = R I_com R^T + m (|c|² 1 - c c^T), h = m c, with c the centre of mass in F.
// F's origin follows the root instead of sitting at the world origin so that the moments stay
// small (a character 100 m from the origin loses no digits).
//
// Multi-DOF joints are one joint with a k×k D (k = 2, 3, 6), inverted in closed form or by a small
// unrolled Cholesky; root joints skip Ia and pa, which have no parent to go to.
//
// A planar model (every joint in the world x-y plane, Model::planar) takes the same passes in the
// plane's 3-D algebra instead (planar_aba.cpp); a lone free body, the Newton-Euler equations.
#include "stuntman/featherstone/aba.hpp"
#include "stuntman/featherstone/planar_aba.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace stuntman::fs {

namespace {

template <int K>
using MatK = Eigen::Matrix<double, K, K>;
template <int K>
using VecK = Eigen::Matrix<double, K, 1>;

// D^{-1} for a symmetric positive definite k×k D.
template <int K>
MatK<K> inverseSpd(const MatK<K>& D) {
  if constexpr (K == 1) {
    return MatK<1>::Constant(1.0 / D(0, 0));
  } else if constexpr (K == 2) {
    const double det = D(0, 0) * D(1, 1) - D(0, 1) * D(1, 0);
    MatK<2> inv;
    inv << D(1, 1), -D(0, 1), -D(1, 0), D(0, 0);
    return inv / det;
  } else if constexpr (K == 3) {
    return D.inverse();  // cofactors
  } else {
    // D = L L^T, D^{-1} = L^{-T} L^{-1}; plain loops of fixed length, unrolled by the compiler.
    MatK<K> L = MatK<K>::Zero();
    for (int j = 0; j < K; ++j) {
      double d = D(j, j);
      for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
      L(j, j) = std::sqrt(d);
      const double inv = 1.0 / L(j, j);
      for (int i = j + 1; i < K; ++i) {
        double s = D(i, j);
        for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
        L(i, j) = s * inv;
      }
    }
    MatK<K> Linv = MatK<K>::Zero();
    for (int j = 0; j < K; ++j) {
      Linv(j, j) = 1.0 / L(j, j);
      for (int i = j + 1; i < K; ++i) {
        double s = 0.0;
        for (int k = j; k < i; ++k) s -= L(i, k) * Linv(k, j);
        Linv(i, j) = s / L(i, i);
      }
    }
    return Linv.transpose() * Linv;
  }
}

// Pass 2 for joint i of K DOF (all in F).
template <int K>
void backward(const Model& model, Data& data, int i, const double* tau) {
  const int iv = model.joints[i].idxV, p = model.parent[i];
  const auto S = data.S_F.template middleCols<K>(iv);
  auto U = data.U.template middleCols<K>(iv);
  const Mat6& IA = data.IA[i];
  U.noalias() = IA * S;
  MatK<K> D = S.transpose() * U;
  D.diagonal() += model.armature.template segment<K>(iv);  // the joint's own inertia (RBDA §7.3 with the rotor)
  const MatK<K> Dinv = inverseSpd<K>(D);
  data.Dinv[i].template topLeftCorner<K, K>() = Dinv;
  const VecK<K> u = Eigen::Map<const VecK<K>>(tau + iv) - S.transpose() * data.pA[i];
  data.u.template segment<K>(iv) = u;
  if (p < 0) return;
  // IA_λ += IA - U D⁻¹ U^T;  pA_λ += pA + Ia c + U D⁻¹ u  with  Ia c = IA c - U D⁻¹ U^T c.
  const Eigen::Matrix<double, 6, K> UDinv = U * Dinv;
  const Vec6& c = data.c_F[i];
  Vec6 pa = data.pA[i];
  pa.noalias() += IA * c;
  pa.noalias() += UDinv * (u - U.transpose() * c);
  data.pA[p] += pa;
  Mat6& IAp = data.IA[p];
  IAp += IA;
  IAp.noalias() -= UDinv * U.transpose();
}

// Pass 3 for joint i of K DOF: q̈ = D^{-1}(u - U^T a'), a = a' + S q̈.
template <int K>
void forward(const Joint& joint, Data& data, int i, const Vec6& aPrime, double* qdd) {
  const int iv = joint.idxV;
  const auto U = data.U.template middleCols<K>(iv);
  const VecK<K> qddi = data.Dinv[i].template topLeftCorner<K, K>() *
                       (data.u.template segment<K>(iv) - U.transpose() * aPrime);
  Eigen::Map<VecK<K>>(qdd + iv) = qddi;
  data.a_F[i] = aPrime;
  data.a_F[i].noalias() += data.S_F.template middleCols<K>(iv) * qddi;
}

// A lone body on a Free root (a thrown ball, a prop): the Newton-Euler equations in body
// coordinates about the centre of mass c instead of the 6×6 articulated passes. With S = 1 and
// a' = [0; -E g] (the base acceleration -a_g in body coordinates):
//   f = τ + f_ext - v ×* I v  (body coordinates, about the origin)
//   α = I_c^{-1} (n - c × f_lin),  a_o = f_lin / m + c × α,  q̈ = [α; a_o] - a'.
void freeBody(const Model& model, Data& data, const double* tau, const BodyForces* fext, double* qdd) {
  const Transform& X = data.X_0[0];
  const Inertia& I = model.I[0];
  const Vec6& v = data.v[0];
  Vec6 f = Eigen::Map<const Vec6>(tau) - crossForce(v, I.apply(v));
  if (fext) f += X.applyForce((*fext)[0]);
  const Vec3 c = model.com[0];
  const Vec3 alpha = model.inertiaAtComInverse[0] * (f.head<3>() - c.cross(f.tail<3>()));
  Vec6 aPrime;
  aPrime << Vec3::Zero(), -(X.E * model.gravity);
  Vec6 a;  // body acceleration with the -a_g offset
  a << alpha, f.tail<3>() / I.m + c.cross(alpha);
  Eigen::Map<Vec6> out(qdd);
  out = a - aPrime;
  data.a_F[0] = Transform::make(X.E, Vec3::Zero()).inverseApplyMotion(a);
}

}  // namespace

void abaAfterKinematics(const Model& model, Data& data, ConstVecRef tau, const BodyForces* fext, VecRef qdd,
                        bool bodyAccelerations) {
  if (tau.size() != model.nv || qdd.size() != model.nv) {
    throw std::invalid_argument("featherstone: aba tau/qdd size does not match the model");
  }
  if (fext && static_cast<int>(fext->size()) != model.nBodies) {
    throw std::invalid_argument("featherstone: aba needs one external force per body");
  }
  // A planar model under in-plane gravity: the same accelerations from 3-vectors (planar_aba.hpp).
  if (model.planar && model.gravity.z() == 0.0) {
    planarAbaAfterKinematics(model, data, tau, fext, qdd, bodyAccelerations);
    return;
  }
  if (model.nBodies == 1 && model.joints[0].type == JointType::Free) {  // (a free joint has no armature)
    freeBody(model, data, tau.data(), fext, qdd.data());
    return;
  }
  const int n = model.nBodies;
  const double* t = tau.data();
  const Vec3 o = data.X_0[0].r;  // origin of F

  // Pass 1 (the rest): everything to F; IA_i = I_i, pA_i = v_i ×* I_i v_i - f_ext,i.
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const Transform X_iF = Transform::make(data.X_0[i].E, data.X_0[i].r - o);  // ^iX_F
    for (int k = 0; k < joint.nv; ++k) {
      data.S_F.col(joint.idxV + k) = X_iF.inverseApplyMotion(data.S.col(joint.idxV + k));
    }
    const Vec6 v = X_iF.inverseApplyMotion(data.v[i]);
    data.c_F[i] = X_iF.inverseApplyMotion(data.c[i]);

    // Rigid inertia in F from the centre-of-mass form: Ī = R I_com R^T + m(|c|² 1 - c c^T).
    const Mat3 R = X_iF.E.transpose();
    const double m = model.I[i].m;
    const Vec3 c = R * model.com[i] + X_iF.r;
    Mat3 Ibar = R * model.inertiaAtCom[i] * X_iF.E;
    Ibar.noalias() -= (m * c) * c.transpose();
    Ibar.diagonal().array() += m * c.squaredNorm();
    const Vec3 h = m * c;
    Mat6& IA = data.IA[i];
    IA.topLeftCorner<3, 3>() = Ibar;
    IA.topRightCorner<3, 3>() = skew(h);
    IA.bottomLeftCorner<3, 3>() = skew(h).transpose();
    IA.bottomRightCorner<3, 3>() = m * Mat3::Identity();

    // pA = v ×* I v - f_ext (the world force moved from the world origin to o: n_o = n_0 - o × f)
    const Vec3 w = v.head<3>(), lin = v.tail<3>();
    Vec6 Iv;
    Iv.head<3>() = Ibar * w + h.cross(lin);
    Iv.tail<3>() = m * lin - h.cross(w);
    data.pA[i] = crossForce(v, Iv);
    if (fext) {
      const Vec6& f = (*fext)[i];
      data.pA[i].head<3>() -= f.head<3>() - o.cross(f.tail<3>());
      data.pA[i].tail<3>() -= f.tail<3>();
    }
  }

  // Pass 2, leaves to root.
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    switch (model.joints[i].nv) {
      case 0:
        if (p >= 0) {
          // No DOF: the subtree is carried rigidly, Ia = IA, pa = pA + IA c.
          data.pA[p] += data.pA[i];
          data.pA[p].noalias() += data.IA[i] * data.c_F[i];
          data.IA[p] += data.IA[i];
        }
        break;
      case 1: backward<1>(model, data, i, t); break;
      case 2: backward<2>(model, data, i, t); break;
      case 3: backward<3>(model, data, i, t); break;
      case 6: backward<6>(model, data, i, t); break;
      default: break;
    }
  }

  // Pass 3, root to leaves, from the base acceleration -a_g.
  Vec6 aBase;
  aBase << Vec3::Zero(), -model.gravity;
  double* out = qdd.data();
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const int p = model.parent[i];
    const Vec6 aPrime = (p < 0 ? aBase : data.a_F[p]) + data.c_F[i];
    switch (joint.nv) {
      case 0: data.a_F[i] = aPrime; break;
      case 1: forward<1>(joint, data, i, aPrime, out); break;
      case 2: forward<2>(joint, data, i, aPrime, out); break;
      case 3: forward<3>(joint, data, i, aPrime, out); break;
      case 6: forward<6>(joint, data, i, aPrime, out); break;
      default: break;
    }
  }
}

void aba(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, ConstVecRef tau, const BodyForces* fext,
         VecRef qdd) {
  forwardKinematics(model, data, q, v);
  abaAfterKinematics(model, data, tau, fext, qdd);
}

}  // namespace stuntman::fs
