// An orbit camera: a target point, yaw and pitch about it, and a distance. World frame, y up, m.
//
// yaw is measured about +y from the +z axis (yaw 0 looks along -z, at the character's right side
// as the models face +x), pitch is the elevation of the eye above the target's horizontal plane.
#pragma once

#include "stuntman/model_description.hpp"

#include <Eigen/Core>

namespace stuntman::render {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = -Vec3::UnitZ();  // unit
};

struct Camera {
  Vec3 target{0.0, 0.9, 0.0};
  double yaw = 0.35;       // rad
  double pitch = 0.25;     // rad, clamped to (-1.5, 1.5)
  double distance = 4.0;   // m
  double fovY = 0.7;       // rad, vertical field of view
  double nearPlane = 0.05, farPlane = 200.0;  // m

  Vec3 eye() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(double aspect) const;

  // Mouse gestures, in pixels of a window `heightPx` tall.
  void orbit(double dxPx, double dyPx);
  void pan(double dxPx, double dyPx, double heightPx);
  void zoom(double wheelSteps);  // > 0 moves closer
  // Moves the target part of the way toward `point` (follow-character), rate in 1/s.
  void follow(const Vec3& point, double dt, double rate = 4.0);

  // The ray through pixel (x, y) of a width × height image, y down from the top (window convention).
  Ray rayThrough(double xPx, double yPx, double widthPx, double heightPx) const;
};

}  // namespace stuntman::render
