// Articulated-body algorithm of a planar model, in planar spatial algebra.
//
// Reference: Featherstone, Rigid Body Dynamics Algorithms (RBDA), 2008, §2.16 (planar vectors)
// and §7.3, Table 7.1; the passes, symbols and the frame F (world axes, origin at body 0's origin)
// are those of aba.cpp, with every quantity reduced to the plane:
//   motion  m = [ω_z; v_x; v_y]        force  f = [n_z; f_x; f_y]
//   rigid inertia about the origin, with centre of mass c = (c_x, c_y) and h = m c:
//     I = [ Ī_zz  -h_y  h_x ]     Ī_zz = I_com,zz + m (c_x² + c_y²)
//         [ -h_y   m    0   ]
//         [  h_x   0    m   ]
//   m ×* f = [v_x f_y - v_y f_x; -ω f_y; ω f_x]
// Why the reduction is exact: when every motion subspace lies in the (ω_z, v_x, v_y) subspace,
// so do all body velocities and accelerations; the in-plane components of I m and m ×* f then
// depend only on the in-plane components of m and f (out-of-plane inertia products such as I_xz,
// depth offsets along z, and the out-of-plane parts of the loads act only on the out-of-plane
// components, which the joints' constraint forces absorb). So the joint-space equations of
// motion, and hence q̈, are those of the 3-D algebra; only round-off differs from the 6-D path.
//
// The kinematics (data.X_0, data.S, data.v, data.c) come from the general forwardKinematics in
// body coordinates; pass 1 moves their in-plane parts to F. A body's rotation in F is about z, so
// its in-plane block is the 2×2 upper-left block of R = E^T.
#include "stuntman/featherstone/planar_aba.hpp"

#include <Eigen/LU>

#include <stdexcept>

