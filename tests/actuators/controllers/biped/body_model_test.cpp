// The toolkit reads each character's geometry from its model file, not from constants.
#include "biped_test_models.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::biped;
using stuntman::test::Character;
using stuntman::test::robot;
using stuntman::test::skeleton;

TEST_CASE("body model: the skeleton's legs, arms and trunk from skeleton.yaml", "[biped]") {
  const Character& c = skeleton();
  const BodyModel& b = c.body;
  CHECK_FALSE(b.planar);
  CHECK(b.mass == Approx(89.57).epsilon(1e-4));
  for (int s = 0; s < 2; ++s) {
    const LegModel& leg = b.leg[static_cast<size_t>(s)];
    CHECK(leg.hip.count == 3);
    CHECK(leg.knee.count == 1);
    CHECK(leg.ankle.count == 2);
    // skeleton.yaml: knee at [0, -0.441, 0] in the thigh, ankle at [0, -0.4428, 0] in the shank.
    CHECK(leg.thighLength == Approx(0.441));
    CHECK(leg.shankLength == Approx(0.4428));
    CHECK(leg.hipOffset.z() == Approx(s == 0 ? -0.09 : 0.09));
    // The sole: heel -0.05472, toe 0.21888, edges ±0.0495, 0.0702 below the ankle.
    CHECK(leg.sole.heel == Approx(-0.05472));
    CHECK(leg.sole.toe == Approx(0.21888));
    CHECK(leg.sole.left == Approx(-0.0495));
    CHECK(leg.sole.right == Approx(0.0495));
    CHECK(leg.sole.depth == Approx(0.0702));
    CHECK(leg.sole.points.size() == 4);
    // Ranges from the model: hip flexion [-2.09, 0.35], knee [-0.05, 2.27].
    CHECK(leg.hip[0].lower == Approx(-2.09));
    CHECK(leg.knee[0].upper == Approx(2.27));
    CHECK(c.channels[static_cast<size_t>(leg.knee[0].ch)].name == (s == 0 ? "knee_l.flex" : "knee_r.flex"));
    const ArmModel& arm = b.arm[static_cast<size_t>(s)];
    REQUIRE(arm.ok());
    CHECK(arm.shoulder.count == 3);
    CHECK(arm.upperArmLength == Approx(0.3348));
    CHECK(arm.forearmLength == Approx(0.2628));
    CHECK(arm.handReach == Approx(0.1944));
    CHECK(c.model.bodies[static_cast<size_t>(arm.trunk)].name == "thorax");
  }
  CHECK(b.waist.count == 3);
  CHECK(b.neck.count == 3);
  CHECK(b.back.count == 1);
  // The standing hip height agrees with the model's standing root height (the pelvis frame sits
  // at the hip centres' height).
  CHECK(b.hipHeight(0) == Approx(c.model.standingRootHeight).margin(1e-3));
}

TEST_CASE("body model: the planar robot's hinges from robot.yaml", "[biped]") {
  const Character& c = robot();
  const BodyModel& b = c.body;
  CHECK(b.planar);
  for (int s = 0; s < 2; ++s) {
    const LegModel& leg = b.leg[static_cast<size_t>(s)];
    CHECK(leg.hip.count == 1);
    CHECK(leg.ankle.count == 1);
    CHECK(leg.thighLength == Approx(0.441));
    CHECK(leg.shankLength == Approx(0.4428));
    CHECK(leg.sole.heel < 0);
    CHECK(leg.sole.toe > 0.2);
    const ArmModel& arm = b.arm[static_cast<size_t>(s)];
    REQUIRE(arm.ok());
    CHECK_FALSE(arm.wrist.ok());
    CHECK(arm.forearmLength > 0.2);
  }
  CHECK(b.waist.count == 1);
}

TEST_CASE("body model: a model without legs is refused with the joint's name", "[biped]") {
  ModelDescription m = skeleton().model;
  for (auto& j : m.joints)
    if (j.name == "knee_r") j.name = "knee_right";
  const ControlOutput out(m);
  CHECK_THROWS_WITH(BodyModel::fromModel(m, out), Catch::Contains("has no joint 'knee_r'"));
}
