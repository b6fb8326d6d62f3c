// buildModel: the code-built characters have the documented shape, bad input throws ModelError.
#include "test_helpers.hpp"

#include "stuntman/error.hpp"

#include <catch2/catch.hpp>

using namespace stuntman;
using namespace stuntman::fs;

TEST_CASE("The planar robot and the skeleton have the documented DOFs and mass", "[featherstone][build_model]") {
  const Model robot = buildModel(planarRobotDescription());
  CHECK(robot.nBodies == 14);
  CHECK(robot.nv == 16);
  CHECK(robot.nq == 16);
  CHECK(robot.totalMass == Approx(89.57));
  const Model skeleton = buildModel(skeletonDescription());
  CHECK(skeleton.nBodies == 16);
  CHECK(skeleton.nv == 37);
  CHECK(skeleton.nq == 38);
  CHECK(skeleton.totalMass == Approx(89.57).epsilon(1e-12));
  CHECK(skeleton.bodyIndex("foot_r") == 15);
  CHECK(skeleton.dofNames[skeleton.joints[skeleton.bodyIndex("thigh_l")].idxV] == "hip_l.flex");
  CHECK(skeleton.bodyOfVelocity(36) == 15);
  CHECK(skeleton.bodyOfPosition(6) == 0);
}

TEST_CASE("Random trees contain every joint type", "[featherstone][build_model]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Model m = makeRandomTree(seed);
    int seen = 0;
    for (const Joint& j : m.joints) seen |= 1 << static_cast<int>(j.type);
    CHECK(seen == 0xff);
  }
}

TEST_CASE("buildModel rejects bad descriptions with a ModelError", "[featherstone][build_model]") {
  const ModelDescription good = skeletonDescription();
  REQUIRE_NOTHROW(buildModel(good));
  auto expectError = [](ModelDescription d, const char* fragment) {
    try {
      buildModel(d);
      FAIL("expected a ModelError containing '" << fragment << "'");
    } catch (const ModelError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(fragment) != std::string::npos);
    }
  };
  {
    ModelDescription d = good;
    d.joints.pop_back();
    expectError(d, "one joint per body");
  }
  {
    ModelDescription d = good;
    d.joints[0].dofs.assign(6, DofDescription{});
    for (int k = 0; k < 6; ++k) d.joints[0].dofs[k].name = "root." + std::to_string(k);
    d.joints[0].dofs[5].armature = 0.1;
    expectError(d, "armature on a free joint");
  }
  {
    ModelDescription d = good;
    size_t hinge = 1;
    while (d.joints[hinge].type != JointType::Revolute) ++hinge;
    d.joints[hinge].dofs.assign(1, DofDescription{.name = "hinge", .armature = -0.1});
    expectError(d, "finite armature >= 0");
  }
  {
    ModelDescription d = good;
    d.joints[3].parent = "nobody";
    expectError(d, "parent 'nobody'");
  }
  {
    ModelDescription d = good;
    d.joints[1].parent = "foot_r";  // comes after its child
    expectError(d, "listed before");
  }
  {
    ModelDescription d = good;
    d.bodies[2].mass = 0.0;
    expectError(d, "positive mass");
  }
  {
    ModelDescription d = good;
    d.bodies[2].inertia(0, 0) = -1.0;
    expectError(d, "positive semi-definite");
  }
  {
    ModelDescription d = good;
    d.joints[2].axes[0] = Vec3::Zero();
    expectError(d, "nonzero finite axes[0]");
  }
  {
    ModelDescription d = good;
    d.joints[1].axes[2] = d.joints[1].axes[0];
    expectError(d, "rot3 axes");
  }
  {
    ModelDescription d = good;
    d.joints[1].dofs.pop_back();
    expectError(d, "expected 3 DOF descriptions");
  }
  {
    ModelDescription d = good;
    d.bodies[3].name = d.bodies[2].name;
    expectError(d, "appears twice");
  }
}