namespace stuntman::fs {

namespace {

template <int K>
using MatK = Eigen::Matrix<double, K, K>;
template <int K>
using VecK = Eigen::Matrix<double, K, 1>;

// A body-coordinate spatial motion's in-plane part in F, for a body whose world-to-body rotation
// is E and whose origin is at r in F: ω_F = ω_z, v_F = R v_xy + r × ω (RBDA eq. 2.25 in the plane).
// m: the six coordinates (a column of data.S is read in place rather than copied to a Vec6).
inline Vec3 motionToF(const Mat3& E, const Vec3& r, const double* m) {
  const double w = m[2];
  const double vx = E(0, 0) * m[3] + E(1, 0) * m[4];
  const double vy = E(0, 1) * m[3] + E(1, 1) * m[4];
  return Vec3(w, vx + r.y() * w, vy - r.x() * w);
}

// m ×* f in the plane.
inline Vec3 crossForcePlanar(const Vec3& m, const Vec3& f) {
  return Vec3(m[1] * f[2] - m[2] * f[1], -m[0] * f[2], m[0] * f[1]);
}

// Pass 2 for joint i of K DOF (all in F, planar).
template <int K>
void backward(const Model& model, Data& data, int i, const double* tau) {
  const int iv = model.joints[i].idxV, p = model.parent[i];
  const auto S = data.S_P.template middleCols<K>(iv);
  auto U = data.U_P.template middleCols<K>(iv);
  const Mat3& IA = data.IA_P[i];
  U.noalias() = IA * S;
  MatK<K> D = S.transpose() * U;
  D.diagonal() += model.armature.template segment<K>(iv);
  const MatK<K> Dinv = D.inverse();  // 3×3 cofactors
  data.Dinv_P[i].template topLeftCorner<K, K>() = Dinv;
  const VecK<K> u = Eigen::Map<const VecK<K>>(tau + iv) - S.transpose() * data.pA_P[i];
  data.u.template segment<K>(iv) = u;
  if (p < 0) return;
  // IA_λ += IA - U D⁻¹ U^T;  pA_λ += pA + Ia c + U D⁻¹ u  with  Ia c = IA c - U D⁻¹ U^T c.
  const Eigen::Matrix<double, 3, K> UDinv = U * Dinv;
  const Vec3& c = data.c_P[i];
  Vec3 pa = data.pA_P[i];
  pa.noalias() += IA * c;
  pa.noalias() += UDinv * (u - U.transpose() * c);
  data.pA_P[p] += pa;
  Mat3& IAp = data.IA_P[p];
  IAp += IA;
  IAp.noalias() -= UDinv * U.transpose();
}

// The same for the 1-DOF joints (most of a character), written on scalars: the mix of 8-byte
// stores and 16-byte loads Eigen generates for 3×3 blocks stalls store forwarding here.
void backward1(const Model& model, Data& data, int i, const double* tau) {
  const int iv = model.joints[i].idxV, p = model.parent[i];
  const double* S = data.S_P.col(iv).data();
  const double* A = data.IA_P[i].data();  // symmetric, so row and column order agree
  const double* pA = data.pA_P[i].data();
  const double U0 = A[0] * S[0] + A[3] * S[1] + A[6] * S[2];
  const double U1 = A[1] * S[0] + A[4] * S[1] + A[7] * S[2];
  const double U2 = A[2] * S[0] + A[5] * S[1] + A[8] * S[2];
  const double Dinv = 1.0 / (S[0] * U0 + S[1] * U1 + S[2] * U2 + model.armature[iv]);
  const double u = tau[iv] - (S[0] * pA[0] + S[1] * pA[1] + S[2] * pA[2]);
  double* Ucol = data.U_P.col(iv).data();
  Ucol[0] = U0;
  Ucol[1] = U1;
  Ucol[2] = U2;
  data.Dinv_P[i](0, 0) = Dinv;
  data.u[iv] = u;
  if (p < 0) return;
  // IA_λ += IA - U D⁻¹ U^T;  pA_λ += pA + IA c + U D⁻¹ (u - U^T c).
  const double k0 = U0 * Dinv, k1 = U1 * Dinv, k2 = U2 * Dinv;
  const double* c = data.c_P[i].data();
  const double e = u - (U0 * c[0] + U1 * c[1] + U2 * c[2]);
  double* pAp = data.pA_P[p].data();
  pAp[0] += pA[0] + (A[0] * c[0] + A[3] * c[1] + A[6] * c[2]) + k0 * e;
  pAp[1] += pA[1] + (A[1] * c[0] + A[4] * c[1] + A[7] * c[2]) + k1 * e;
  pAp[2] += pA[2] + (A[2] * c[0] + A[5] * c[1] + A[8] * c[2]) + k2 * e;
  double* Ap = data.IA_P[p].data();
  const double a00 = A[0] - k0 * U0, a10 = A[1] - k1 * U0, a20 = A[2] - k2 * U0;
  const double a11 = A[4] - k1 * U1, a21 = A[5] - k2 * U1, a22 = A[8] - k2 * U2;
  Ap[0] += a00;
  Ap[1] += a10;
  Ap[2] += a20;
  Ap[3] += a10;
  Ap[4] += a11;
  Ap[5] += a21;
  Ap[6] += a20;
  Ap[7] += a21;
  Ap[8] += a22;
}

// Pass 3 for joint i of K DOF: q̈ = D^{-1}(u - U^T a'), a = a' + S q̈.
template <int K>
void forward(const Joint& joint, Data& data, int i, const Vec3& aPrime, double* qdd) {
  const int iv = joint.idxV;
  const auto U = data.U_P.template middleCols<K>(iv);
  const VecK<K> qddi = data.Dinv_P[i].template topLeftCorner<K, K>() *
                       (data.u.template segment<K>(iv) - U.transpose() * aPrime);
  Eigen::Map<VecK<K>>(qdd + iv) = qddi;
  data.a_P[i] = aPrime;
  data.a_P[i].noalias() += data.S_P.template middleCols<K>(iv) * qddi;
}

void forward1(const Joint& joint, Data& data, int i, const Vec3& aPrime, double* qdd) {
  const int iv = joint.idxV;
  const double* U = data.U_P.col(iv).data();
  const double* S = data.S_P.col(iv).data();
  const double qddi = data.Dinv_P[i](0, 0) * (data.u[iv] - (U[0] * aPrime[0] + U[1] * aPrime[1] + U[2] * aPrime[2]));
  qdd[iv] = qddi;
  data.a_P[i] = Vec3(aPrime[0] + S[0] * qddi, aPrime[1] + S[1] * qddi, aPrime[2] + S[2] * qddi);
}

}  // namespace

bool isPlanar(const Model& model) {
  for (int i = 0; i < model.nBodies; ++i) {
    const Joint& j = model.joints[i];
    const Vec3& axis = j.axes[0];
    switch (j.type) {
      case JointType::Fixed:
      case JointType::Planar: break;
      case JointType::Revolute:
        if (axis.x() != 0.0 || axis.y() != 0.0) return false;
        break;
      case JointType::Prismatic:
        if (axis.z() != 0.0) return false;
        break;
      default: return false;
    }
    const Mat3& E = model.X_tree[i].E;
    if (E(0, 2) != 0.0 || E(1, 2) != 0.0 || E(2, 0) != 0.0 || E(2, 1) != 0.0) return false;
  }
  return model.nBodies > 0;
}

namespace {

// The three passes; body i's external force [n; f] (6 doubles) at forces + i * stride, or none.
void planarAba(const Model& model, Data& data, ConstVecRef tau, const double* forces, std::ptrdiff_t stride,
               VecRef qdd, bool bodyAccelerations) {
  const int n = model.nBodies;
  const double* t = tau.data();
  const Vec3 o = data.X_0[0].r;  // origin of F

  // Pass 1 (the rest): everything to F; IA_i = I_i, pA_i = v_i ×* I_i v_i - f_ext,i.
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const Mat3& E = data.X_0[i].E;
    const Vec3 r = data.X_0[i].r - o;
    for (int k = 0; k < joint.nv; ++k) {
      data.S_P.col(joint.idxV + k) = motionToF(E, r, data.S.col(joint.idxV + k).data());
    }
    const Vec3 v = motionToF(E, r, data.v[i].data());
    data.c_P[i] = motionToF(E, r, data.c[i].data());

    // Rigid inertia in F: centre of mass c = R com + r, Ī_zz by the parallel axis theorem.
    const double m = model.I[i].m;
    const Vec3& com = model.com[i];
    const double cx = E(0, 0) * com.x() + E(1, 0) * com.y() + r.x();
    const double cy = E(0, 1) * com.x() + E(1, 1) * com.y() + r.y();
    const double hx = m * cx, hy = m * cy;
    const double Izz = model.inertiaAtCom[i](2, 2) + m * (cx * cx + cy * cy);
    double* IA = data.IA_P[i].data();
    IA[0] = Izz;
    IA[1] = -hy;
    IA[2] = hx;
    IA[3] = -hy;
    IA[4] = m;
    IA[5] = 0.0;
    IA[6] = hx;
    IA[7] = 0.0;
    IA[8] = m;

    // pA = v ×* I v - f_ext (the world force's moment moved from the world origin to o)
    const Vec3 Iv(Izz * v[0] - hy * v[1] + hx * v[2], -hy * v[0] + m * v[1], hx * v[0] + m * v[2]);
    data.pA_P[i] = crossForcePlanar(v, Iv);
    if (forces) {
      const double* f = forces + i * stride;
      data.pA_P[i] -= Vec3(f[2] - (o.x() * f[4] - o.y() * f[3]), f[3], f[4]);
    }
  }

