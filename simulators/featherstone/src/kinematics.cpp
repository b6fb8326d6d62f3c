// Forward kinematics of a kinematic tree (RBDA §4.4 jcalc, §5.3 and §7.3 first pass).
//
// For each body i, parents first:
//   X_J, S_i, v_J, c_J = jcalc(joint i, q_i, q̇_i)       joint transform, subspace, velocity, Ṡq̇
//   ^iX_λ = X_J X_tree(i)                                 parent to body coordinates
//   ^iX_0 = ^iX_λ ^λX_0                                   world to body coordinates
//   v_i   = ^iX_λ v_λ + v_J                               (v_-1 = 0)
//   c_i   = c_J + v_i × v_J                               velocity-product acceleration
//   a_i   = ^iX_λ a_λ + S_i q̈_i + c_i                     (only when q̈ is given; a_-1 = 0)
//
// S_i and c_J are in body (successor) coordinates; c_J = Ṡ_i q̇_i is the derivative of those
// coordinates, which is what the acceleration recursion needs (RBDA eq. 4.28 and §4.4). For the
// intrinsic-angle joints Rot2/Rot3 with rotation R = R_0 R_1 R_2 (R_k = rot(axes[k], q_k)):
//   s_2 = a_2,  s_1 = R_2^T a_1,  s_0 = R_2^T R_1^T a_0      (angular columns of S)
//   ṡ_1 = -q̇_2 a_2 × s_1,  ṡ_0 = -q̇_2 a_2 × s_0 - q̇_1 s_1 × s_0
// so with ω_k = s_k q̇_k:  c_J = [ω_0 × (ω_1 + ω_2) + ω_1 × ω_2; 0]. For Planar (x, y, θ) the
// linear columns R^T e_x, R^T e_y turn at -θ̇ e_z ×, giving c_J = [0; -θ̇ e_z × v_J,lin].
//
// A planar model (Model::planar) takes the same recursion on the in-plane blocks only
// (planarKinematicsPass); the accelerations (q̈ given) always take the general pass.
#include "stuntman/featherstone/kinematics.hpp"

#include <cmath>
#include <stdexcept>

