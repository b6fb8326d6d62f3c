// Model queries and the sizing of Data: the only place that allocates algorithm memory.
#include "stuntman/featherstone/model.hpp"

namespace stuntman::fs {

int dofCount(JointType type) {
  switch (type) {
    case JointType::Fixed: return 0;
    case JointType::Revolute: return 1;
    case JointType::Prismatic: return 1;
    case JointType::Rot2: return 2;
    case JointType::Rot3: return 3;
    case JointType::Ball: return 3;
    case JointType::Planar: return 3;
    case JointType::Free: return 6;
  }
  return 0;
}

int positionCount(JointType type) {
  switch (type) {
    case JointType::Ball: return 4;
    case JointType::Free: return 7;
    default: return dofCount(type);
  }
}

const char* typeName(JointType type) {
  switch (type) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Rot2: return "rot2";
    case JointType::Rot3: return "rot3";
    case JointType::Ball: return "ball";
    case JointType::Planar: return "planar";
    case JointType::Free: return "free";
  }
  return "?";
}

int Model::bodyIndex(const std::string& name) const {
  for (int i = 0; i < nBodies; ++i) {
    if (bodyNames[i] == name) return i;
  }
  return -1;
}

int Model::bodyOfVelocity(int k) const {
  for (int i = 0; i < nBodies; ++i) {
    if (k >= joints[i].idxV && k < joints[i].idxV + joints[i].nv) return i;
  }
  return -1;
}

int Model::bodyOfPosition(int k) const {
  for (int i = 0; i < nBodies; ++i) {
    if (k >= joints[i].idxQ && k < joints[i].idxQ + joints[i].nq) return i;
  }
  return -1;
}

Data::Data(const Model& model)
    : X_lambda(model.nBodies),
      X_0(model.nBodies),
      S(Matrix6X::Zero(6, model.nv)),
      v(model.nBodies, Vec6::Zero()),
      c(model.nBodies, Vec6::Zero()),
      a(model.nBodies, Vec6::Zero()),
      S_F(Matrix6X::Zero(6, model.nv)),
      c_F(model.nBodies, Vec6::Zero()),
      IA(model.nBodies, Mat6::Zero()),
      pA(model.nBodies, Vec6::Zero()),
      U(Matrix6X::Zero(6, model.nv)),
      Dinv(model.nBodies, Mat6::Zero()),
      u(Eigen::VectorXd::Zero(model.nv)),
      a_F(model.nBodies, Vec6::Zero()),
      S_P(Eigen::Matrix3Xd::Zero(3, model.nv)),
      U_P(Eigen::Matrix3Xd::Zero(3, model.nv)),
      c_P(model.nBodies, Vec3::Zero()),
      pA_P(model.nBodies, Vec3::Zero()),
      a_P(model.nBodies, Vec3::Zero()),
      IA_P(model.nBodies, Mat3::Zero()),
      Dinv_P(model.nBodies, Mat3::Zero()),
      f(model.nBodies, Vec6::Zero()),
      Ic(model.nBodies),
      H(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      zeroV(Eigen::VectorXd::Zero(model.nv)) {
  // Constant motion subspaces are written once; forwardKinematics rewrites the q-dependent ones.
  for (int i = 0; i < model.nBodies; ++i) {
    const Joint& j = model.joints[i];
    switch (j.type) {
      case JointType::Revolute: S.col(j.idxV).head<3>() = j.axes[0]; break;
      case JointType::Prismatic: S.col(j.idxV).tail<3>() = j.axes[0]; break;
      case JointType::Ball: S.block<3, 3>(0, j.idxV).setIdentity(); break;
      case JointType::Free: S.block<6, 6>(0, j.idxV).setIdentity(); break;
      default: break;
    }
  }
}

}  // namespace stuntman::fs
