// The heading frame, the capture point and the feet's base of support.
#include "stuntman/biped/heading_frame.hpp"

#include "biped_test_models.hpp"
#include "stuntman/sensors.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>

using namespace stuntman;
using namespace stuntman::biped;

TEST_CASE("heading frame: local coordinates, right-handed, round trip", "[biped]") {
  const HeadingFrame f = HeadingFrame::facing(Vec3(0, 0.3, 1), Vec3(1, 0, 2));  // facing +z, tilt ignored
  CHECK((f.forward - Vec3::UnitZ()).norm() < 1e-12);
  CHECK((f.lateral - Vec3(-1, 0, 0)).norm() < 1e-12);  // the right of a character facing +z is −x
  CHECK(f.rotation().determinant() == Approx(1.0));
  const Vec3 p(0.3, 0.7, -0.4);
  CHECK((f.toWorld(f.toLocal(p)) - p).norm() < 1e-12);
  const Vec3 l = f.toLocal(Vec3(1, 0.5, 3));
  CHECK(l.x() == Approx(1.0));  // one metre ahead
  CHECK(l.y() == Approx(0.5));
  CHECK(l.z() == Approx(0.0).margin(1e-12));
}

TEST_CASE("capture point of the linear inverted pendulum", "[biped]") {
  // h = 1 m, ċ = 0.5 m/s forward: ξ = c + ċ √(h/g) = 0.5 / √9.81 = 0.1596 m ahead.
  const Vec3 xi = capturePoint(Vec3(0, 1.0, 0), Vec3(0.5, -3.0, 0.2), 0.0);
  CHECK(xi.x() == Approx(0.5 / std::sqrt(9.81)));
  CHECK(xi.z() == Approx(0.2 / std::sqrt(9.81)));
  CHECK(xi.y() == 0.0);
}

TEST_CASE("feet support of the standing skeleton, turned, in its heading frame", "[biped]") {
  const auto& c = stuntman::test::skeleton();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(c.model.positionCount());
  const Quat yaw(Eigen::AngleAxisd(0.7, Vec3::UnitY()));
  q[1] = c.model.standingRootHeight;
  q[3] = yaw.x(), q[4] = yaw.y(), q[5] = yaw.z(), q[6] = yaw.w();
  const std::vector<BodyState> bodies = poseBodies(c.model, q);
  const Vec3 forward = bodies[0].R * Vec3::UnitX();
  const HeadingFrame frame = HeadingFrame::facing(forward, bodies[0].p);
  SupportPolygon both, left;
  feetSupport(c.body, bodies, {true, true}, frame, both);
  feetSupport(c.body, bodies, {true, false}, frame, left);
  // Both feet: heel to toe along the heading, outer edge to outer edge across (hips ±0.09, soles
  // ±0.0495): 0.27360 × 0.279 m.
  CHECK(both.extent(Vec2(1, 0)) == Approx(0.2736));
  CHECK(both.extent(Vec2(0, 1)) == Approx(0.279));
  CHECK(both.area() == Approx(0.2736 * 0.279));
  CHECK(both.contains(Vec2(0.05, 0.0)));        // the pelvis' projection is over the middle
  CHECK_FALSE(left.contains(Vec2(0.05, 0.0)));  // and off the left foot alone
  CHECK(left.contains(Vec2(0.05, -0.09)));
  SupportPolygon none;
  feetSupport(c.body, bodies, {false, false}, frame, none);
  CHECK(none.empty());
}
