// The plain-data model: DOF and coordinate counts per joint type, names, look-ups.
#include "stuntman/model_description.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;

TEST_CASE("joint types have their DOF, coordinate and axis counts", "[model]") {
  CHECK(jointDofCount(JointType::Fixed) == 0);
  CHECK(jointDofCount(JointType::Revolute) == 1);
  CHECK(jointDofCount(JointType::Prismatic) == 1);
  CHECK(jointDofCount(JointType::Rot2) == 2);
  CHECK(jointDofCount(JointType::Rot3) == 3);
  CHECK(jointDofCount(JointType::Ball) == 3);
  CHECK(jointDofCount(JointType::Planar) == 3);
  CHECK(jointDofCount(JointType::Free) == 6);
  CHECK(jointPositionCount(JointType::Ball) == 4);
  CHECK(jointPositionCount(JointType::Free) == 7);
  CHECK(jointPositionCount(JointType::Rot3) == 3);
  CHECK(jointAxisCount(JointType::Rot2) == 2);
  CHECK(jointAxisCount(JointType::Planar) == 0);
}

TEST_CASE("joint and shape type names round-trip", "[model]") {
  for (JointType t : {JointType::Fixed, JointType::Revolute, JointType::Prismatic, JointType::Rot2, JointType::Rot3,
                      JointType::Ball, JointType::Planar, JointType::Free}) {
    REQUIRE(jointTypeFromName(jointTypeName(t)) == t);
  }
  for (ShapeType t : {ShapeType::Sphere, ShapeType::Capsule, ShapeType::Box, ShapeType::Mesh}) {
    REQUIRE(shapeTypeFromName(shapeTypeName(t)) == t);
  }
  CHECK_FALSE(jointTypeFromName("hinge").has_value());
}

TEST_CASE("model counts and look-ups", "[model]") {
  ModelDescription m;
  m.bodies.resize(2);
  m.bodies[0].name = "a";
  m.bodies[0].mass = 1.5;
  m.bodies[1].name = "b";
  m.bodies[1].mass = 2.0;
  m.joints.resize(2);
  m.joints[0].name = "root";
  m.joints[0].type = JointType::Free;
  m.joints[1].name = "j";
  m.joints[1].type = JointType::Ball;
  m.groups.push_back({"g", {"b"}, {}});
  CHECK(m.dofCount() == 9);
  CHECK(m.positionCount() == 11);
  CHECK(m.totalMass() == Approx(3.5));
  CHECK(m.bodyIndex("b") == 1);
  CHECK(m.bodyIndex("c") == -1);
  CHECK(m.jointIndex("j") == 1);
  CHECK(m.dofOffset(1) == 6);
  REQUIRE(m.group("g") != nullptr);
  CHECK(m.group("h") == nullptr);
}
