// Spatial (6D) vector algebra of Featherstone, "Rigid Body Dynamics Algorithms", Springer 2008
// (RBDA), chapter 2, on fixed-size Eigen types.
//
// Notation (used by every file of this library):
//   Motion vector  m = [ω; v]   angular part first: ω angular velocity, v the velocity of the
//                               body-fixed point that coincides with the frame's origin.
//   Force vector   f = [n; f]   n moment about the frame's origin, f linear force.
//   Both are coordinate vectors in some frame; names say which (v_i: body i's coordinates).
//
//   Plücker transform  X = ^B X_A  maps motion coordinates from frame A to frame B. It is stored
//   as (E, r) with E the 3×3 rotation taking A coordinates to B coordinates and r the position of
//   B's origin relative to A's origin, in A coordinates (RBDA §2.8, Table 2.5):
//       ^B X_A = [ E      0 ]        ^B X_A^* = [ E   -E r× ]   (forces)
//                [ -E r×  E ]                   [ 0    E    ]
//   A body's orientation matrix in the usual sense (body axes in world coordinates) is E^T.
//   We never form the 6×6 matrices in the algorithms: every product is written on (E, r).
//
//   Rigid-body inertia about a frame's origin, stored compactly as (m, h = m c, Ī) with c the
//   centre of mass and Ī the rotational inertia about the origin (RBDA eq. 2.63):
//       I = [ Ī     h× ]
//           [ h×^T  m 1 ]
//   Articulated-body inertias are general symmetric 6×6 matrices (Mat6).
//
//   Cross operators (RBDA eq. 2.31-2.33): m× (crm) acts on motions, m×* (crf) on forces,
//   m×* = -(m×)^T. In a frame moving with velocity v, the coordinates of a fixed motion m change
//   at -v × m, those of a fixed force f at -v ×* f.
//
// Everything here is inline so that the algorithm translation units can fuse it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace stuntman::fs {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

// Motion and force vectors are both Vec6; the aliases document which a value is.
using Motion = Vec6;
using Force = Vec6;

// [a]× b = a × b, the 3×3 skew matrix.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// a× M, column by column, without forming the skew matrix.
inline Mat3 crossColumns(const Vec3& a, const Mat3& m) {
  Mat3 out;
  out.col(0) = a.cross(m.col(0));
  out.col(1) = a.cross(m.col(1));
  out.col(2) = a.cross(m.col(2));
  return out;
}

// Rotation matrix of angle `angle` about unit `axis` (Rodrigues), in the usual active sense.
inline Mat3 axisRotation(const Vec3& axis, double s, double c) {  // from the angle's sine and cosine
  const double t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Mat3 rot;
  rot << t * x * x + c, t * x * y - s * z, t * x * z + s * y,
         t * x * y + s * z, t * y * y + c, t * y * z - s * x,
         t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return rot;
}
inline Mat3 axisRotation(const Vec3& axis, double angle) {
  return axisRotation(axis, std::sin(angle), std::cos(angle));
}

// m1 × m2 (crm): derivative of motion m2 in a frame moving with m1.
inline Vec6 crossMotion(const Vec6& m1, const Vec6& m2) {
  const auto w = m1.head<3>(), v = m1.tail<3>();
  const auto w2 = m2.head<3>(), v2 = m2.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(w2);
  out.tail<3>() = w.cross(v2) + v.cross(w2);
  return out;
}

// m ×* f (crf): derivative of force f in a frame moving with m.
inline Vec6 crossForce(const Vec6& m, const Vec6& f) {
  const auto w = m.head<3>(), v = m.tail<3>();
  const auto n = f.head<3>(), lin = f.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(n) + v.cross(lin);
  out.tail<3>() = w.cross(lin);
  return out;
}

// The 6×6 matrices of the cross operators, for tests and for readers.
inline Mat6 crmMatrix(const Vec6& m) {
  Mat6 out = Mat6::Zero();
  out.topLeftCorner<3, 3>() = skew(m.head<3>());
  out.bottomRightCorner<3, 3>() = skew(m.head<3>());
  out.bottomLeftCorner<3, 3>() = skew(m.tail<3>());
  return out;
}
inline Mat6 crfMatrix(const Vec6& m) { return -crmMatrix(m).transpose(); }

