// The push verb: momentum changes by F·Δt; body names; refusals.
#include "../contact/scene_helpers.hpp"

#include <cmath>

using namespace stuntman;
using namespace stuntman::test;

namespace {

// Two floating props without gravity, integrated by one simulator, and the push actuator.
std::unique_ptr<World> floating() {
  return sceneWorld(
      "world: {duration: 2, gravity: [0, 0, 0]}\n"
      "systems:\n"
      "  - {name: crate, type: articulated, model: ../models/box.yaml, position: [0, 1, 0]}\n"
      "  - {name: ball, type: articulated, model: ../models/ball.yaml, position: [3, 1, 0]}\n"
      "simulators:\n"
      "  - {name: sim, type: featherstone, systems: [crate, ball]}\n"
      "actuators:\n"
      "  - {name: push, type: push}\n");
}

}  // namespace

TEST_CASE("a push changes linear momentum by force times duration", "[push][scene]") {
  auto w = floating();
  System& crate = *w->findSystem("crate");
  w->runUntil(0.1);
  const Vec3 p0 = linearMomentum(crate);
  w->execute("push crate.box 40 0 -20 0.25");
  w->runUntil(1.0);
  // 0.25 s is 500 steps of 0.5 ms: the impulse is exact.
  const Vec3 dp = linearMomentum(crate) - p0;
  CHECK((dp - Vec3(10, 0, -5)).norm() < 1e-9);
  // The other body is untouched.
  CHECK(linearMomentum(*w->findSystem("ball")).norm() < 1e-12);
}

TEST_CASE("an off-centre push gives the same momentum and also spins the body", "[push][scene]") {
  auto w = floating();
  System& crate = *w->findSystem("crate");
  // At the crate's +x end, pushing along +z: a torque about -y.
  w->execute("push box 0 0 30 0.1 0.2 0 0");
  w->runUntil(0.5);
  CHECK((linearMomentum(crate) - Vec3(0, 0, 3)).norm() < 1e-9);
  // Angular momentum about the COM: r × J = (0.2, 0, 0) × (0, 0, 3) = (0, -0.6, 0) N*m*s, a bit
  // less since the point turns with the body: θ = α t²/2 with α = F r / I_yy = 36 rad/s², so the
  // lever arm shrinks by the mean of cos θ over T = 0.1 s, 1 - α² T⁴ / 40 = 0.99676.
  const BodyState& b = crate.bodies[0];
  const Mat3 I = b.R * Vec3(0.12, 0.166667, 0.166667).asDiagonal() * b.R.transpose();
  const Vec3 L = I * b.omega;
  CHECK(L.y() == Approx(-0.6 * (1 - 36.0 * 36.0 * 1e-4 / 40)).epsilon(1e-4));
  CHECK(std::abs(L.y()) < 0.6);
  CHECK(std::hypot(L.x(), L.z()) < 1e-9);
}

TEST_CASE("push: the push lasts its duration, names are checked", "[push][scene]") {
  auto w = floating();
  System& ball = *w->findSystem("ball");
  w->execute("push ball 2 0 0 0.1");  // a bare body name, unique: the ball system's body
  w->runUntil(0.05);
  const double mid = linearMomentum(ball).x();
  CHECK(mid == Approx(2 * 0.05).epsilon(1e-9));
  w->runUntil(0.5);
  CHECK(linearMomentum(ball).x() == Approx(0.2).epsilon(1e-9));
  CHECK_THROWS_WITH(w->execute("push crate.bx 1 0 0 1"), Catch::Contains("no body 'bx'") && Catch::Contains("did you mean 'box'"));
  CHECK_THROWS_WITH(w->execute("push nobody 1 0 0 1"), Catch::Contains("no body 'nobody'"));
  CHECK_THROWS_WITH(w->execute("push box 1 0 0 0"), Catch::Contains("SECONDS must be positive"));
  CHECK_THROWS_WITH(w->execute("push box 1 0 0 1 0.1"), Catch::Contains("X Y Z"));
}

TEST_CASE("push from a scene timeline", "[push][scene]") {
  auto w = sceneWorld(
      "world: {duration: 1, gravity: [0, 0, 0]}\n"
      "systems:\n"
      "  - {name: crate, type: articulated, model: ../models/box.yaml, position: [0, 1, 0]}\n"
      "simulators:\n"
      "  - {name: sim, type: featherstone, systems: [crate]}\n"
      "actuators:\n"
      "  - {name: push, type: push, systems: [crate]}\n"
      "timeline:\n"
      "  - {at: 0.2, do: \"push box 0 80 0 0.05\"}\n");
  w->runUntil(1.0);
  CHECK(linearMomentum(*w->findSystem("crate")).y() == Approx(4.0).epsilon(1e-9));
}
