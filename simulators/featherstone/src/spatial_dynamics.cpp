// ABA on flat per-body records for 3-D models (spatial_dynamics.hpp).
//
// Reference: Featherstone, Rigid Body Dynamics Algorithms (RBDA), 2008, §7.3, Table 7.1 (p. 132),
// in the single frame F of aba.cpp (world axes, origin o at body 0's origin), with its symbols:
//   S_i, v_i, c_i      subspace, velocity and velocity-product term, moved to F in pass 1
//   IA_i, pA_i         articulated inertia and bias force; IA_i = I_i, pA_i = v_i ×* I_i v_i - f_ext
//   U = IA S, D = S^T U + diag(armature), u = τ - S^T pA
//   pass 2: IA_λ += IA - U D⁻¹ U^T,  pA_λ += pA + IA c + U D⁻¹ (u - U^T c)
//   pass 3: a' = a_λ + c, q̈ = D⁻¹ (u - U^T a'), a = a' + S q̈,  a_{-1} = -a_g
// What differs from aba.cpp is the bookkeeping, not the equations:
//   - IA_λ's update is written on the lower triangle only (21 of 36 entries), the upper one
//     mirrored from it when body λ's own turn comes;
//   - a rotational joint's column [s; 0] goes to F as [R s; r × R s] (R = E^T, r its origin in F),
//     skipping the products with its zero linear half;
//   - a Free root (S = ^FX_i, square): IA a = ^FX_i^* τ - pA is solved for a by Cholesky, and
//     q̈ = ^iX_F (a - a'), instead of U (6×6), D and D⁻¹;
//   - a body whose axes are principal (I_com diagonal, as in the characters' models) gets its
//     rigid inertia in F as Σ_k I_k r_k r_k^T (r_k its axes) instead of R I_com R^T.
// Its own kinematics (kinematics()) go straight to F instead of through body coordinates, the
// joints' sines and cosines first, two at a time (sincos.hpp; libm's, one at a time inside the
// recursion, were 8.6 % of the skeleton sequence's time):
//   pose      R_i = R_λ E_T^T R_J(q_i), p_i = p_λ + R_λ r_T + R_λ E_T^T r_J(q_i)  (world)
//   subspace  a rotation about the world axis ŝ: [ŝ; r × ŝ] (r = p_i - o), with ŝ_k of Rot2/Rot3
//             the axis a_k turned by the joint's earlier rotations; a translation along d: [0; d]
//   velocity  v_i = v_λ + S q̇ (one frame: no transforms)
//   product   c_i = Ṡ q̇ = v_λ × v_J + Σ_{j<k} m_j × m_k with m_k = S_k q̇_k: column k is fixed in
//             the frame that the parent and the joint's DOFs before k move (RBDA §3.2, eq. 3.33)
#include "stuntman/featherstone/spatial_dynamics.hpp"

#include "stuntman/featherstone/sincos.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace stuntman::fs {

namespace {

template <int K>
using MatK = Eigen::Matrix<double, K, K>;
template <int K>
using VecK = Eigen::Matrix<double, K, 1>;

// D^{-1} for a symmetric positive definite k×k D (as in aba.cpp).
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
    return D.llt().solve(MatK<K>::Identity());
  }
}

// x = A⁻¹ b for a symmetric positive definite 6×6 A (its lower triangle read) by Cholesky,
// A = L L^T, then L y = b and L^T x = y (Golub & Van Loan, Matrix Computations, 4th ed., §4.2),
// on scalars: Eigen's LLT runs its general unblocked loop at this size.
inline Vec6 solveSpd6(const Mat6& A, const Vec6& b) {
  double l[6][6];  // l[r][c], r >= c
  double inv[6];   // 1 / l[c][c]
  const double* a = A.data();  // column-major: A(r, c) = a[6c + r]
  for (int c = 0; c < 6; ++c) {
    double d = a[7 * c];
    for (int k = 0; k < c; ++k) d -= l[c][k] * l[c][k];
    inv[c] = 1.0 / std::sqrt(d);
    for (int r = c + 1; r < 6; ++r) {
      double v = a[6 * c + r];
      for (int k = 0; k < c; ++k) v -= l[r][k] * l[c][k];
      l[r][c] = v * inv[c];
    }
  }
  double y[6];
  for (int r = 0; r < 6; ++r) {
    double v = b[r];
    for (int k = 0; k < r; ++k) v -= l[r][k] * y[k];
    y[r] = v * inv[r];
  }
  Vec6 x;
  for (int r = 5; r >= 0; --r) {
    double v = y[r];
    for (int k = r + 1; k < 6; ++k) v -= l[k][r] * x[k];
    x[r] = v * inv[r];
  }
  return x;
}