// Plücker transform ^B X_A in (E, r) form; see the header comment.
struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();

  static Transform identity() { return {}; }
  // X from rotation E (A to B coordinates) and translation r (B's origin in A coordinates).
  static Transform make(const Mat3& E, const Vec3& r) {
    Transform X;
    X.E = E;
    X.r = r;
    return X;
  }
  // The transform into a frame whose axes are R's columns (in A coordinates) at position p.
  static Transform fromPose(const Mat3& R, const Vec3& p) { return make(R.transpose(), p); }

  // ^B X_A m_A
  Vec6 applyMotion(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = E * m.head<3>();
    out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  // ^B X_A^* f_A
  Vec6 applyForce(const Vec6& f) const {
    Vec6 out;
    out.head<3>() = E * (f.head<3>() - r.cross(f.tail<3>()));
    out.tail<3>() = E * f.tail<3>();
    return out;
  }
  // ^A X_B m_B = X^{-1} m_B
  Vec6 inverseApplyMotion(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = E.transpose() * m.head<3>();
    out.tail<3>() = E.transpose() * m.tail<3>() + r.cross(out.head<3>());
    return out;
  }
  // ^A X_B^* f_B = X^T f_B: a force in B coordinates expressed in A.
  Vec6 transposeApplyForce(const Vec6& f) const {
    Vec6 out;
    out.tail<3>() = E.transpose() * f.tail<3>();
    out.head<3>() = E.transpose() * f.head<3>() + r.cross(out.tail<3>());
    return out;
  }
  // ^A X_B
  Transform inverse() const { return make(E.transpose(), -(E * r)); }
  // (^C X_B)(^B X_A) = ^C X_A
  Transform operator*(const Transform& X_BA) const {
    return make(E * X_BA.E, X_BA.r + X_BA.E.transpose() * r);
  }

  // Dense forms, for tests.
  Mat6 motionMatrix() const {
    Mat6 out = Mat6::Zero();
    out.topLeftCorner<3, 3>() = E;
    out.bottomRightCorner<3, 3>() = E;
    out.bottomLeftCorner<3, 3>() = -E * skew(r);
    return out;
  }
  Mat6 forceMatrix() const {
    Mat6 out = Mat6::Zero();
    out.topLeftCorner<3, 3>() = E;
    out.bottomRightCorner<3, 3>() = E;
    out.topRightCorner<3, 3>() = -E * skew(r);
    return out;
  }
};

// X^T IA X for a symmetric 6×6 (articulated) inertia IA in B coordinates, X = ^B X_A: the same
// inertia in A coordinates. Written on blocks IA = [A B; B^T C] so that no 6×6 product is formed:
// first undo the rotation (E^T · E on each block), then the translation
//   [1 r×; 0 1] [A B; B^T C] [1 0; -r× 1] = [A + r×B^T - B'' r×, B''; ., C],  B'' = B + r× C.
inline Mat6 transposeTransformInertia(const Transform& X, const Mat6& IA) {
  const Mat3 Et = X.E.transpose();
  const Mat3 A = Et * IA.topLeftCorner<3, 3>() * X.E;
  const Mat3 B = Et * IA.topRightCorner<3, 3>() * X.E;
  const Mat3 C = Et * IA.bottomRightCorner<3, 3>() * X.E;
  const Mat3 B2 = B + crossColumns(X.r, C);
  // -B'' r× = (r× B''^T)^T
  const Mat3 A2 = A + crossColumns(X.r, B.transpose()) + crossColumns(X.r, B2.transpose()).transpose();
  Mat6 out;
  out.topLeftCorner<3, 3>() = A2;
  out.topRightCorner<3, 3>() = B2;
  out.bottomLeftCorner<3, 3>() = B2.transpose();
  out.bottomRightCorner<3, 3>() = C;
  return out;
}

// Rigid-body spatial inertia (m, h = m c, Ī about the frame origin); see the header comment.
struct Inertia {
  double m = 0.0;
  Vec3 h = Vec3::Zero();
  Mat3 Ibar = Mat3::Zero();

  // From mass, centre of mass c and rotational inertia about the centre of mass (same axes).
  static Inertia fromMassComInertia(double mass, const Vec3& c, const Mat3& I_c) {
    Inertia I;
    I.m = mass;
    I.h = mass * c;
    // Parallel axis: Ī = I_c + m c× c×^T (RBDA eq. 2.63)
    I.Ibar = I_c - mass * skew(c) * skew(c);
    return I;
  }

  Vec3 com() const { return m > 0.0 ? Vec3(h / m) : Vec3::Zero(); }

  // I m: the momentum of a body moving with velocity m.
  Vec6 apply(const Vec6& v) const {
    Vec6 out;
    out.head<3>() = Ibar * v.head<3>() + h.cross(v.tail<3>());
    out.tail<3>() = m * v.tail<3>() - h.cross(v.head<3>());
    return out;
  }

  Inertia& operator+=(const Inertia& o) {
    m += o.m;
    h += o.h;
    Ibar += o.Ibar;
    return *this;
  }

  // X^* I X^{-1}: this inertia (in A coordinates) expressed in B, X = ^B X_A (RBDA Table 2.5).
  Inertia transformed(const Transform& X) const {
    Inertia out;
    out.m = m;
    const Vec3 hr = h - m * X.r;
    out.h = X.E * hr;
    // Ī + r×h× + (h - m r)× r×, then rotated.
    const Mat3 rx = skew(X.r);
    out.Ibar = X.E * (Ibar + rx * skew(h) + skew(hr) * rx) * X.E.transpose();
    return out;
  }

  // X^T I X: this inertia (in B coordinates) expressed in A, X = ^B X_A (RBDA Table 2.5).
  Inertia transposeTransformed(const Transform& X) const {
    Inertia out;
    out.m = m;
    const Vec3 h1 = X.E.transpose() * h;
    out.h = h1 + m * X.r;
    const Mat3 rx = skew(X.r);
    // E^T Ī E - r×(E^T h)× - (E^T h + m r)× r×
    out.Ibar = X.E.transpose() * Ibar * X.E - rx * skew(h1) - skew(out.h) * rx;
    return out;
  }

  Mat6 matrix() const {
    Mat6 out;
    out.topLeftCorner<3, 3>() = Ibar;
    out.topRightCorner<3, 3>() = skew(h);
    out.bottomLeftCorner<3, 3>() = skew(h).transpose();
    out.bottomRightCorner<3, 3>() = m * Mat3::Identity();
    return out;
  }
};

}  // namespace stuntman::fs
