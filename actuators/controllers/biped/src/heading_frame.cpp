// The heading frame, the capture point and the feet's base of support (heading_frame.hpp).
#include "stuntman/biped/heading_frame.hpp"

#include "stuntman/sensors.hpp"

#include <cmath>

namespace stuntman::biped {

HeadingFrame HeadingFrame::at(const Sensors& s, const Vec3& origin) {
  HeadingFrame f;
  f.origin = origin;
  f.forward = s.heading;
  f.lateral = s.lateral;
  return f;
}

HeadingFrame HeadingFrame::facing(const Vec3& forward, const Vec3& origin) {
  HeadingFrame f;
  f.origin = origin;
  Vec3 h(forward.x(), 0.0, forward.z());
  f.forward = h.norm() > 1e-12 ? Vec3(h.normalized()) : Vec3::UnitX();
  f.lateral = f.forward.cross(Vec3::UnitY());
  return f;
}

Mat3 HeadingFrame::rotation() const {
  Mat3 R;
  R << forward, Vec3::UnitY(), lateral;
  return R;
}

Vec3 capturePoint(const Vec3& com, const Vec3& comVelocity, double groundHeight) {
  const double h = std::max(0.0, com.y() - groundHeight);
  const double t = std::sqrt(h / kGravity);
  return {com.x() + comVelocity.x() * t, groundHeight, com.z() + comVelocity.z() * t};
}

void feetSupport(const BodyModel& body, std::span<const BodyState> bodies, const std::array<bool, 2>& down,
                 const HeadingFrame& frame, SupportPolygon& out) {
  Vec2 points[16];
  size_t n = 0;
  for (int s = 0; s < kSides; ++s) {
    if (!down[static_cast<size_t>(s)]) continue;
    const LegModel& leg = body.leg[static_cast<size_t>(s)];
    const BodyState& foot = bodies[static_cast<size_t>(leg.foot)];
    for (const Vec3& p : leg.sole.points)
      if (n < 16) points[n++] = frame.ground(foot.toWorld(p));
  }
  if (n == 0) {
    out.clear();
    return;
  }
  out.build(std::span<const Vec2>(points, n));
}

}  // namespace stuntman::biped