// The upper triangle of a symmetric 6×6 from its lower one.
inline void mirrorLower(Mat6& A) {
  double* a = A.data();  // column-major: A(r, c) = a[6c + r]
  a[6] = a[1];
  a[12] = a[2], a[13] = a[8];
  a[18] = a[3], a[19] = a[9], a[20] = a[15];
  a[24] = a[4], a[25] = a[10], a[26] = a[16], a[27] = a[22];
  a[30] = a[5], a[31] = a[11], a[32] = a[17], a[33] = a[23], a[34] = a[29];
}

// Column C of the lower triangle of Ap += A - W U^T (rows C..5), at fixed sizes.
template <int K, int C, class W, class V>
inline void addLowerColumn(Mat6& Ap, const Mat6& A, const W& Wm, const V& U) {
  Ap.col(C).template tail<6 - C>() +=
      A.col(C).template tail<6 - C>() - Wm.template bottomRows<6 - C>() * U.row(C).transpose();
}
template <int K, class W, class V, int... C>
inline void addLowerColumns(Mat6& Ap, const Mat6& A, const W& Wm, const V& U, std::integer_sequence<int, C...>) {
  (addLowerColumn<K, C>(Ap, A, Wm, U), ...);
}

}  // namespace

SpatialDynamics::SpatialDynamics(const Model& model) {
  if (model.nBodies < 1) throw std::invalid_argument("featherstone: SpatialDynamics needs at least one body");
  const size_t n = static_cast<size_t>(model.nBodies);
  links_.resize(n);
  nodes_.resize(n);
  for (int i = 0; i < model.nBodies; ++i) {
    const Joint& j = model.joints[i];
    Link& L = links_[static_cast<size_t>(i)];
    L.parent = model.parent[i];
    L.type = j.type;
    L.iq = j.idxQ;
    L.iv = j.idxV;
    L.nv = j.nv;
    L.axes[0] = j.axes[0];
    L.axes[1] = j.axes[1];
    L.axes[2] = j.axes[2];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) L.treeRotationRows[3 * r + k] = model.X_tree[i].E(k, r);  // E_T^T
    for (int k = 0; k < 3; ++k) {
      // ±e_j exactly: its index and sign
      for (int jx = 0; jx < 3; ++jx) {
        const Vec3& a = j.axes[k];
        if (std::abs(a[jx]) == 1.0 && a[(jx + 1) % 3] == 0.0 && a[(jx + 2) % 3] == 0.0) {
          L.axisIndex[k] = jx;
          L.axisSign[k] = a[jx];
        }
      }
    }
    L.treeOrigin = model.X_tree[i].r;
    L.treeRotationIdentity = j.treeRotationIdentity;

    switch (j.type) {
      case JointType::Fixed:
        L.kind = Kind::Fixed;
        break;
      case JointType::Revolute:
      case JointType::Rot2:
      case JointType::Rot3:
      case JointType::Ball:
        L.kind = Kind::Angular;
        break;
      case JointType::Free:
        L.kind = L.parent < 0 ? Kind::FreeRoot : Kind::General;
        break;
      default:
        L.kind = Kind::General;
        break;
    }
    for (int k = 0; k < j.nv; ++k) L.armature[k] = model.armature[j.idxV + k];
    // (a Free joint has no armature: buildModel refuses it; should one have some, the general path)
    if (L.kind == Kind::FreeRoot)
      for (int k = 0; k < 6; ++k)
        if (L.armature[k] != 0.0) L.kind = Kind::General;
    if (L.parent >= 0) links_[static_cast<size_t>(L.parent)].hasChildren = true;
    L.m = model.I[i].m;
    L.com = model.com[i];
    L.inertiaAtCom = model.inertiaAtCom[i];
    L.principalMoments = L.inertiaAtCom.diagonal();
    L.principal = L.inertiaAtCom == Mat3(L.principalMoments.asDiagonal());
    nodes_[static_cast<size_t>(i)].S.setZero();
    nodes_[static_cast<size_t>(i)].U.setZero();
    nodes_[static_cast<size_t>(i)].Dinv.setZero();
  }
  gravity_ = model.gravity;
  for (Link& L : links_) {
    if (L.type != JointType::Revolute && L.type != JointType::Rot2 && L.type != JointType::Rot3) continue;
    L.iAngle = static_cast<int>(angleIndex_.size());
    for (int k = 0; k < L.nv; ++k) angleIndex_.push_back(L.iq + k);
  }
  // Room for an even count (sinCos2 takes pairs; a spare lane computes sin 0).
  angles_.assign(angleIndex_.size() + 1, 0.0);
  sines_.assign(angleIndex_.size() + 1, 0.0);
  cosines_.assign(angleIndex_.size() + 1, 1.0);
}

