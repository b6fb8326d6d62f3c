// Our URDF export read by an independent parser: ROS's urdfdom (urdf::parseURDF, Debian
// liburdfdom-dev). model_io_test checks that export then our own import gives the model back; this
// checks that what we write is URDF another reader understands the same way: the tree (links and
// joints, parents and children), the masses, the axes and the limits.
#include "stuntman/model_io.hpp"

#include <urdf_parser/urdf_parser.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace stuntman;

namespace {

const std::string kModels = std::string(STUNTMAN_SOURCE_DIR) + "/assets/models/";

// Chain links of a rot2/rot3 joint carry this mass each (docs/model_format.md, URDF).
constexpr double kChainLinkMass = 1e-6;

bool isChainLink(const std::string& name) { return name.find("__dof") != std::string::npos; }

const DofDescription& dof(const ModelDescription& m, const std::string& name) {
  for (const auto& j : m.joints)
    for (const auto& d : j.dofs)
      if (d.name == name) return d;
  throw std::runtime_error("no DOF named '" + name + "'");
}

}  // namespace

TEST_CASE("urdfdom parses the exported characters with our tree, masses and limits", "[model][urdf]") {
  struct Case {
    const char* file;
    size_t links, joints, chainLinks;
    const char* root;
  };
  // Robot: 14 bodies and a "world" link under its planar root; 13 hinges and the planar joint.
  // Skeleton: 16 bodies and 16 chain links (6 rot3 joints x 2, 4 rot2 x 1); 31 revolute joints,
  // one per rotational DOF; the free root is the floating base (no joint), so the root link is the
  // pelvis.
  const Case cases[] = {{"robot.yaml", 15, 14, 0, "world"}, {"skeleton.yaml", 32, 31, 16, "pelvis"}};
  for (const auto& c : cases) {
    INFO(c.file);
    const ModelDescription m = loadModelFile(kModels + c.file);
    const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(modelToUrdf(m));
    REQUIRE(u);
    CHECK(u->getName() == m.name);
    CHECK(u->links_.size() == c.links);
    CHECK(u->joints_.size() == c.joints);
    REQUIRE(u->getRoot());
    CHECK(u->getRoot()->name == c.root);

    // Masses: the bodies' links sum to the paper's 89.57 kg; the chain links add 1e-6 kg each.
    double bodyMass = 0, chainMass = 0;
    size_t chainLinks = 0;
    for (const auto& [name, link] : u->links_) {
      if (!link->inertial) continue;
      if (isChainLink(name)) {
        chainMass += link->inertial->mass;
        ++chainLinks;
      } else {
        bodyMass += link->inertial->mass;
      }
    }
    CHECK(chainLinks == c.chainLinks);
    CHECK(std::abs(bodyMass - 89.57) < 1e-6);
    CHECK(std::abs(chainMass - static_cast<double>(c.chainLinks) * kChainLinkMass) < 1e-12);
    CHECK(std::abs(bodyMass - m.totalMass()) < 1e-9);
    // Every body is a link with our mass and inertia about its COM.
    for (const auto& b : m.bodies) {
      INFO(b.name);
      const urdf::LinkConstSharedPtr link = u->getLink(b.name);
      REQUIRE(link);
      REQUIRE(link->inertial);
      CHECK(link->inertial->mass == Approx(b.mass).epsilon(1e-12));
      CHECK(link->inertial->ixx == Approx(b.inertia(0, 0)).epsilon(1e-12));
      CHECK(link->inertial->izz == Approx(b.inertia(2, 2)).epsilon(1e-12));
      CHECK(link->inertial->origin.position.y == Approx(b.com.y()).margin(1e-12));
    }

    // A hinge: the knee, from thigh to shank about -z (flexion positive), with our limits.
    const urdf::JointConstSharedPtr knee = u->getJoint("knee_l");
    REQUIRE(knee);
    CHECK(knee->type == urdf::Joint::REVOLUTE);
    CHECK(knee->parent_link_name == "thigh_l");
    CHECK(knee->child_link_name == "shank_l");
    CHECK(knee->axis.z == Approx(-1.0));
    REQUIRE(knee->limits);
    const DofDescription& kneeDof = dof(m, "knee_l.flex");
    CHECK(knee->limits->lower == kneeDof.lower);
    CHECK(knee->limits->upper == kneeDof.upper);
    CHECK(knee->limits->effort == kneeDof.torqueLimit);
    if (m.name == "robot") {
      CHECK(kneeDof.upper == 3.0);  // the robot's knee folds past the human range (kneeling)
      const urdf::JointConstSharedPtr root = u->getJoint("root");
      REQUIRE(root);
      CHECK(root->type == urdf::Joint::PLANAR);
      CHECK(root->parent_link_name == "world");
    } else {
      CHECK(kneeDof.upper == 2.27);
      // A rot3 joint's second DOF is the revolute joint hip_l__dof1, between the chain links,
      // about hip_l's second axis with hip_l.abd's limits.
      const urdf::JointConstSharedPtr abd = u->getJoint("hip_l__dof1");
      REQUIRE(abd);
      CHECK(abd->type == urdf::Joint::REVOLUTE);
      CHECK(abd->parent_link_name == "hip_l__dof1");
      CHECK(abd->child_link_name == "hip_l__dof2");
      const Vec3& axis = m.joints[m.jointIndex("hip_l")].axes[1];
      CHECK(abd->axis.x == Approx(axis.x()));
      CHECK(abd->axis.z == Approx(axis.z()).margin(1e-15));
      REQUIRE(abd->limits);
      CHECK(abd->limits->lower == dof(m, "hip_l.abd").lower);
      CHECK(abd->limits->upper == dof(m, "hip_l.abd").upper);
      CHECK(abd->limits->effort == dof(m, "hip_l.abd").torqueLimit);
      // The ankle's second DOF ends in the foot.
      const urdf::JointConstSharedPtr inv = u->getJoint("ankle_r__dof1");
      REQUIRE(inv);
      CHECK(inv->child_link_name == "foot_r");
      REQUIRE(inv->limits);
      CHECK(inv->limits->lower == dof(m, "ankle_r.inv").lower);
      CHECK(inv->limits->upper == dof(m, "ankle_r.inv").upper);
    }
  }
}
