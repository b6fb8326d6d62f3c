// Reads a biped's geometry and channels from its model (body_model.hpp).
#include "stuntman/biped/body_model.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman::biped {

JointChannels resolveJoint(const ModelDescription& m, const ControlOutput& out, const std::string& name, bool required,
                           const char* who) {
  JointChannels j;
  const int index = m.jointIndex(name);
  if (index < 0) {
    if (required) throw Error(std::string(who) + ": the model '" + m.name + "' has no joint '" + name + "'");
    return j;
  }
  j.joint = index;
  for (const DofDescription& d : m.joints[static_cast<size_t>(index)].dofs) {
    if (j.count == 3) break;
    const int ch = out.find(d.name);
    if (ch < 0) throw Error(std::string(who) + ": the DOF '" + d.name + "' of joint '" + name + "' is not actuated");
    Channel& c = j.dof[static_cast<size_t>(j.count++)];
    c.ch = ch;
    c.q = out[static_cast<size_t>(ch)].q;
    c.v = out[static_cast<size_t>(ch)].v;
    c.lower = d.lower;
    c.upper = d.upper;
    c.rest = d.rest;
  }
  return j;
}

namespace {

// The body a joint moves (bodies[i] is moved by joints[i]).
int childOf(const JointChannels& j) {
  return j.joint;
}

void requireType(const ModelDescription& m, const JointChannels& j, std::initializer_list<JointType> types,
                 const char* what) {
  const JointDescription& d = m.joints[static_cast<size_t>(j.joint)];
  for (JointType t : types)
    if (d.type == t) return;
  throw Error("biped: joint '" + d.name + "' is a " + jointTypeName(d.type) + " joint; a " + what + " must be " +
              (types.size() == 1
                   ? jointTypeName(*types.begin())
                   : std::string(jointTypeName(*types.begin())) + " or " + jointTypeName(*(types.begin() + 1))));
}

Sole readSole(const BodyDescription& foot) {
  Sole s;
  if (foot.contactPoints.empty()) throw Error("biped: the foot '" + foot.name + "' has no contact points (its sole)");
  s.heel = s.toe = foot.contactPoints.front().position.x();
  s.left = s.right = foot.contactPoints.front().position.z();
  double lowest = 0.0;
  for (const ContactPointDescription& cp : foot.contactPoints) {
    const Vec3& p = cp.position;
    s.heel = std::min(s.heel, p.x());
    s.toe = std::max(s.toe, p.x());
    s.left = std::min(s.left, p.z());
    s.right = std::max(s.right, p.z());
    lowest = std::min(lowest, p.y());
    s.points.push_back(p);
  }
  s.depth = -lowest;
  return s;
}

}  // namespace

BodyModel BodyModel::fromModel(const ModelDescription& m, const ControlOutput& out) {
  BodyModel b;
  b.planar = !m.joints.empty() && m.joints.front().type == JointType::Planar;
  b.pelvis = std::max(0, m.bodyIndex("pelvis"));
  b.head = m.bodyIndex("head");
  b.mass = m.totalMass();
  for (int s = 0; s < kSides; ++s) {
    const std::string x = sideSuffix(s);
    LegModel& leg = b.leg[static_cast<size_t>(s)];
    leg.hip = resolveJoint(m, out, "hip_" + x, true);
    leg.knee = resolveJoint(m, out, "knee_" + x, true);
    leg.ankle = resolveJoint(m, out, "ankle_" + x, true);
    requireType(m, leg.hip, {JointType::Revolute, JointType::Rot3}, "hip");
    requireType(m, leg.knee, {JointType::Revolute}, "knee");
    requireType(m, leg.ankle, {JointType::Revolute, JointType::Rot2}, "ankle");
    leg.thigh = childOf(leg.hip);
    leg.shank = childOf(leg.knee);
    leg.foot = childOf(leg.ankle);
    const auto& joints = m.joints;
    leg.hipOffset = joints[static_cast<size_t>(leg.hip.joint)].parentPosition;
    leg.thighLength = joints[static_cast<size_t>(leg.knee.joint)].parentPosition.norm();
    leg.shankLength = joints[static_cast<size_t>(leg.ankle.joint)].parentPosition.norm();
    leg.sole = readSole(m.bodies[static_cast<size_t>(leg.foot)]);
    leg.group = s == 0 ? BodyGroup::LeftFoot : BodyGroup::RightFoot;
    b.footMass += m.bodies[static_cast<size_t>(leg.foot)].mass;

    ArmModel& arm = b.arm[static_cast<size_t>(s)];
    arm.shoulder = resolveJoint(m, out, "shoulder_" + x, false);
    arm.elbow = resolveJoint(m, out, "elbow_" + x, false);
    arm.wrist = resolveJoint(m, out, "wrist_" + x, false);
    if (arm.ok()) {
      requireType(m, arm.shoulder, {JointType::Revolute, JointType::Rot3}, "shoulder");
      requireType(m, arm.elbow, {JointType::Revolute}, "elbow");
      const JointDescription& sh = joints[static_cast<size_t>(arm.shoulder.joint)];
      arm.trunk = m.bodyIndex(sh.parent);
      arm.shoulderOffset = sh.parentPosition;
      arm.upperArm = childOf(arm.shoulder);
      arm.forearm = childOf(arm.elbow);
      arm.upperArmLength = joints[static_cast<size_t>(arm.elbow.joint)].parentPosition.norm();
      // The hand: the wrist's child, or the forearm itself (the robot's forearm carries its hand).
      arm.hand = arm.wrist.ok() ? childOf(arm.wrist) : arm.forearm;
      const BodyDescription& hand = m.bodies[static_cast<size_t>(arm.hand)];
      for (const ContactPointDescription& cp : hand.contactPoints)
        arm.handReach = std::max(arm.handReach, cp.position.norm());
      arm.forearmLength =
          arm.wrist.ok() ? joints[static_cast<size_t>(arm.wrist.joint)].parentPosition.norm() : arm.handReach;
      if (!arm.wrist.ok()) arm.handReach = 0.0;
    }
  }
  b.waist = resolveJoint(m, out, "waist", false);
  b.back = resolveJoint(m, out, "back", false);
  b.neck = resolveJoint(m, out, "neck", false);
  return b;
}

}  // namespace stuntman::biped