// Pass 2 for body i with K DOFs: U, D⁻¹, u; its articulated terms to the parent.
template <int K>
void SpatialDynamics::backward(int i, const double* tau) {
  const Link& L = links_[static_cast<size_t>(i)];
  Node& n = nodes_[static_cast<size_t>(i)];
  const auto S = n.S.template leftCols<K>();
  auto U = n.U.template leftCols<K>();
  U.noalias() = n.IA * S;
  MatK<K> D = S.transpose() * U;
  for (int k = 0; k < K; ++k) D(k, k) += L.armature[k];  // the joint's own inertia
  const MatK<K> Dinv = inverseSpd<K>(D);
  n.Dinv.template topLeftCorner<K, K>() = Dinv;
  const VecK<K> u = Eigen::Map<const VecK<K>>(tau + L.iv) - S.transpose() * n.pA;
  n.u.template head<K>() = u;
  if (L.parent < 0) return;
  Node& np = nodes_[static_cast<size_t>(L.parent)];
  // pA_λ += pA + IA c + U D⁻¹ (u - U^T c)
  const Eigen::Matrix<double, 6, K> UDinv = U * Dinv;
  Vec6 pa = n.pA;
  pa.noalias() += n.IA * n.c;
  pa.noalias() += UDinv * (u - U.transpose() * n.c);
  np.pA += pa;
  // IA_λ += IA - U D⁻¹ U^T, lower triangle: column C from row C down
  addLowerColumns<K>(np.IA, n.IA, UDinv, U, std::make_integer_sequence<int, 6>{});
}

// Pass 3 for body i with K DOFs.
template <int K>
void SpatialDynamics::forward(int i, const Vec6& aPrime, double* qdd) {
  const Link& L = links_[static_cast<size_t>(i)];
  Node& n = nodes_[static_cast<size_t>(i)];
  const VecK<K> qddi = n.Dinv.template topLeftCorner<K, K>() *
                       (n.u.template head<K>() - n.U.template leftCols<K>().transpose() * aPrime);
  Eigen::Map<VecK<K>>(qdd + L.iv) = qddi;
  if (!L.hasChildren) return;
  n.a = aPrime;
  n.a.noalias() += n.S.template leftCols<K>() * qddi;
}

// A Free root: IA a = ^FX_i^* τ - pA, q̈ = ^iX_F (a - a') with a' = -a_g + c (c is zero for a
// Free joint, kept for the form).
void SpatialDynamics::freeRoot(int i, const Transform& X_iF, const double* tau, double* qdd) {
  const Link& L = links_[static_cast<size_t>(i)];
  Node& n = nodes_[static_cast<size_t>(i)];
  const Vec6 f = X_iF.transposeApplyForce(Eigen::Map<const Vec6>(tau + L.iv)) - n.pA;
  n.a = solveSpd6(n.IA, f);
  Vec6 aPrime;
  aPrime << Vec3::Zero(), -gravity_;
  aPrime += n.c;
  Eigen::Map<Vec6>(qdd + L.iv) = X_iF.applyMotion(n.a - aPrime);
}

