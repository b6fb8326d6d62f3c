// Exponential and logarithm maps of SO(3) (quaternions) and SE(3) for the Ball and Free joints.
//
// SO(3): exp(φ) is the quaternion (sin(θ/2) φ/θ, cos(θ/2)), θ = |φ|; log inverts it on the
// shortest arc (w ≥ 0).
// SE(3), body twist ξ = [φ; ρ] (angular first, as every spatial vector here):
//   Exp(ξ) = (exp(φ), V(φ) ρ),  V(φ) = 1 + (1 - cos θ)/θ² φ× + (θ - sin θ)/θ³ φ×²
//   V(φ)⁻¹ = 1 - ½ φ× + (1/θ²)(1 - θ sin θ / (2(1 - cos θ))) φ×²
// (e.g. Barfoot, State Estimation for Robotics, 2017, §7.1.9). Small angles use Taylor series to
// keep full precision. Right-trivialised derivative of Exp: d/dt Exp(ξ) = Exp(ξ) dexp_{-ξ}(ξ̇)
// with dexp_{-ξ} = Σ (-ad_ξ)^k/(k+1)!, whose inverse has the Bernoulli-number series
// 1 + ½ ad + 1/12 ad² - 1/720 ad⁴ + ... (Iserles et al., Acta Numerica 2000, §2.3); ad_ξ is ξ×
// on SO(3) and the spatial motion cross product crm on SE(3).
#include "stuntman/featherstone/configuration.hpp"

#include <cmath>
#include <stdexcept>

