// Small queries on the plain-data model: DOF counts per joint type, names, look-ups.
#include "stuntman/model_description.hpp"

namespace stuntman {

int jointDofCount(JointType type) {
  switch (type) {
    case JointType::Fixed: return 0;
    case JointType::Revolute:
    case JointType::Prismatic: return 1;
    case JointType::Rot2: return 2;
    case JointType::Rot3:
    case JointType::Ball:
    case JointType::Planar: return 3;
    case JointType::Free: return 6;
  }
  return 0;
}

int jointPositionCount(JointType type) {
  switch (type) {
    case JointType::Ball: return 4;  // unit quaternion
    case JointType::Free: return 7;  // translation + unit quaternion
    default: return jointDofCount(type);
  }
}

int jointAxisCount(JointType type) {
  switch (type) {
    case JointType::Revolute:
    case JointType::Prismatic: return 1;
    case JointType::Rot2: return 2;
    case JointType::Rot3: return 3;
    default: return 0;
  }
}

const char* jointTypeName(JointType type) {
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

std::optional<JointType> jointTypeFromName(std::string_view name) {
  for (JointType t : {JointType::Fixed, JointType::Revolute, JointType::Prismatic, JointType::Rot2,
                      JointType::Rot3, JointType::Ball, JointType::Planar, JointType::Free}) {
    if (name == jointTypeName(t)) return t;
  }
  return std::nullopt;
}

const char* shapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::Sphere: return "sphere";
    case ShapeType::Capsule: return "capsule";
    case ShapeType::Box: return "box";
    case ShapeType::Mesh: return "mesh";
  }
  return "?";
}

std::optional<ShapeType> shapeTypeFromName(std::string_view name) {
  for (ShapeType t : {ShapeType::Sphere, ShapeType::Capsule, ShapeType::Box, ShapeType::Mesh}) {
    if (name == shapeTypeName(t)) return t;
  }
  return std::nullopt;
}

int ModelDescription::dofCount() const {
  int n = 0;
  for (const JointDescription& j : joints) n += jointDofCount(j.type);
  return n;
}

int ModelDescription::positionCount() const {
  int n = 0;
  for (const JointDescription& j : joints) n += jointPositionCount(j.type);
  return n;
}

double ModelDescription::totalMass() const {
  double m = 0.0;
  for (const BodyDescription& b : bodies) m += b.mass;
  return m;
}

int ModelDescription::bodyIndex(const std::string& bodyName) const {
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == bodyName) return static_cast<int>(i);
  }
  return -1;
}

int ModelDescription::jointIndex(const std::string& jointName) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == jointName) return static_cast<int>(i);
  }
  return -1;
}

const GroupDescription* ModelDescription::group(const std::string& groupName) const {
  for (const GroupDescription& g : groups) {
    if (g.name == groupName) return &g;
  }
  return nullptr;
}

int ModelDescription::dofOffset(int joint) const {
  int n = 0;
  for (int i = 0; i < joint && i < static_cast<int>(joints.size()); ++i) n += jointDofCount(joints[i].type);
  return n;
}

}  // namespace stuntman
