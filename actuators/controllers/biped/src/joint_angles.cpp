// Joint angles from rotations (joint_angles.hpp: the method and the reference sequence).
#include "stuntman/biped/joint_angles.hpp"

#include "stuntman/error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace stuntman::biped {

Mat3 axisRotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Mat3 jointRotation(const JointDescription& j, const std::array<double, 3>& q) {
  Mat3 E = Mat3::Identity();
  const int n = j.type == JointType::Revolute ? 1 : j.type == JointType::Rot2 ? 2 : j.type == JointType::Rot3 ? 3 : 0;
  for (int i = 0; i < n; ++i) E = E * axisRotation(j.axes[static_cast<size_t>(i)], q[static_cast<size_t>(i)]);
  return E;
}

std::array<double, 3> jointAngles(const JointDescription& j, const Mat3& E) {
  const int n = j.type == JointType::Revolute ? 1 : j.type == JointType::Rot2 ? 2 : j.type == JointType::Rot3 ? 3 : 0;
  if (n == 0) throw Error("joint '" + j.name + "' is not a revolute, rot2 or rot3 joint");
  // The basis of the joint's axes, completed for rot2 and revolute joints.
  Vec3 a0 = j.axes[0].normalized();
  Vec3 a1 = n >= 2 ? j.axes[1].normalized() : a0.unitOrthogonal();
  Vec3 a2 = n == 3 ? j.axes[2].normalized() : a0.cross(a1);
  if (std::abs(a0.dot(a1)) > 1e-9 || std::abs(a0.dot(a2)) > 1e-9 || std::abs(a1.dot(a2)) > 1e-9)
    throw Error("joint '" + j.name + "': the toolkit's joint angles need orthogonal axes");
  Mat3 B;
  B << a0, a1, a2;
  const double sigma = B.determinant() > 0 ? 1.0 : -1.0;
  const Mat3 M = B.transpose() * E * B;
  std::array<double, 3> q{0.0, 0.0, 0.0};
  if (n == 1) {
    // Only the rotation about a0: the angle of the part of E in the plane normal to a0.
    q[0] = sigma * std::atan2(M(2, 1) - M(1, 2), M(1, 1) + M(2, 2));
    return q;
  }
  const double s1 = std::clamp(M(0, 2), -1.0, 1.0);
  q[1] = sigma * std::asin(s1);
  if (std::abs(s1) < 1.0 - 1e-12) {
    q[0] = sigma * std::atan2(-M(1, 2), M(2, 2));
    if (n == 3) q[2] = sigma * std::atan2(-M(0, 1), M(0, 0));
  } else {
    // Gimbal lock: q0 and q2 turn about the same line; all of it to q0.
    q[0] = sigma * std::atan2(M(2, 1), M(1, 1));
  }
  return q;
}

}  // namespace stuntman::biped
