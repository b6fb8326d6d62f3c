// The `articulated` System: a character or prop loaded from a model file, placed in the world.
//
// Coordinates follow the simulator's conventions (simulators/featherstone/.../model.hpp): a free
// root holds (position, unit quaternion x y z w) and a body twist [ω; v] in root-body axes; a
// planar root holds (x, y, θ) of its joint frame with q̇ = v; rotational joints hold angles.
#include "stuntman/model_io.hpp"
#include "stuntman/plugin.hpp"

#include <cmath>

namespace {

using namespace stuntman;

const ParamDecl kParams[] = {
    {"model", STUNTMAN_PARAM_PATH, nullptr, "", 1, 0, "model file (.yaml or .urdf), relative to the scene"},
    {"position", STUNTMAN_PARAM_NODE, "~", "m", 1, 0,
     "root position [x, y, z]; default: standing on y = 0 (model's standing_root_height)"},
    {"rotation", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "rad", 1, 0,
     "root orientation as a rotation vector (axis * angle); a planar root uses the z component"},
    {"velocity", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "m/s", 1, 0, "root linear velocity, world frame"},
    {"angular_velocity", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "rad/s", 1, 0, "root angular velocity, world frame"},
    {"pose", STUNTMAN_PARAM_NODE, "{}", "rad", 1, 0, "starting joint angles by DOF name, e.g. {knee_l.flex: 0.3}"},
    {"rest_pose", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "start unlisted DOFs at their rest angle (else 0)"},
};

class ArticulatedSystem : public System {
 public:
  void configure(const Params& p) override {
    // Configure may run again on `set`; only the model file is fixed after init.
    if (modelFile_.empty()) {
      modelFile_ = p.getPath("model");
      try {
        model_ = loadModelFile(modelFile_);
      } catch (const ModelError&) {
        throw;
      } catch (const std::exception& e) {
        throw ModelError(p.where("model"), e.what());
      }
    }
    checkPose(p);
  }

  const ModelDescription* model() const override { return &model_; }

  void init(World&) override { setInitialState(params()); }

 private:
  void checkPose(const Params& p) {
    const YAML::Node pose = p.node("pose");
    if (!pose.IsMap() && !pose.IsNull())
      throw SceneError(p.where("pose"), "expected a mapping of DOF names to angles, e.g. {knee_l.flex: 0.3}");
    std::vector<std::string> names;
    for (const auto& j : model_.joints)
      for (const auto& d : j.dofs) names.push_back(d.name);
    if (pose.IsMap()) {
      for (const auto& kv : pose) {
        const std::string name = kv.first.as<std::string>();
        if (dofCoordinate(name) < 0)
          throw SceneError(p.where("pose"), "no rotational or sliding DOF '" + name + "' in model '" + model_.name + "'" +
                                                didYouMean(name, names));
      }
    }
    const YAML::Node pos = p.node("position");
    if (!pos.IsNull() && (!pos.IsSequence() || pos.size() != 3))
      throw SceneError(p.where("position"), "expected [x, y, z] or nothing (stand on the ground)");
  }

  // The position coordinate of a named DOF whose coordinate is an angle or a length; -1 if none.
  int dofCoordinate(const std::string& name) const {
    int iq = 0;
    for (const auto& j : model_.joints) {
      const bool scalar = j.type == JointType::Revolute || j.type == JointType::Prismatic ||
                          j.type == JointType::Rot2 || j.type == JointType::Rot3;
      for (size_t k = 0; k < j.dofs.size(); ++k)
        if (scalar && j.dofs[k].name == name) return iq + static_cast<int>(k);
      iq += jointPositionCount(j.type);
    }
    return -1;
  }

  void setInitialState(const Params& p) {
    q = Eigen::VectorXd::Zero(model_.positionCount());
    v = Eigen::VectorXd::Zero(model_.dofCount());
    bodies.assign(model_.bodies.size(), BodyState{});
    comAccelerations.assign(model_.bodies.size(), Vec3::Zero());

    const YAML::Node pos = p.node("position");
    const Vec3 position = pos.IsNull() ? Vec3(0, model_.standingRootHeight, 0)
                                       : Vec3(pos[0].as<double>(), pos[1].as<double>(), pos[2].as<double>());
    const Vec3 rotvec = p.getVec3("rotation");
    const Vec3 linear = p.getVec3("velocity"), angular = p.getVec3("angular_velocity");
    const double angle = rotvec.norm();
    const Quat rotation = angle > 0 ? Quat(Eigen::AngleAxisd(angle, rotvec / angle)) : Quat::Identity();

    // Joint angles: rest angles, then the scene's pose.
    int iq = 0;
    for (const auto& j : model_.joints) {
      const int nq = jointPositionCount(j.type);
      if (p.getBool("rest_pose") && nq == static_cast<int>(j.dofs.size()) && j.type != JointType::Planar)
        for (size_t k = 0; k < j.dofs.size(); ++k) q[iq + static_cast<int>(k)] = j.dofs[k].rest;
      if (j.type == JointType::Ball) q[iq + 3] = 1.0;  // identity quaternion (x, y, z, w)
      iq += nq;
    }
    if (p.node("pose").IsMap())
      for (const auto& kv : p.node("pose")) q[dofCoordinate(kv.first.as<std::string>())] = kv.second.as<double>();

    // The root, expressed in its joint frame.
    const JointDescription& root = model_.joints.at(0);
    const Mat3 R_joint = root.parentRotation.toRotationMatrix();
    const Vec3 p_joint = R_joint.transpose() * (position - root.parentPosition);
    switch (root.type) {
      case JointType::Free: {
        const Quat qj = Quat(R_joint.transpose()) * rotation;
        q.segment<3>(0) = p_joint;
        q[3] = qj.x(), q[4] = qj.y(), q[5] = qj.z(), q[6] = qj.w();
        // Body twist in root-body axes: [ω; v of the body origin].
        const Mat3 R_world_body = R_joint * qj.toRotationMatrix();
        v.segment<3>(0) = R_world_body.transpose() * angular;
        v.segment<3>(3) = R_world_body.transpose() * linear;
        break;
      }
      case JointType::Planar: {
        const Vec3 lin = R_joint.transpose() * linear, ang = R_joint.transpose() * angular;
        q[0] = p_joint.x(), q[1] = p_joint.y(), q[2] = (R_joint.transpose() * rotvec).z();
        v[0] = lin.x(), v[1] = lin.y(), v[2] = ang.z();
        break;
      }
      default:
        break;  // a fixed-base model: the root joint's own coordinates come from `pose`
    }
  }

  std::string modelFile_;
  ModelDescription model_;
};

}  // namespace

STUNTMAN_PLUGIN("stuntman-articulated", "0.1.0",
                STUNTMAN_TYPE(System, "articulated", ArticulatedSystem, kParams,
                              "an articulated character or prop from a model file"))