namespace stuntman::fs {

namespace {

Quat expQuat(const Vec3& phi) {
  const double theta = phi.norm();
  const double half = 0.5 * theta;
  // sin(θ/2)/θ with its series near zero.
  const double k = theta < 1e-4 ? 0.5 - theta * theta / 48.0 : std::sin(half) / theta;
  return Quat(std::cos(half), k * phi.x(), k * phi.y(), k * phi.z());
}

Vec3 logQuat(Quat dq) {
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const Vec3 vec = dq.vec();
  const double n = vec.norm();
  const double w = dq.w();
  // θ/sin(θ/2) · vec with θ = 2 atan2(n, w); series 2/w (1 - n²/(3w²)) near zero.
  const double k = n < 1e-6 ? 2.0 / w * (1.0 - n * n / (3.0 * w * w)) : 2.0 * std::atan2(n, w) / n;
  return k * vec;
}

// V(φ) ρ for the translation of Exp on SE(3).
Vec3 leftJacobianApply(const Vec3& phi, const Vec3& rho) {
  const double t2 = phi.squaredNorm();
  const double t = std::sqrt(t2);
  double a, b;
  if (t < 1e-3) {
    a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Vec3 c1 = phi.cross(rho);
  return rho + a * c1 + b * phi.cross(c1);
}

// V(φ)⁻¹ ρ.
Vec3 leftJacobianInverseApply(const Vec3& phi, const Vec3& rho) {
  const double t2 = phi.squaredNorm();
  const double t = std::sqrt(t2);
  double b;
  if (t < 1e-3) {
    b = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  } else {
    b = (1.0 - t * std::sin(t) / (2.0 * (1.0 - std::cos(t)))) / t2;
  }
  const Vec3 c1 = phi.cross(rho);
  return rho - 0.5 * c1 + b * phi.cross(c1);
}

void checkQ(const Model& model, Eigen::Index n) {
  if (n != model.nq) throw std::invalid_argument("featherstone: q size does not match the model");
}
void checkV(const Model& model, Eigen::Index n) {
  if (n != model.nv) throw std::invalid_argument("featherstone: v size does not match the model");
}

}  // namespace

void neutralConfiguration(const Model& model, VecRef q) {
  checkQ(model, q.size());
  q.setZero();
  for (const Joint& j : model.joints) {
    if (j.type == JointType::Ball) q[j.idxQ + 3] = 1.0;
    if (j.type == JointType::Free) q[j.idxQ + 6] = 1.0;
  }
}

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q(model.nq);
  neutralConfiguration(model, q);
  return q;
}

void normalizeConfiguration(const Model& model, VecRef q) {
  checkQ(model, q.size());
  for (const Joint& j : model.joints) {
    if (j.type == JointType::Ball) q.segment<4>(j.idxQ).normalize();
    if (j.type == JointType::Free) q.segment<4>(j.idxQ + 3).normalize();
  }
}

void integrate(const Model& model, ConstVecRef q, ConstVecRef v, double h, VecRef qout) {
  checkQ(model, q.size());
  checkQ(model, qout.size());
  checkV(model, v.size());
  // No Ball or Free joint (only they have nq ≠ nv): every coordinate is a plain vector one.
  if (model.nq == model.nv) {
    qout = q + h * v;
    return;
  }
  for (const Joint& j : model.joints) {
    const int iq = j.idxQ, iv = j.idxV;
    switch (j.type) {
      case JointType::Ball: {
        // Q ⊗ exp(h ω): body-frame increment multiplies on the right.
        const Quat Q = Eigen::Map<const Quat>(q.data() + iq);
        const Quat out = (Q * expQuat(h * v.segment<3>(iv))).normalized();
        qout.segment<4>(iq) = out.coeffs();
        break;
      }
      case JointType::Free: {
        // T · Exp(h ξ): R ← R exp(hω), p ← p + R V(hω) h v.
        const Quat Q = Eigen::Map<const Quat>(q.data() + iq + 3);
        const Vec3 phi = h * v.segment<3>(iv);
        const Vec3 dp = Q * leftJacobianApply(phi, h * v.segment<3>(iv + 3));
        const Quat out = (Q * expQuat(phi)).normalized();
        qout.segment<3>(iq) = q.segment<3>(iq) + dp;
        qout.segment<4>(iq + 3) = out.coeffs();
        break;
      }
      default:
        for (int k = 0; k < j.nq; ++k) qout[iq + k] = q[iq + k] + h * v[iv + k];
        break;
    }
  }
}

void difference(const Model& model, ConstVecRef q0, ConstVecRef q1, VecRef dv) {
  checkQ(model, q0.size());
  checkQ(model, q1.size());
  checkV(model, dv.size());
  for (const Joint& j : model.joints) {
    const int iq = j.idxQ, iv = j.idxV;
    switch (j.type) {
      case JointType::Ball: {
        const Quat Q0 = Eigen::Map<const Quat>(q0.data() + iq).normalized();
        const Quat Q1 = Eigen::Map<const Quat>(q1.data() + iq).normalized();
        dv.segment<3>(iv) = logQuat(Q0.conjugate() * Q1);
        break;
      }
      case JointType::Free: {
        // Log(T0⁻¹ T1) = (φ, V(φ)⁻¹ R0^T (p1 - p0)).
        const Quat Q0 = Eigen::Map<const Quat>(q0.data() + iq + 3).normalized();
        const Quat Q1 = Eigen::Map<const Quat>(q1.data() + iq + 3).normalized();
        const Vec3 phi = logQuat(Q0.conjugate() * Q1);
        const Vec3 dpBody = Q0.conjugate() * Vec3(q1.segment<3>(iq) - q0.segment<3>(iq));
        dv.segment<3>(iv) = phi;
        dv.segment<3>(iv + 3) = leftJacobianInverseApply(phi, dpBody);
        break;
      }
      default:
        for (int k = 0; k < j.nv; ++k) dv[iv + k] = q1[iq + k] - q0[iq + k];
        break;
    }
  }
}

void tangentRate(const Model& model, ConstVecRef xi, ConstVecRef v, VecRef xiDot) {
  checkV(model, xi.size());
  checkV(model, v.size());
  checkV(model, xiDot.size());
  if (model.nq == model.nv) {
    xiDot = v;  // a vector space: dexp is the identity
    return;
  }
  for (const Joint& j : model.joints) {
    const int iv = j.idxV;
    switch (j.type) {
      case JointType::Ball: {
        const Vec3 x = xi.segment<3>(iv);
        const Vec3 a1 = x.cross(Vec3(v.segment<3>(iv)));
        const Vec3 a2 = x.cross(a1);
        const Vec3 a4 = x.cross(x.cross(a2));
        xiDot.segment<3>(iv) = v.segment<3>(iv) + 0.5 * a1 + a2 / 12.0 - a4 / 720.0;
        break;
      }
      case JointType::Free: {
        const Vec6 x = xi.segment<6>(iv);
        const Vec6 a1 = crossMotion(x, v.segment<6>(iv));
        const Vec6 a2 = crossMotion(x, a1);
        const Vec6 a4 = crossMotion(x, crossMotion(x, a2));
        xiDot.segment<6>(iv) = v.segment<6>(iv) + 0.5 * a1 + a2 / 12.0 - a4 / 720.0;
        break;
      }
      default:
        for (int k = 0; k < j.nv; ++k) xiDot[iv + k] = v[iv + k];
        break;
    }
  }
}

}  // namespace stuntman::fs
