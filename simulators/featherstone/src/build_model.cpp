// ModelDescription -> Model: validation at the API edge, then the tree in Featherstone's form
// (parents λ(i), X_tree, compact inertias, coordinate offsets).
#include "stuntman/featherstone/build_model.hpp"
#include "stuntman/featherstone/planar_aba.hpp"

#include "stuntman/error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <unordered_set>

namespace stuntman::fs {

namespace {

[[noreturn]] void fail(const ModelDescription& d, const std::string& what) {
  std::ostringstream msg;
  msg << "model '" << d.name << "'";
  if (!d.sourceFile.empty()) msg << " (" << d.sourceFile << ")";
  msg << ": " << what;
  throw ModelError(msg.str());
}

bool finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

}  // namespace

Model buildModel(const ModelDescription& d) {
  if (d.bodies.empty()) fail(d, "expected at least one body, found none");
  if (d.bodies.size() != d.joints.size()) {
    fail(d, "expected one joint per body, found " + std::to_string(d.bodies.size()) + " bodies and " +
                std::to_string(d.joints.size()) + " joints");
  }
  Model m;
  m.nBodies = static_cast<int>(d.bodies.size());
  std::unordered_set<std::string> names;
  int idxQ = 0, idxV = 0;
  for (int i = 0; i < m.nBodies; ++i) {
    const BodyDescription& body = d.bodies[i];
    const JointDescription& jd = d.joints[i];
    const std::string where = "joint '" + jd.name + "' (body '" + body.name + "')";
    if (!names.insert(body.name).second) fail(d, "body name '" + body.name + "' appears twice");
    if (!jd.child.empty() && jd.child != body.name) {
      fail(d, where + ": expected child '" + body.name + "' (joints[i] moves bodies[i]), found '" + jd.child + "'");
    }

    // Parent: the world or an earlier body.
    int parent = -1;
    if (!jd.parent.empty()) {
      for (int k = 0; k < i; ++k) {
        if (d.bodies[k].name == jd.parent) parent = k;
      }
      if (parent < 0) fail(d, where + ": parent '" + jd.parent + "' is not a body listed before it");
    }

    // Inertia: positive mass, symmetric positive semi-definite rotational inertia.
    if (!(body.mass > 0.0) || !std::isfinite(body.mass)) {
      fail(d, "body '" + body.name + "': expected a positive mass, found " + std::to_string(body.mass));
    }
    if (!finite(body.com) || !finite(body.inertia) ||
        (body.inertia - body.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + body.inertia.norm())) {
      fail(d, "body '" + body.name + "': expected a finite symmetric inertia and centre of mass");
    }
    const double minEig = Eigen::SelfAdjointEigenSolver<Mat3>(body.inertia, Eigen::EigenvaluesOnly).eigenvalues()(0);
    if (minEig < -1e-12) {
      fail(d, "body '" + body.name + "': expected a positive semi-definite inertia, found eigenvalue " +
                  std::to_string(minEig));
    }

    // Joint placement and axes.
    Joint joint;
    joint.type = jd.type;
    joint.nq = positionCount(jd.type);
    joint.nv = dofCount(jd.type);
    joint.idxQ = idxQ;
    joint.idxV = idxV;
    const int nAxes = (jd.type == JointType::Revolute || jd.type == JointType::Prismatic) ? 1
                      : jd.type == JointType::Rot2                                         ? 2
                      : jd.type == JointType::Rot3                                         ? 3
                                                                                           : 0;
    for (int k = 0; k < nAxes; ++k) {
      const double norm = jd.axes[k].norm();
      if (!std::isfinite(norm) || norm < 1e-9) {
        fail(d, where + ": expected a nonzero finite axes[" + std::to_string(k) + "]");
      }
      joint.axes[k] = jd.axes[k] / norm;
    }
    if (jd.type == JointType::Rot2 && joint.axes[0].cross(joint.axes[1]).norm() < 1e-6) {
      fail(d, where + ": rot2 axes must not be parallel");
    }
    if (jd.type == JointType::Rot3) {
      Mat3 A;
      A << joint.axes[0], joint.axes[1], joint.axes[2];
      if (std::abs(A.determinant()) < 1e-6) {
        fail(d, where + ": rot3 axes must be independent at zero angles (found a singular set)");
      }
    }
    const double qn = jd.parentRotation.norm();
    if (!finite(jd.parentPosition) || !std::isfinite(qn) || qn < 1e-9) {
      fail(d, where + ": expected a finite parent position and a nonzero parent rotation");
    }
    const Mat3 R = jd.parentRotation.normalized().toRotationMatrix();
    joint.treeRotationIdentity = (R - Mat3::Identity()).cwiseAbs().maxCoeff() == 0.0;

    // DOF names.
    if (!jd.dofs.empty() && static_cast<int>(jd.dofs.size()) != joint.nv) {
      fail(d, where + ": expected " + std::to_string(joint.nv) + " DOF descriptions for a " +
                  typeName(jd.type) + " joint, found " + std::to_string(jd.dofs.size()));
    }
    for (int k = 0; k < joint.nv; ++k) {
      m.dofNames.push_back(jd.dofs.empty() ? jd.name + "." + std::to_string(k) : jd.dofs[k].name);
    }

    m.parent.push_back(parent);
    m.joints.push_back(joint);
    m.X_tree.push_back(Transform::fromPose(R, jd.parentPosition));
    m.I.push_back(Inertia::fromMassComInertia(body.mass, body.com, body.inertia));
    m.com.push_back(body.com);
    m.inertiaAtCom.push_back(0.5 * (body.inertia + body.inertia.transpose()));
    m.inertiaAtComInverse.push_back(m.inertiaAtCom.back().inverse());
    m.bodyNames.push_back(body.name);
    m.jointNames.push_back(jd.name);
    m.totalMass += body.mass;
    idxQ += joint.nq;
    idxV += joint.nv;
  }
  m.nq = idxQ;
  m.nv = idxV;
  m.armature = Eigen::VectorXd::Zero(m.nv);
  for (int i = 0; i < m.nBodies; ++i) {
    const JointDescription& jd = d.joints[i];
    for (int k = 0; k < static_cast<int>(jd.dofs.size()); ++k) {
      const double a = jd.dofs[k].armature;
      if (!(a >= 0.0) || !std::isfinite(a)) fail(d, "DOF '" + jd.dofs[k].name + "': expected a finite armature >= 0");
      if (a > 0.0 && (jd.type == JointType::Free || jd.type == JointType::Planar)) {
        fail(d, "DOF '" + jd.dofs[k].name + "': armature on a " + typeName(jd.type) + " joint (no motor drives it)");
      }
      m.armature[m.joints[i].idxV + k] = a;
    }
  }
  m.hasArmature = (m.armature.array() > 0.0).any();
  m.planar = isPlanar(m);
  return m;
}

}  // namespace stuntman::fs
