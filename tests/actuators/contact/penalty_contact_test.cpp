// The penalty contact laws as free functions, against values computed by hand.
#include "contact_sources.hpp"
#include "penalty_contact.hpp"

#include "stuntman/model_io.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::contact;

TEST_CASE("normal force: a spring-damper that only pushes", "[contact]") {
  const PenaltyContactSettings s;  // k_n 1e5 N/m, c_n 300 N*s/m
  // 1 cm deep, approaching at 0.1 m/s: 1000 + 30 N.
  CHECK(normalForce(s, 0.01, -0.1) == Approx(1030.0));
  // Leaving at 1 m/s: 1000 - 300 N, still pushing.
  CHECK(normalForce(s, 0.01, 1.0) == Approx(700.0));
  // Leaving at 10 m/s the damper would pull (1000 - 3000): clamped to zero.
  CHECK(normalForce(s, 0.01, 10.0) == 0.0);
  // Not penetrating: nothing, whatever the velocity.
  CHECK(normalForce(s, -0.01, -5.0) == 0.0);
  CHECK(normalForce(s, 0.0, -5.0) == 0.0);
}

TEST_CASE("friction: the anchor spring inside the Coulomb cone, clamped outside", "[contact]") {
  PenaltyContactSettings s;
  s.friction = 0.6;
  const double fn = 1000.0;  // cone radius 600 N
  SECTION("stick: 1 mm of elongation pulls back with k_t * 1 mm") {
    const FrictionForce f = frictionForce(s, Vec3(0.001, 0, 0), Vec3::Zero(), fn);
    CHECK(!f.sliding);
    CHECK((f.force - Vec3(-100, 0, 0)).norm() < 1e-9);
  }
  SECTION("stick with damping: -k_t δ - c_t v") {
    const FrictionForce f = frictionForce(s, Vec3(0, 0, 0.001), Vec3(0, 0, 0.5), fn);
    CHECK((f.force - Vec3(0, 0, -100 - 150)).norm() < 1e-9);
  }
  SECTION("slip: scaled onto the cone along the trial force") {
    const FrictionForce f = frictionForce(s, Vec3(0.01, 0, 0.01), Vec3::Zero(), fn);
    CHECK(f.sliding);
    CHECK(f.force.norm() == Approx(600.0));
    CHECK((f.force.normalized() - Vec3(-1, 0, -1).normalized()).norm() < 1e-12);
  }
  SECTION("no normal force, no friction") {
    const FrictionForce f = frictionForce(s, Vec3(0.01, 0, 0), Vec3(1, 0, 0), 0.0);
    CHECK(f.force.norm() == 0.0);
  }
  SECTION("the anchor slides so that the spring alone holds mu F_n") {
    bool sliding = false;
    const Vec3 e = slideElongation(s, Vec3(0.01, 0, 0), Vec3(1, 0, 0), fn, sliding);
    CHECK(sliding);
    CHECK((e - Vec3(0.006, 0, 0)).norm() < 1e-12);  // k_t * 6 mm = 600 N
    const Vec3 kept = slideElongation(s, Vec3(0.001, 0, 0), Vec3::Zero(), fn, sliding);
    CHECK(!sliding);
    CHECK((kept - Vec3(0.001, 0, 0)).norm() == 0.0);
  }
  for (double mu : {0.4, 1.0}) {
    s.friction = mu;
    CHECK(frictionForce(s, Vec3(1, 0, 0), Vec3::Zero(), fn).force.norm() == Approx(mu * fn));
  }
}

TEST_CASE("contact sources of the ball, the box and the robot", "[contact]") {
  const ModelDescription ball = loadModelFile(STUNTMAN_SOURCE_DIR "/assets/models/ball.yaml");
  auto sources = contactSources(ball, true, ShapeUse::Auto);
  REQUIRE(sources.size() == 1);
  CHECK(sources[0].radius == Approx(0.1));
  const ModelDescription box = loadModelFile(STUNTMAN_SOURCE_DIR "/assets/models/box.yaml");
  sources = contactSources(box, true, ShapeUse::Auto);
  REQUIRE(sources.size() == 8);
  for (const auto& c : sources) CHECK(c.local.cwiseAbs().isApprox(Vec3(0.2, 0.15, 0.15)));
  const ModelDescription robot = loadModelFile(STUNTMAN_SOURCE_DIR "/assets/models/robot.yaml");
  size_t points = 0;
  for (const auto& b : robot.bodies) points += b.contactPoints.size();
  sources = contactSources(robot, true, ShapeUse::Auto);
  CHECK(sources.size() == points);  // every robot body has contact points: no shapes in auto
  bool heel = false;
  for (const auto& c : sources) heel |= c.label == "foot_l.heel";
  CHECK(heel);
  CHECK(contactSources(robot, true, ShapeUse::All).size() > points);
}