namespace stuntman::fs {

namespace {

void checkSizes(const Model& model, Data& data, Eigen::Index nq, Eigen::Index nv) {
  if (nq != model.nq || (nv >= 0 && nv != model.nv) || data.S.cols() != model.nv ||
      static_cast<int>(data.X_0.size()) != model.nBodies) {
    throw std::invalid_argument("featherstone: q/v size or Data does not match the model");
  }
}

Mat3 quaternionRotation(const double* q) {
  return Eigen::Map<const Quat>(q).normalized().toRotationMatrix();
}

// jcalc for joint i: writes X_J (as E_J, r_J), the q-dependent columns of S, and, when qd is
// given, v_J and c_J.
void jointCalc(const Joint& joint, const double* q, const double* qd, Data& data, Mat3& E_J, Vec3& r_J,
               Vec6& vJ, Vec6& cJ) {
  const int iv = joint.idxV;
  r_J.setZero();
  cJ.setZero();
  switch (joint.type) {
    case JointType::Fixed:
      E_J.setIdentity();
      vJ.setZero();
      break;
    case JointType::Revolute:
      E_J = axisRotation(joint.axes[0], q[0]).transpose();
      if (qd) vJ << joint.axes[0] * qd[0], Vec3::Zero();
      break;
    case JointType::Prismatic:
      E_J.setIdentity();
      r_J = joint.axes[0] * q[0];
      if (qd) vJ << Vec3::Zero(), joint.axes[0] * qd[0];
      break;
    case JointType::Rot2: {
      const Mat3 R0 = axisRotation(joint.axes[0], q[0]);
      const Mat3 R1 = axisRotation(joint.axes[1], q[1]);
      E_J = (R0 * R1).transpose();
      const Vec3 s0 = R1.transpose() * joint.axes[0];
      const Vec3& s1 = joint.axes[1];
      data.S.col(iv).head<3>() = s0;
      data.S.col(iv + 1).head<3>() = s1;
      if (qd) {
        const Vec3 w0 = s0 * qd[0], w1 = s1 * qd[1];
        vJ << w0 + w1, Vec3::Zero();
        cJ.head<3>() = w0.cross(w1);
      }
      break;
    }
    case JointType::Rot3: {
      const Mat3 R0 = axisRotation(joint.axes[0], q[0]);
      const Mat3 R1 = axisRotation(joint.axes[1], q[1]);
      const Mat3 R2 = axisRotation(joint.axes[2], q[2]);
      const Mat3 R12 = R1 * R2;
      E_J = (R0 * R12).transpose();
      const Vec3 s0 = R12.transpose() * joint.axes[0];
      const Vec3 s1 = R2.transpose() * joint.axes[1];
      const Vec3& s2 = joint.axes[2];
      data.S.col(iv).head<3>() = s0;
      data.S.col(iv + 1).head<3>() = s1;
      data.S.col(iv + 2).head<3>() = s2;
      if (qd) {
        const Vec3 w0 = s0 * qd[0], w1 = s1 * qd[1], w2 = s2 * qd[2];
        vJ << w0 + w1 + w2, Vec3::Zero();
        cJ.head<3>() = w0.cross(w1 + w2) + w1.cross(w2);
      }
      break;
    }
    case JointType::Ball:
      E_J = quaternionRotation(q).transpose();
      if (qd) vJ << qd[0], qd[1], qd[2], 0.0, 0.0, 0.0;
      break;
    case JointType::Planar: {
      const double s = std::sin(q[2]), c = std::cos(q[2]);
      // E_J = Rz(θ)^T; columns of S: [0; R^T e_x], [0; R^T e_y], [e_z; 0]
      E_J << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
      r_J << q[0], q[1], 0.0;
      data.S.col(iv) << 0.0, 0.0, 0.0, c, -s, 0.0;
      data.S.col(iv + 1) << 0.0, 0.0, 0.0, s, c, 0.0;
      data.S.col(iv + 2) << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
      if (qd) {
        const double vx = c * qd[0] + s * qd[1], vy = -s * qd[0] + c * qd[1];
        vJ << 0.0, 0.0, qd[2], vx, vy, 0.0;
        cJ << 0.0, 0.0, 0.0, qd[2] * vy, -qd[2] * vx, 0.0;
      }
      break;
    }
    case JointType::Free:
      E_J = quaternionRotation(q + 3).transpose();
      r_J << q[0], q[1], q[2];
      if (qd) vJ = Eigen::Map<const Vec6>(qd);
      break;
  }
}

void kinematicsPass(const Model& model, Data& data, const double* q, const double* v, const double* qdd) {
  Mat3 E_J;
  Vec3 r_J;
  Vec6 vJ, cJ;
  for (int i = 0; i < model.nBodies; ++i) {
    const Joint& joint = model.joints[i];
    const int p = model.parent[i];
    jointCalc(joint, q + joint.idxQ, v ? v + joint.idxV : nullptr, data, E_J, r_J, vJ, cJ);

    // ^iX_λ = X_J X_tree
    const Transform& X_T = model.X_tree[i];
    Transform& X = data.X_lambda[i];
    if (joint.treeRotationIdentity) {
      X.E = E_J;
      X.r = X_T.r + r_J;
    } else {
      X.E.noalias() = E_J * X_T.E;
      X.r = X_T.r;
      X.r.noalias() += X_T.E.transpose() * r_J;
    }
    if (p < 0) {
      data.X_0[i] = X;
    } else {
      data.X_0[i] = X * data.X_0[p];
    }
    if (!v) continue;

    // v_i = X v_λ + v_J; c_i = c_J + v_i × v_J
    if (p < 0) {
      data.v[i] = vJ;
      data.c[i] = cJ;
    } else {
      data.v[i] = X.applyMotion(data.v[p]) + vJ;
      data.c[i] = cJ + crossMotion(data.v[i], vJ);
    }
    if (!qdd) continue;
    Vec6 a = data.c[i];
    for (int k = 0; k < joint.nv; ++k) a += data.S.col(joint.idxV + k) * qdd[joint.idxV + k];
    if (p >= 0) a += X.applyMotion(data.a[p]);
    data.a[i] = a;
  }
}

// The same pass for a planar model (Model::planar, planar_aba.hpp): every rotation is about z and
// every velocity in the (ω_z, v_x, v_y) subspace, so the products run on their 2×2 and in-plane
// blocks and the rest is written as the zeros and ones it is exactly. Rotations are stored
// E = [C 0; 0 1] with C = [c s; -s c] (a rotation by θ about z has E = Rz(θ)^T).
template <bool kParentTransforms>
void planarKinematicsPass(const Model& model, Data& data, const double* q, const double* v) {
  Transform local;  // ^iX_λ when data.X_lambda is not kept (kept in registers instead)
  for (int i = 0; i < model.nBodies; ++i) {
    const Joint& joint = model.joints[i];
    const int p = model.parent[i];
    const double* qi = q + joint.idxQ;
    const double* qd = v ? v + joint.idxV : nullptr;
    // jcalc: X_J as (c, s, r_J), v_J = [0 0 ω | v_x v_y 0], c_J likewise.
    double c = 1.0, s = 0.0, rx = 0.0, ry = 0.0, w = 0.0, vx = 0.0, vy = 0.0, cx = 0.0, cy = 0.0;
    switch (joint.type) {
      case JointType::Revolute: {
        const double a = joint.axes[0].z();  // ±1
        s = a * std::sin(qi[0]);
        c = std::cos(qi[0]);
        if (qd) w = a * qd[0];
        break;
      }
      case JointType::Prismatic:
        rx = joint.axes[0].x() * qi[0];
        ry = joint.axes[0].y() * qi[0];
        if (qd) {
          vx = joint.axes[0].x() * qd[0];
          vy = joint.axes[0].y() * qd[0];
        }
        break;
      case JointType::Planar: {
        s = std::sin(qi[2]);
        c = std::cos(qi[2]);
        rx = qi[0];
        ry = qi[1];
        const int iv = joint.idxV;
        data.S.col(iv) << 0.0, 0.0, 0.0, c, -s, 0.0;
        data.S.col(iv + 1) << 0.0, 0.0, 0.0, s, c, 0.0;
        data.S.col(iv + 2) << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
        if (qd) {
          w = qd[2];
          vx = c * qd[0] + s * qd[1];
          vy = -s * qd[0] + c * qd[1];
          cx = w * vy;
          cy = -w * vx;
        }
        break;
      }
      default: break;  // Fixed
    }

    // ^iX_λ = X_J X_tree: C = C_J C_T, r = r_T + C_T^T r_J
    const Transform& X_T = model.X_tree[i];
    Transform& X = kParentTransforms ? data.X_lambda[i] : local;
    const double t00 = X_T.E(0, 0), t01 = X_T.E(0, 1), t10 = X_T.E(1, 0), t11 = X_T.E(1, 1);
    const double e00 = c * t00 + s * t10, e01 = c * t01 + s * t11;
    const double e10 = -s * t00 + c * t10, e11 = -s * t01 + c * t11;
    X.E << e00, e01, 0.0, e10, e11, 0.0, 0.0, 0.0, 1.0;
    X.r << X_T.r.x() + t00 * rx + t10 * ry, X_T.r.y() + t01 * rx + t11 * ry, X_T.r.z();

    // ^iX_0 = ^iX_λ ^λX_0
    if (p < 0) {
      data.X_0[i] = X;
    } else {
      const Transform& P = data.X_0[p];
      const double p00 = P.E(0, 0), p01 = P.E(0, 1), p10 = P.E(1, 0), p11 = P.E(1, 1);
      Transform& X0 = data.X_0[i];
      X0.E << e00 * p00 + e01 * p10, e00 * p01 + e01 * p11, 0.0, e10 * p00 + e11 * p10, e10 * p01 + e11 * p11, 0.0,
          0.0, 0.0, 1.0;
      X0.r << P.r.x() + p00 * X.r.x() + p10 * X.r.y(), P.r.y() + p01 * X.r.x() + p11 * X.r.y(), P.r.z() + X.r.z();
    }
    if (!v) continue;

    // v_i = X v_λ + v_J; c_i = c_J + v_i × v_J
    if (p < 0) {
      data.v[i] << 0.0, 0.0, w, vx, vy, 0.0;
      data.c[i] << 0.0, 0.0, 0.0, cx, cy, 0.0;
    } else {
      const Vec6& vp = data.v[p];
      const double wp = vp[2];
      const double lx = vp[3] - X.r.y() * wp, ly = vp[4] + X.r.x() * wp;
      const double wi = wp + w;
      const double vix = e00 * lx + e01 * ly + vx, viy = e10 * lx + e11 * ly + vy;
      data.v[i] << 0.0, 0.0, wi, vix, viy, 0.0;
      // [ω_i; v_i] × [ω; v_J]: linear part ω_i × v_J + v_i × ω
      data.c[i] << 0.0, 0.0, 0.0, cx - wi * vy + viy * w, cy + wi * vx - vix * w, 0.0;
    }
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, ConstVecRef q) {
  checkSizes(model, data, q.size(), -1);
  if (model.planar) planarKinematicsPass<true>(model, data, q.data(), nullptr);
  else kinematicsPass(model, data, q.data(), nullptr, nullptr);
}

void forwardKinematics(const Model& model, Data& data, ConstVecRef q, ConstVecRef v) {
  checkSizes(model, data, q.size(), v.size());
  if (model.planar) planarKinematicsPass<true>(model, data, q.data(), v.data());
  else kinematicsPass(model, data, q.data(), v.data(), nullptr);
}

void forwardKinematicsForDynamics(const Model& model, Data& data, ConstVecRef q, ConstVecRef v) {
  checkSizes(model, data, q.size(), v.size());
  if (model.planar) planarKinematicsPass<false>(model, data, q.data(), v.data());
  else kinematicsPass(model, data, q.data(), v.data(), nullptr);
}

void forwardKinematics(const Model& model, Data& data, ConstVecRef q, ConstVecRef v, ConstVecRef qdd) {
  checkSizes(model, data, q.size(), v.size());
  if (qdd.size() != model.nv) throw std::invalid_argument("featherstone: qdd size does not match the model");
  kinematicsPass(model, data, q.data(), v.data(), qdd.data());
}

Vec3 pointVelocity(const Data& data, int body, const Vec3& p_body) {
  const Vec6& vb = data.v[body];
  // Velocity of the body point p: v_O + ω × p, rotated to world axes.
  return data.X_0[body].E.transpose() * (vb.tail<3>() + vb.head<3>().cross(p_body));
}

Vec3 pointAcceleration(const Data& data, int body, const Vec3& p_body) {
  const Vec6& vb = data.v[body];
  const Vec6& ab = data.a[body];
  const Vec3 w = vb.head<3>();
  const Vec3 vp = vb.tail<3>() + w.cross(p_body);
  // Classical acceleration from the spatial one: a_O + α × p + ω × v_p (RBDA eq. 2.46).
  return data.X_0[body].E.transpose() * (ab.tail<3>() + ab.head<3>().cross(p_body) + w.cross(vp));
}

void pointJacobian(const Model& model, const Data& data, int body, const Vec3& p_body, Eigen::Ref<Matrix3X> J) {
  if (J.cols() != model.nv) throw std::invalid_argument("featherstone: point Jacobian must be 3×nv");
  J.setZero();
  const Vec3 p_world = pointPosition(data, body, p_body);
  // Each ancestor joint's subspace column, in world coordinates, moves the point at v_O + ω × p.
  for (int j = body; j >= 0; j = model.parent[j]) {
    const Joint& joint = model.joints[j];
    for (int k = 0; k < joint.nv; ++k) {
      const Vec6 s = data.X_0[j].inverseApplyMotion(data.S.col(joint.idxV + k));
      J.col(joint.idxV + k) = s.tail<3>() + s.head<3>().cross(p_world);
    }
  }
}

}  // namespace stuntman::fs