  // Pass 2, leaves to root.
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    switch (model.joints[i].nv) {
      case 0:
        if (p >= 0) {
          // No DOF: the subtree is carried rigidly, Ia = IA, pa = pA + IA c.
          data.pA_P[p] += data.pA_P[i];
          data.pA_P[p].noalias() += data.IA_P[i] * data.c_P[i];
          data.IA_P[p] += data.IA_P[i];
        }
        break;
      case 1: backward1(model, data, i, t); break;
      case 3: backward<3>(model, data, i, t); break;
      default: break;
    }
  }

  // Pass 3, root to leaves, from the base acceleration -a_g.
  const Vec3 aBase(0.0, -model.gravity.x(), -model.gravity.y());
  double* out = qdd.data();
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const int p = model.parent[i];
    const Vec3 aPrime = (p < 0 ? aBase : data.a_P[p]) + data.c_P[i];
    switch (joint.nv) {
      case 0: data.a_P[i] = aPrime; break;
      case 1: forward1(joint, data, i, aPrime, out); break;
      case 3: forward<3>(joint, data, i, aPrime, out); break;
      default: break;
    }
    if (!bodyAccelerations) continue;
    const Vec3& a = data.a_P[i];
    data.a_F[i] << 0.0, 0.0, a[0], a[1], a[2], 0.0;
  }
}

}  // namespace

void planarAbaAfterKinematics(const Model& model, Data& data, ConstVecRef tau, const BodyForces* fext, VecRef qdd,
                              bool bodyAccelerations) {
  if (tau.size() != model.nv || qdd.size() != model.nv) {
    throw std::invalid_argument("featherstone: aba tau/qdd size does not match the model");
  }
  if (fext && static_cast<int>(fext->size()) != model.nBodies) {
    throw std::invalid_argument("featherstone: aba needs one external force per body");
  }
  planarAba(model, data, tau, fext ? (*fext)[0].data() : nullptr, 6, qdd, bodyAccelerations);
}

}  // namespace stuntman::fs