namespace {

// 3×3 rotations as row-major arrays, R(r, k) = R[3r + k] (so that they are the column-major E = R^T
// of the body's Transform), and motions as 6 doubles; all products written on scalars.
inline void matVec(const double* R, const double* x, double* out) {
  out[0] = (R[0] * x[0] + R[1] * x[1]) + R[2] * x[2];
  out[1] = (R[3] * x[0] + R[4] * x[1]) + R[5] * x[2];
  out[2] = (R[6] * x[0] + R[7] * x[1]) + R[8] * x[2];
}
inline void matMat(const double* A, const double* B, double* out) {  // out = A B (all row-major)
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) out[3 * r + k] = (A[3 * r] * B[k] + A[3 * r + 1] * B[3 + k]) + A[3 * r + 2] * B[6 + k];
}
// R ← R rot(a, φ) from s = sin φ, c = cos φ: about a coordinate axis e_j (j >= 0) two columns
// mix; else by Rodrigues' matrix.
constexpr int kNextAxis[3] = {1, 2, 0}, kAfterNextAxis[3] = {2, 0, 1};  // (j + 1) % 3, (j + 2) % 3
inline void turn(double* R, int j, const Vec3& axis, double s, double c) {
  if (j >= 0) {
    const int a = kNextAxis[j], b = kAfterNextAxis[j];
    for (int r = 0; r < 3; ++r) {
      const double ra = R[3 * r + a], rb = R[3 * r + b];
      R[3 * r + a] = c * ra + s * rb;
      R[3 * r + b] = c * rb - s * ra;
    }
    return;
  }
  const Mat3 G = axisRotation(axis, s, c);
  double g[9], out[9];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) g[3 * r + k] = G(r, k);
  matMat(R, g, out);
  for (int k = 0; k < 9; ++k) R[k] = out[k];
}
// R a: a column of R when a is ±e_j.
inline void turnAxis(const double* R, int j, double sign, const Vec3& axis, double* out) {
  if (j >= 0) {
    out[0] = sign * R[j];
    out[1] = sign * R[3 + j];
    out[2] = sign * R[6 + j];
  } else {
    matVec(R, axis.data(), out);
  }
}
inline void cross3(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
// out += m1 × m2 (motions): [w1 × w2; w1 × v2 + v1 × w2]
inline void addCrossMotion(const double* m1, const double* m2, double* out) {
  double t[3], u[3];
  cross3(m1, m2, t);
  out[0] += t[0], out[1] += t[1], out[2] += t[2];
  cross3(m1, m2 + 3, t);
  cross3(m1 + 3, m2, u);
  out[3] += t[0] + u[0], out[4] += t[1] + u[1], out[5] += t[2] + u[2];
}

}  // namespace

