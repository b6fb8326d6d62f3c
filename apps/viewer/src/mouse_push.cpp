#include "stuntman/viewer/mouse_push.hpp"

#include <cstdio>

namespace stuntman::viewer {

Vec3 pushForce(const Vec3& grabbedWorld, const Vec3& cursorWorld, const PushSettings& s) {
  Vec3 f = s.stiffnessNPerM * (cursorWorld - grabbedWorld);
  if (f.norm() > s.maxForceN) f *= s.maxForceN / f.norm();
  return f;
}

Vec3 pointOnDragPlane(const render::Camera& camera, const render::Ray& ray, double planeDistance) {
  const Vec3 forward = (camera.target - camera.eye()).normalized();
  const double along = ray.direction.dot(forward);
  if (along < 1e-6) return ray.origin + planeDistance * ray.direction;
  return ray.origin + (planeDistance / along) * ray.direction;
}

std::string pushCommand(const std::string& system, const std::string& body, const Vec3& f, double seconds,
                        const Vec3& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "push %s.%s %.1f %.1f %.1f %.3f %.4f %.4f %.4f", system.c_str(), body.c_str(), f.x(),
                f.y(), f.z(), seconds, p.x(), p.y(), p.z());
  return buf;
}

}  // namespace stuntman::viewer
