#include "stuntman/render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman::render {

Vec3 Camera::eye() const {
  const double c = std::cos(pitch);
  return target + distance * Vec3(c * std::sin(yaw), std::sin(pitch), c * std::cos(yaw));
}

Eigen::Matrix4f Camera::view() const {
  // The classic look-at: rows are the camera's right, up and backward axes.
  const Vec3 e = eye();
  const Vec3 f = (target - e).normalized();
  const Vec3 s = f.cross(Vec3::UnitY()).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(e);
  V(1, 3) = -u.dot(e);
  V(2, 3) = f.dot(e);
  return V.cast<float>();
}

Eigen::Matrix4f Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(fovY / 2);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
  P(2, 3) = 2 * farPlane * nearPlane / (nearPlane - farPlane);
  P(3, 2) = -1;
  return P.cast<float>();
}

void Camera::orbit(double dxPx, double dyPx) {
  yaw -= dxPx * 0.008;
  pitch = std::clamp(pitch + dyPx * 0.008, -1.5, 1.5);
}

void Camera::pan(double dxPx, double dyPx, double heightPx) {
  // One pixel moves the target by the size of a pixel at the target's depth.
  const double metresPerPx = 2 * distance * std::tan(fovY / 2) / std::max(heightPx, 1.0);
  const Vec3 f = (target - eye()).normalized();
  const Vec3 s = f.cross(Vec3::UnitY()).normalized();
  const Vec3 u = s.cross(f);
  target += metresPerPx * (-dxPx * s + dyPx * u);
}

void Camera::zoom(double wheelSteps) { distance = std::clamp(distance * std::pow(0.88, wheelSteps), 0.3, 100.0); }

void Camera::follow(const Vec3& point, double dt, double rate) {
  const double a = 1.0 - std::exp(-rate * std::max(dt, 0.0));
  target += a * (point - target);
}

Ray Camera::rayThrough(double xPx, double yPx, double widthPx, double heightPx) const {
  const double t = std::tan(fovY / 2);
  const double aspect = widthPx / std::max(heightPx, 1.0);
  const double nx = (2 * (xPx + 0.5) / widthPx - 1) * t * aspect;
  const double ny = (1 - 2 * (yPx + 0.5) / heightPx) * t;
  const Vec3 e = eye();
  const Vec3 f = (target - e).normalized();
  const Vec3 s = f.cross(Vec3::UnitY()).normalized();
  const Vec3 u = s.cross(f);
  return Ray{e, (f + nx * s + ny * u).normalized()};
}

}  // namespace stuntman::render
