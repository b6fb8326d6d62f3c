// Ankle torques within the sole (foot_torque.hpp: the statics).
#include "stuntman/biped/foot_torque.hpp"

#include "stuntman/biped/joint_angles.hpp"

#include <Eigen/Dense>

#include <algorithm>

namespace stuntman::biped {

std::array<Vec3, 2> ankleAxes(const ModelDescription& m, const LegModel& leg, std::span<const BodyState> bodies,
                              const System& system) {
  const JointDescription& A = m.joints[static_cast<size_t>(leg.ankle.joint)];
  const Mat3 frame = bodies[static_cast<size_t>(leg.shank)].R * A.parentRotation.toRotationMatrix();
  std::array<Vec3, 2> axes{frame * A.axes[0].normalized(), Vec3::Zero()};
  if (A.type == JointType::Rot2)
    axes[1] = frame * axisRotation(A.axes[0], BodyModel::q(system, leg.ankle[0])) * A.axes[1].normalized();
  return axes;
}

std::array<double, 2> addAnkleTorquesWithinSole(const ModelDescription& m, const LegModel& leg, const System& s,
                                                ControlOutput& out, const std::array<double, 2>& torque, double load,
                                                double margin) {
  const int n = std::min(2, leg.ankle.count);
  if (margin < 0.0) {
    for (int i = 0; i < n; ++i) out.addTorque(static_cast<size_t>(leg.ankle[i].ch), torque[static_cast<size_t>(i)]);
    return torque;
  }
  const std::span<const BodyState> bodies(s.bodies);
  const std::array<Vec3, 2> axis = ankleAxes(m, leg, bodies, s);
  // The servo's part (its PD now) and the whole, as moments on the foot.
  double pd[2] = {0, 0};
  Vec3 mServo = Vec3::Zero(), mWhole = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const DofCommand& cmd = out[static_cast<size_t>(leg.ankle[i].ch)];
    pd[i] = cmd.servo ? cmd.kp * (cmd.target - BodyModel::q(s, leg.ankle[i])) - cmd.kd * BodyModel::qd(s, leg.ankle[i])
                      : 0.0;
    mServo += pd[i] * axis[static_cast<size_t>(i)];
    mWhole += (pd[i] + torque[static_cast<size_t>(i)]) * axis[static_cast<size_t>(i)];
  }
  // The foot's ground axes.
  const Mat3& Rf = bodies[static_cast<size_t>(leg.foot)].R;
  Vec3 xf = Rf.col(0);
  xf.y() = 0.0;
  xf = xf.norm() > 1e-9 ? Vec3(xf.normalized()) : Vec3::UnitX();
  const Vec3 zf = xf.cross(Vec3::UnitY());
  // Centre-of-pressure moments and their bounds.
  const double N = std::max(0.0, load);
  const double fwdServo = -mServo.dot(zf), latServo = mServo.dot(xf);
  double fwd = -mWhole.dot(zf), lat = mWhole.dot(xf);
  const Sole& sole = leg.sole;
  auto cut = [](double value, double servo, double lo, double hi) {
    return std::clamp(value, std::min(lo, servo), std::max(hi, servo));
  };
  fwd = cut(fwd, fwdServo, N * std::min(0.0, sole.heel + margin), N * std::max(0.0, sole.toe - margin));
  lat = cut(lat, latServo, N * std::min(0.0, sole.left + margin), N * std::max(0.0, sole.right - margin));
  const Vec3 mCut = -fwd * zf + lat * xf + mWhole.dot(Vec3::UnitY()) * Vec3::UnitY();
  // Back to the DOFs: least squares on their axes.
  std::array<double, 2> added{0.0, 0.0};
  if (n == 1) {
    added[0] = mCut.dot(axis[0]) / axis[0].squaredNorm() - pd[0];
  } else {
    Eigen::Matrix<double, 3, 2> J;
    J << axis[0], axis[1];
    const Eigen::Vector2d T = (J.transpose() * J).ldlt().solve(J.transpose() * mCut);
    added = {T[0] - pd[0], T[1] - pd[1]};
  }
  for (int i = 0; i < n; ++i) out.addTorque(static_cast<size_t>(leg.ankle[i].ch), added[static_cast<size_t>(i)]);
  return added;
}

}  // namespace stuntman::biped