void SpatialDynamics::kinematics(const double* q, const double* qd) {
  const int nb = bodyCount();
  // The joints' angles first, two at a time in a loop of their own (as in planar_dynamics.cpp):
  // they are independent, so their series overlap instead of stalling the recursion below.
  const size_t na = angleIndex_.size();
  for (size_t r = 0; r < na; ++r) angles_[r] = q[angleIndex_[r]];
  for (size_t r = 0; r < na; r += 2) sinCos2(&angles_[r], &sines_[r], &cosines_[r]);
  for (int i = 0; i < nb; ++i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    const double* qi = q + L.iq;
    const double* vi = qd + L.iv;
    double* R = n.E.data();  // E column-major = R row-major
    double* p = n.p.data();
    // The joint frame in the world: R_jf = R_λ E_T^T, p_jf = p_λ + R_λ r_T.
    if (L.parent < 0) {
      for (int k = 0; k < 9; ++k) R[k] = L.treeRotationRows[k];
      p[0] = L.treeOrigin.x(), p[1] = L.treeOrigin.y(), p[2] = L.treeOrigin.z();
    } else {
      const Node& np = nodes_[static_cast<size_t>(L.parent)];
      const double* Rp = np.E.data();
      if (L.treeRotationIdentity)
        for (int k = 0; k < 9; ++k) R[k] = Rp[k];
      else
        matMat(Rp, L.treeRotationRows, R);
      double t[3];
      matVec(Rp, L.treeOrigin.data(), t);
      p[0] = np.p.x() + t[0], p[1] = np.p.y() + t[1], p[2] = np.p.z() + t[2];
    }
    // The body's pose R = R_jf R_J, p = p_jf + R_jf r_J, and the world axes ŝ_k of its DOFs (a
    // rotation's axis turned by the joint's rotations before it).
    double axis[3][3];
    switch (L.type) {
      case JointType::Revolute:
      case JointType::Rot2:
      case JointType::Rot3:
        for (int k = 0; k < L.nv; ++k) {
          turnAxis(R, L.axisIndex[k], L.axisSign[k], L.axes[k], axis[k]);
          // about ±e_j by ±q: sin(±q) = ±sin q
          const double sk = sines_[static_cast<size_t>(L.iAngle + k)], ck = cosines_[static_cast<size_t>(L.iAngle + k)];
          turn(R, L.axisIndex[k], L.axes[k], L.axisIndex[k] >= 0 ? L.axisSign[k] * sk : sk, ck);
        }
        break;
      case JointType::Prismatic:
        turnAxis(R, L.axisIndex[0], L.axisSign[0], L.axes[0], axis[0]);
        for (int k = 0; k < 3; ++k) p[k] += axis[0][k] * qi[0];
        break;
      case JointType::Planar:
        for (int k = 0; k < 3; ++k) p[k] += R[3 * k] * qi[0] + R[3 * k + 1] * qi[1];
        for (int k = 0; k < 3; ++k) axis[k][0] = R[k], axis[k][1] = R[3 + k], axis[k][2] = R[6 + k];
        turn(R, 2, Vec3::UnitZ(), std::sin(qi[2]), std::cos(qi[2]));
        break;
      case JointType::Ball:
      case JointType::Free: {
        const double* quat = L.type == JointType::Free ? qi + 3 : qi;
        const Mat3 Q = Eigen::Map<const Quat>(quat).normalized().toRotationMatrix();
        double g[9], Rjf[9];
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k) g[3 * r + k] = Q(r, k), Rjf[3 * r + k] = R[3 * r + k];
        if (L.type == JointType::Free) {
          double t[3];
          matVec(Rjf, qi, t);
          p[0] += t[0], p[1] += t[1], p[2] += t[2];
        }
        matMat(Rjf, g, R);
        break;
      }
      default:
        break;  // Fixed
    }
    if (i == 0) o_ = n.p;
    const double r[3] = {p[0] - o_.x(), p[1] - o_.y(), p[2] - o_.z()};

    // Subspace columns in F and the joint's velocity v_J = S q̇ (F coordinates).
    double vJ[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    double m[3][6];  // the columns' motions S_k q̇_k (Rot2, Rot3, Planar)
    auto angularColumn = [&](int k, const double* s) {
      double* col = n.S.col(k).data();
      col[0] = s[0], col[1] = s[1], col[2] = s[2];
      cross3(r, s, col + 3);
    };
    auto linearColumn = [&](int k, const double* d) {
      double* col = n.S.col(k).data();
      col[0] = col[1] = col[2] = 0.0;
      col[3] = d[0], col[4] = d[1], col[5] = d[2];
    };
    auto addMotion = [&](int k, double rate) {
      const double* col = n.S.col(k).data();
      for (int j = 0; j < 6; ++j) {
        m[k][j] = col[j] * rate;
        vJ[j] += m[k][j];
      }
    };
    switch (L.type) {
      case JointType::Revolute:
      case JointType::Rot2:
      case JointType::Rot3:
        for (int k = 0; k < L.nv; ++k) {
          angularColumn(k, axis[k]);
          addMotion(k, vi[k]);
        }
        break;
      case JointType::Prismatic:
        linearColumn(0, axis[0]);
        addMotion(0, vi[0]);
        break;
      case JointType::Planar:
        // translations along the joint frame's x and y, then the rotation about its z
        linearColumn(0, axis[0]);
        linearColumn(1, axis[1]);
        angularColumn(2, axis[2]);
        for (int k = 0; k < 3; ++k) addMotion(k, vi[k]);
        break;
      case JointType::Ball:
      case JointType::Free: {
        // Ball: S = [R e_k; r × R e_k] (angular velocity in child coordinates); Free: S = ^FX_i,
        // those and [0; R e_k] for the linear DOFs.
        for (int k = 0; k < 3; ++k) {
          const double col[3] = {R[k], R[3 + k], R[6 + k]};
          angularColumn(k, col);
          if (L.type == JointType::Free) linearColumn(3 + k, col);
        }
        for (int k = 0; k < L.nv; ++k) {
          const double* col = n.S.col(k).data();
          for (int j = 0; j < 6; ++j) vJ[j] += col[j] * vi[k];
        }
        break;
      }
      default:
        break;
    }

    // v = v_λ + v_J; c = Ṡ q̇: each column turns with the frame it is fixed in (the parent's for
    // the first, moved by the joint's earlier DOFs for the others): c = v_λ × v_J + Σ_{j<k} m_j × m_k
    // (Ball and Free: every column is fixed in the body, which moves at v_λ + v_J: c = v_λ × v_J).
    double* v = n.v.data();
    double* c = n.c.data();
    for (int j = 0; j < 6; ++j) c[j] = 0.0;
    if (L.parent < 0) {
      for (int j = 0; j < 6; ++j) v[j] = vJ[j];
    } else {
      const double* vp = nodes_[static_cast<size_t>(L.parent)].v.data();
      for (int j = 0; j < 6; ++j) v[j] = vp[j] + vJ[j];
      addCrossMotion(vp, vJ, c);
    }
    if (L.type == JointType::Rot2) {
      addCrossMotion(m[0], m[1], c);
    } else if (L.type == JointType::Rot3) {
      double m12[6];
      for (int j = 0; j < 6; ++j) m12[j] = m[1][j] + m[2][j];
      addCrossMotion(m[0], m12, c);
      addCrossMotion(m[1], m[2], c);
    } else if (L.type == JointType::Planar) {
      double m01[6];
      for (int j = 0; j < 6; ++j) m01[j] = m[0][j] + m[1][j];
      addCrossMotion(m01, m[2], c);
    }
  }
}

