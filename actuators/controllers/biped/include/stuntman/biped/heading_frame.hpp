// The heading frame of a character and what balance reads in it: the sagittal and lateral axes
// on the ground from the pelvis (Sensors::heading, Sensors::lateral: v^f projected on the ground),
// the support polygon of the feet, the centre of mass and the capture point.
//
// Local coordinates (forward, up, lateral) = (x', y, z'): x' along the heading, y world up, z' the
// character's right (heading × y); right-handed like the world and like a body frame in the
// neutral pose, so rotation() is the world rotation of a flat foot pointing along the heading.
// The capture point of the linear inverted pendulum (Pratt et al. 2006, "Capture point: a step
// toward humanoid push recovery"; biomechanics-and-control.md): ξ = c + ċ √(h/g), horizontal, h the
// COM height above the ground point.
#pragma once

#include "stuntman/biped/body_model.hpp"
#include "stuntman/support_polygon.hpp"

namespace stuntman::biped {

constexpr double kGravity = 9.81;

struct HeadingFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 forward = Vec3::UnitX(), lateral = Vec3::UnitZ();  // unit, horizontal

  // The frame of the sensors' heading at `origin` (a ground point: the mid-ankle, the stance foot).
  static HeadingFrame at(const Sensors& s, const Vec3& origin);
  // The frame turned to face `forward` (a world direction, projected on the ground).
  static HeadingFrame facing(const Vec3& forward, const Vec3& origin);

  Vec3 toLocal(const Vec3& p) const { return vectorToLocal(p - origin); }
  Vec3 vectorToLocal(const Vec3& v) const { return {v.dot(forward), v.y(), v.dot(lateral)}; }
  Vec3 toWorld(const Vec3& local) const { return origin + vectorToWorld(local); }
  Vec3 vectorToWorld(const Vec3& l) const { return l.x() * forward + l.y() * Vec3::UnitY() + l.z() * lateral; }
  // Ground coordinates (forward, lateral) of a world point, for SupportPolygon.
  Vec2 ground(const Vec3& p) const {
    const Vec3 l = toLocal(p);
    return {l.x(), l.z()};
  }
  // Columns forward, up, lateral.
  Mat3 rotation() const;
};

// ξ = c + ċ √(h / g) on the ground (y of `groundHeight`), h = c_y − groundHeight.
Vec3 capturePoint(const Vec3& com, const Vec3& comVelocity, double groundHeight);

// The convex hull, in `frame`'s ground coordinates, of the soles of the feet flagged down (both
// when `down` is {true, true}), whether or not each point touches: the base of support the feet
// would give flat (at most 16 sole points in all). Empty when no foot is flagged.
void feetSupport(const BodyModel& body, std::span<const BodyState> bodies, const std::array<bool, 2>& down,
                 const HeadingFrame& frame, SupportPolygon& out);

}  // namespace stuntman::biped
