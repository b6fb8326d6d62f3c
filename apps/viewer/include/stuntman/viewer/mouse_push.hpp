// Mouse push: a body grabbed under the cursor is pulled toward the cursor with a force that grows
// with the drag distance, applied through the world's `push` verb (actuators/push:
// `push BODY FX FY FZ SECONDS [X Y Z]`, F in the world frame, the point in the body frame).
#pragma once

#include "stuntman/render/camera.hpp"
#include "stuntman/render/picking.hpp"

#include <optional>
#include <string>

namespace stuntman::viewer {

struct PushSettings {
  double stiffnessNPerM = 600.0;  // force per metre of drag
  double maxForceN = 1500.0;
  double pulse = 0.05;            // s: each push command lasts this long and is renewed while dragging
};

struct PushDrag {
  render::PickHit hit;          // what was grabbed, and where on the body
  Vec3 grabbedWorld = Vec3::Zero();  // the grabbed point now (it moves with the body)
  Vec3 cursorWorld = Vec3::Zero();   // the cursor on the drag plane
  double planeDistance = 0.0;   // along the camera's forward axis, m: the plane the cursor moves in
  double nextPushTime = -1.0;   // world time of the next renewal
};

// F = k (cursor − grabbed point), its magnitude clamped to maxForceN.
Vec3 pushForce(const Vec3& grabbedWorld, const Vec3& cursorWorld, const PushSettings& s = {});
// The point where `ray` meets the plane facing the camera at `planeDistance` along its forward axis.
Vec3 pointOnDragPlane(const render::Camera& camera, const render::Ray& ray, double planeDistance);
// "push SYSTEM.BODY FX FY FZ SECONDS X Y Z" with the point in the body frame.
std::string pushCommand(const std::string& system, const std::string& body, const Vec3& force, double seconds,
                        const Vec3& pointInBody);

}  // namespace stuntman::viewer