SpatialDynamics::Pose SpatialDynamics::pose(int i) const {
  const Node& n = nodes_[static_cast<size_t>(i)];
  Pose out;
  out.R = n.E.transpose();
  out.p = n.p;
  out.omega = n.v.head<3>();
  // v_F is the velocity of the body's point at o: the origin's is v_F + ω × (p - o).
  out.v = n.v.tail<3>() + out.omega.cross(n.p - o_);
  return out;
}

void SpatialDynamics::accelerations(const Data& data, const double* tau, const double* forces, std::ptrdiff_t stride,
                                    double* qdd) {
  const int nb = bodyCount();
  o_ = data.X_0[0].r;  // origin of F
  const Vec3& o = o_;

  // Pass 1 from the kinematics in data: subspaces, velocities and velocity-product terms to F.
  // On scalars: E is column-major (E(r, k) = e[3k + r]) and R = E^T, so (R x)_r = E.col(r) · x.
  for (int i = 0; i < nb; ++i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    n.E = data.X_0[i].E;
    n.p = data.X_0[i].r;
    const double* e = n.E.data();
    const double rx = n.p.x() - o.x(), ry = n.p.y() - o.y(), rz = n.p.z() - o.z();
    // x ↦ R x and the motion ^FX_i m = [R w; R v + r × R w], into out
    auto rotate = [e](const double* x, double* out) {
      out[0] = (e[0] * x[0] + e[1] * x[1]) + e[2] * x[2];
      out[1] = (e[3] * x[0] + e[4] * x[1]) + e[5] * x[2];
      out[2] = (e[6] * x[0] + e[7] * x[1]) + e[8] * x[2];
    };
    auto toF = [&](const double* m, double* out) {
      double w[3], l[3];
      rotate(m, w);
      rotate(m + 3, l);
      out[0] = w[0];
      out[1] = w[1];
      out[2] = w[2];
      out[3] = l[0] + (ry * w[2] - rz * w[1]);
      out[4] = l[1] + (rz * w[0] - rx * w[2]);
      out[5] = l[2] + (rx * w[1] - ry * w[0]);
    };
    switch (L.kind) {
      case Kind::Angular:
        for (int k = 0; k < L.nv; ++k) {
          double* col = n.S.col(k).data();
          rotate(data.S.col(L.iv + k).data(), col);
          col[3] = ry * col[2] - rz * col[1];
          col[4] = rz * col[0] - rx * col[2];
          col[5] = rx * col[1] - ry * col[0];
        }
        break;
      case Kind::General:
        for (int k = 0; k < L.nv; ++k) toF(data.S.col(L.iv + k).data(), n.S.col(k).data());
        break;
      default:
        break;  // Fixed: none; FreeRoot: ^FX_i itself
    }
    toF(data.v[i].data(), n.v.data());
    toF(data.c[i].data(), n.c.data());
  }
  solve(tau, forces, stride, qdd);
}

