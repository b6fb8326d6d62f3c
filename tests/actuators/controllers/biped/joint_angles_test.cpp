// Joint angles from rotations, against the model's own joint maps (poseBodies).
#include "stuntman/biped/joint_angles.hpp"

#include "biped_test_models.hpp"
#include "stuntman/sensors.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace stuntman;
using namespace stuntman::biped;
using stuntman::test::skeleton;

TEST_CASE("joint angles invert every rot3, rot2 and revolute joint of the skeleton", "[biped]") {
  const ModelDescription& m = skeleton().model;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int checked = 0;
  for (const JointDescription& j : m.joints) {
    if (j.type != JointType::Rot3 && j.type != JointType::Rot2 && j.type != JointType::Revolute) continue;
    for (int trial = 0; trial < 50; ++trial) {
      std::array<double, 3> q{u(rng), u(rng), u(rng)};
      if (j.type != JointType::Rot3) q[2] = 0.0;
      if (j.type == JointType::Revolute) q[1] = 0.0;
      const std::array<double, 3> back = jointAngles(j, jointRotation(j, q));
      for (int i = 0; i < 3; ++i) CHECK(back[static_cast<size_t>(i)] == Approx(q[static_cast<size_t>(i)]).margin(1e-9));
      ++checked;
    }
  }
  CHECK(checked == 50 * 15);
}

TEST_CASE("jointRotation is the map poseBodies applies", "[biped]") {
  const ModelDescription& m = skeleton().model;
  const ControlOutput& out = skeleton().channels;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.positionCount());
  q[6] = 1.0;  // root quaternion w
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (size_t i = 0; i < out.size(); ++i) q[out[i].q] = u(rng);
  const std::vector<BodyState> bodies = poseBodies(m, q);
  for (size_t b = 1; b < m.joints.size(); ++b) {
    const JointDescription& j = m.joints[b];
    std::array<double, 3> angles{0, 0, 0};
    int k = 0;
    for (const DofDescription& d : j.dofs)
      angles[static_cast<size_t>(k++)] = q[out[static_cast<size_t>(out.find(d.name))].q];
    const Mat3 parent = bodies[static_cast<size_t>(m.bodyIndex(j.parent))].R;
    const Mat3 expected = parent * j.parentRotation.toRotationMatrix() * jointRotation(j, angles);
    CHECK((expected - bodies[b].R).norm() < 1e-12);
  }
}

TEST_CASE("joint angles refuse a joint that does not rotate", "[biped]") {
  JointDescription j;
  j.name = "slide";
  j.type = JointType::Prismatic;
  CHECK_THROWS_WITH(jointAngles(j, Mat3::Identity()), Catch::Contains("slide"));
}
