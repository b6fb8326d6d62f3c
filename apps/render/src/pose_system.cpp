#include "stuntman/render/pose_system.hpp"

#include "stuntman/model_io.hpp"
#include "stuntman/render/overlays.hpp"
#include "stuntman/world.hpp"

namespace stuntman::render {

PoseSystem::PoseSystem(ModelDescription model) : model_(std::move(model)) {
  q = Eigen::VectorXd::Zero(model_.positionCount());
  v = Eigen::VectorXd::Zero(model_.dofCount());
  const std::vector<int> offsets = positionOffsets(model_);
  for (size_t j = 0; j < model_.joints.size(); ++j) {
    if (model_.joints[j].type == JointType::Free) q[offsets[j] + 6] = 1.0;
    if (model_.joints[j].type == JointType::Ball) q[offsets[j] + 3] = 1.0;
  }
  bodies.assign(model_.bodies.size(), BodyState{});
  comAccelerations.assign(model_.bodies.size(), Vec3::Zero());
  refresh();
}

void PoseSystem::init(World&) { refresh(); }

int PoseSystem::coordinateIndex(const std::string& dofName) const {
  const std::vector<int> offsets = positionOffsets(model_);
  for (size_t j = 0; j < model_.joints.size(); ++j)
    for (size_t d = 0; d < model_.joints[j].dofs.size(); ++d)
      if (model_.joints[j].dofs[d].name == dofName) return offsets[j] + int(d);
  return -1;
}

void PoseSystem::refresh(double dt) {
  using Eigen::AngleAxisd;
  using Eigen::Isometry3d;
  const std::vector<int> offsets = positionOffsets(model_);
  std::vector<Isometry3d> X(model_.bodies.size(), Isometry3d::Identity());
  for (size_t i = 0; i < model_.joints.size(); ++i) {
    const JointDescription& j = model_.joints[i];
    const int parent = j.parent.empty() ? -1 : model_.bodyIndex(j.parent);
    Isometry3d x = parent >= 0 ? X[size_t(parent)] : Isometry3d::Identity();
    x.translate(j.parentPosition);
    x.rotate(j.parentRotation);
    if (parent < 0 && (j.type == JointType::Free || j.type == JointType::Planar))
      x.translate(Vec3(0, model_.standingRootHeight, 0));
    // The joint's motion in its own frame, from its coordinates.
    const double* c = q.data() + offsets[i];
    switch (j.type) {
      case JointType::Fixed: break;
      case JointType::Revolute: x.rotate(AngleAxisd(c[0], j.axes[0].normalized())); break;
      case JointType::Prismatic: x.translate(c[0] * j.axes[0].normalized()); break;
      case JointType::Rot2:
      case JointType::Rot3:
        for (int k = 0; k < jointDofCount(j.type); ++k) x.rotate(AngleAxisd(c[k], j.axes[size_t(k)].normalized()));
        break;
      case JointType::Ball: x.rotate(Quat(c[3], c[0], c[1], c[2]).normalized()); break;
      case JointType::Planar:
        x.translate(Vec3(c[0], c[1], 0));
        x.rotate(AngleAxisd(c[2], Vec3::UnitZ()));
        break;
      case JointType::Free:
        x.translate(Vec3(c[0], c[1], c[2]));
        x.rotate(Quat(c[6], c[3], c[4], c[5]).normalized());
        break;
    }
    const int child = model_.bodyIndex(j.child);
    if (child >= 0) X[size_t(child)] = x;
  }
  for (size_t b = 0; b < bodies.size(); ++b) {
    BodyState& s = bodies[b];
    const Vec3 p = X[b].translation();
    const Mat3 R = X[b].linear();
    if (dt > 0) {
      s.v = (p - s.p) / dt;
      const Eigen::AngleAxisd dR(R * s.R.transpose());
      s.omega = dR.axis() * dR.angle() / dt;
    } else {
      s.v.setZero();
      s.omega.setZero();
    }
    s.p = p;
    s.R = R;
  }
}

std::unique_ptr<World> makePoseWorld(const std::string& modelFile, const std::string& name) {
  auto world = std::make_unique<World>();
  Instance<System> sys(new PoseSystem(loadModelFile(modelFile)), InstanceDeleter{});
  sys->setIdentity(name, "pose");
  world->add(std::move(sys));
  world->sceneFile = modelFile;
  world->init();
  return world;
}

}  // namespace stuntman::render