void SpatialDynamics::accelerations(const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd) {
  solve(tau, forces, stride, qdd);
}

// Pass 1 (the rest), 2 and 3 on the kinematics in nodes_.
void SpatialDynamics::solve(const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd) {
  const int nb = bodyCount();
  const Vec3& o = o_;

  // IA = I, pA = v ×* I v - f_ext.
  for (int i = 0; i < nb; ++i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    const double* e = n.E.data();
    const double rx = n.p.x() - o.x(), ry = n.p.y() - o.y(), rz = n.p.z() - o.z();
    auto rotate = [e](const double* x, double* out) {
      out[0] = (e[0] * x[0] + e[1] * x[1]) + e[2] * x[2];
      out[1] = (e[3] * x[0] + e[4] * x[1]) + e[5] * x[2];
      out[2] = (e[6] * x[0] + e[7] * x[1]) + e[8] * x[2];
    };
    const double* v = n.v.data();
    // Rigid inertia in F from the centre-of-mass form: Ī = R I_com R^T + m(|c|² 1 - c c^T), h = m c.
    const double m = L.m;
    double c[3];
    rotate(L.com.data(), c);
    c[0] += rx;
    c[1] += ry;
    c[2] += rz;
    const double h[3] = {m * c[0], m * c[1], m * c[2]};
    const double cc = m * ((c[0] * c[0] + c[1] * c[1]) + c[2] * c[2]);
    double Ib[6];  // lower triangle (00, 10, 20, 11, 21, 22)
    constexpr int rowOf[6] = {0, 1, 2, 1, 2, 2}, colOf[6] = {0, 0, 0, 1, 1, 2};
    if (L.principal) {
      // I_com diagonal in the body axes: R I_com R^T = Σ_k I_k r_k r_k^T (r_k the body's axes)
      const double* d = L.principalMoments.data();
      for (int t = 0; t < 6; ++t) {
        const int a = rowOf[t], b = colOf[t];
        Ib[t] = (((e[3 * a] * d[0]) * e[3 * b] + (e[3 * a + 1] * d[1]) * e[3 * b + 1]) + (e[3 * a + 2] * d[2]) * e[3 * b + 2]) -
                h[a] * c[b] + (a == b ? cc : 0.0);
      }
    } else {
      const double* I = L.inertiaAtCom.data();  // symmetric
      double RI[9];                             // R I_com, row-major: RI[3a + l]
      for (int a = 0; a < 3; ++a)
        for (int l = 0; l < 3; ++l)
          RI[3 * a + l] = (e[3 * a] * I[3 * l] + e[3 * a + 1] * I[3 * l + 1]) + e[3 * a + 2] * I[3 * l + 2];
      for (int t = 0; t < 6; ++t) {
        const int a = rowOf[t], b = colOf[t];
        Ib[t] = ((RI[3 * a] * e[3 * b] + RI[3 * a + 1] * e[3 * b + 1]) + RI[3 * a + 2] * e[3 * b + 2]) - h[a] * c[b] +
                (a == b ? cc : 0.0);
      }
    }
    double* A = n.IA.data();  // column-major, A[6 col + row]; the full matrix
    // [Ī h×; h×^T m1]
    A[0] = Ib[0], A[1] = Ib[1], A[2] = Ib[2], A[3] = 0.0, A[4] = -h[2], A[5] = h[1];
    A[6] = Ib[1], A[7] = Ib[3], A[8] = Ib[4], A[9] = h[2], A[10] = 0.0, A[11] = -h[0];
    A[12] = Ib[2], A[13] = Ib[4], A[14] = Ib[5], A[15] = -h[1], A[16] = h[0], A[17] = 0.0;
    A[18] = 0.0, A[19] = h[2], A[20] = -h[1], A[21] = m, A[22] = 0.0, A[23] = 0.0;
    A[24] = -h[2], A[25] = 0.0, A[26] = h[0], A[27] = 0.0, A[28] = m, A[29] = 0.0;
    A[30] = h[1], A[31] = -h[0], A[32] = 0.0, A[33] = 0.0, A[34] = 0.0, A[35] = m;

    // pA = v ×* I v - f_ext (the world force moved from the world origin to o: n_o = n_0 - o × f)
    const double w0 = v[0], w1 = v[1], w2 = v[2], l0 = v[3], l1 = v[4], l2 = v[5];
    const double Iv0 = ((Ib[0] * w0 + Ib[1] * w1) + Ib[2] * w2) + (h[1] * l2 - h[2] * l1);
    const double Iv1 = ((Ib[1] * w0 + Ib[3] * w1) + Ib[4] * w2) + (h[2] * l0 - h[0] * l2);
    const double Iv2 = ((Ib[2] * w0 + Ib[4] * w1) + Ib[5] * w2) + (h[0] * l1 - h[1] * l0);
    const double Iv3 = m * l0 - (h[1] * w2 - h[2] * w1);
    const double Iv4 = m * l1 - (h[2] * w0 - h[0] * w2);
    const double Iv5 = m * l2 - (h[0] * w1 - h[1] * w0);
    // [w; l] ×* [n; f] = [w × n + l × f; w × f]
    double* p = n.pA.data();
    p[0] = (w1 * Iv2 - w2 * Iv1) + (l1 * Iv5 - l2 * Iv4);
    p[1] = (w2 * Iv0 - w0 * Iv2) + (l2 * Iv3 - l0 * Iv5);
    p[2] = (w0 * Iv1 - w1 * Iv0) + (l0 * Iv4 - l1 * Iv3);
    p[3] = w1 * Iv5 - w2 * Iv4;
    p[4] = w2 * Iv3 - w0 * Iv5;
    p[5] = w0 * Iv4 - w1 * Iv3;
    if (forces) {
      const double* f = forces + stride * i;
      p[0] -= f[0] - (o.y() * f[5] - o.z() * f[4]);
      p[1] -= f[1] - (o.z() * f[3] - o.x() * f[5]);
      p[2] -= f[2] - (o.x() * f[4] - o.y() * f[3]);
      p[3] -= f[3];
      p[4] -= f[4];
      p[5] -= f[5];
    }
  }

  // Pass 2, leaves to root: each body's inertia is complete (its children added theirs to the
  // lower triangle), mirrored, then passed on.
  for (int i = nb - 1; i >= 0; --i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    mirrorLower(n.IA);
    switch (L.kind) {
      case Kind::Fixed:
        if (L.parent >= 0) {
          // No DOF: the subtree is carried rigidly, Ia = IA, pa = pA + IA c.
          Node& np = nodes_[static_cast<size_t>(L.parent)];
          np.pA += n.pA;
          np.pA.noalias() += n.IA * n.c;
          for (int c = 0; c < 6; ++c) np.IA.col(c) += n.IA.col(c);  // (both triangles: cheaper than one)
        }
        break;
      case Kind::FreeRoot:
        break;  // solved in pass 3
      default:
        switch (L.nv) {
          case 1:
            backward<1>(i, tau);
            break;
          case 2:
            backward<2>(i, tau);
            break;
          case 3:
            backward<3>(i, tau);
            break;
          case 6:
            backward<6>(i, tau);
            break;
          default:
            break;
        }
    }
  }

  // Pass 3, root to leaves, from the base acceleration -a_g.
  Vec6 aBase;
  aBase << Vec3::Zero(), -gravity_;
  for (int i = 0; i < nb; ++i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    if (L.kind == Kind::FreeRoot) {
      freeRoot(i, Transform::make(n.E, n.p - o), tau, qdd);
      continue;
    }
    const Vec6 aPrime = (L.parent < 0 ? aBase : nodes_[static_cast<size_t>(L.parent)].a) + n.c;
    switch (L.kind == Kind::Fixed ? 0 : L.nv) {
      case 0:
        n.a = aPrime;
        break;
      case 1:
        forward<1>(i, aPrime, qdd);
        break;
      case 2:
        forward<2>(i, aPrime, qdd);
        break;
      case 3:
        forward<3>(i, aPrime, qdd);
        break;
      case 6:
        forward<6>(i, aPrime, qdd);
        break;
      default:
        break;
    }
  }
}

}  // namespace stuntman::fs
