// Model files: the YAML format, validation, URDF import/export, the standing pose and a summary.
//
// The YAML format is specified in docs/model_format.md. Parsing happens in two passes:
//   1. read the file into a ModelDescription (bodies and joints in file order), remembering the
//      line and column of every node by its key path ("bodies[3].inertia");
//   2. validate with those locations, then sort so that bodies[i] is moved by joints[i] and
//      parents come before children.
// validateModel() runs the same checks on an already built model, without line numbers.
//
// URDF (ROS URDF XML, http://wiki.ros.org/urdf/XML) has only one-DOF joints, so a rot2/rot3/ball
// joint J becomes a chain  parent --J--> J__dof1 --J__dof1--> J__dof2 --J__dof2--> child  of
// revolute joints through massless links; parseUrdf() folds such chains back into one joint.
//
// The standing pose uses forward kinematics of the joint placements only (all joint coordinates
// zero): X_world_body = X_world_parent * Translation(parentPosition) * parentRotation.
#include "stuntman/model_io.hpp"

#include "stuntman/error.hpp"

#include <Eigen/Eigenvalues>
#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace stuntman {

namespace {

// Limits at or beyond this magnitude mean "unbounded" (the DofDescription default is 1e9).
constexpr double kUnbounded = 1e9;
// Mass and inertia of the massless links of an exported rot2/rot3/ball chain.
constexpr double kChainLinkMass = 1e-6;
constexpr double kChainLinkInertia = 1e-9;
constexpr const char* kChainSuffix = "__dof";

// ---------------------------------------------------------------------------------------------
// Small text helpers

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(6) << x;
  return s.str();
}

std::string vecStr(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

// Levenshtein distance, for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The closest candidate within a small edit distance, or "".
std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int bestDistance = std::max(2, static_cast<int>(word.size()) / 3) + 1;
  for (const std::string& c : candidates) {
    int d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string c = closest(word, candidates);
  return c.empty() ? std::string() : " (did you mean '" + c + "'?)";
}

// Where a key path sits in the source; falls back to the nearest recorded ancestor.
using Locator = std::function<Location(const std::string& keyPath)>;

Location nearest(const std::map<std::string, Location>& marks, const std::string& file, const std::string& keyPath) {
  std::string p = keyPath;
  while (!p.empty()) {
    auto it = marks.find(p);
    if (it != marks.end()) {
      Location l = it->second;
      l.keyPath = keyPath;
      return l;
    }
    size_t cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p.resize(cut);
  }
  return Location{file, 0, 0, keyPath};
}

// ---------------------------------------------------------------------------------------------
// YAML reading with locations

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  const std::map<std::string, Location>& marks() const { return marks_; }

  // The node's place in the file; the first place recorded for a key path wins, so that a list or
  // map value is reported at its key's line rather than at its first item.
  Location at(const YAML::Node& n, const std::string& path) {
    if (auto it = marks_.find(path); it != marks_.end()) return it->second;
    YAML::Mark m = n.Mark();
    Location l{file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, path};
    if (!marks_.count(path)) marks_[path] = l;
    return l;
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& message) {
    throw ModelError(at(n, path), message);
  }

  // A map whose keys are all in `allowed`; an unknown key is an error with a suggestion.
  void expectMap(const YAML::Node& n, const std::string& path, const std::vector<std::string>& allowed) {
    at(n, path);
    if (!n.IsMap()) fail(n, path, "expected a map with keys " + joinNames(allowed) + ", found " + kind(n));
    for (auto it = n.begin(); it != n.end(); ++it) {
      std::string key = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        Location l = at(it->first, path.empty() ? key : path + "." + key);
        throw ModelError(l, "unknown key '" + key + "'" + didYouMean(key, allowed) + "; expected one of " +
                                joinNames(allowed));
      }
      at(it->second.IsScalar() ? it->second : it->first, path.empty() ? key : path + "." + key);
    }
  }

  void expectSequence(const YAML::Node& n, const std::string& path) {
    at(n, path);
    if (!n.IsSequence()) fail(n, path, "expected a list, found " + kind(n));
  }

  const YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& path) {
    YAML::Node v = map[key];
    if (!v) fail(map, path, "missing required key '" + key + "'");
    return v;
  }

  double number(const YAML::Node& n, const std::string& path) {
    at(n, path);
    if (!n.IsScalar()) fail(n, path, "expected a number, found " + kind(n));
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, path, "expected a number, found '" + n.Scalar() + "'");
    }
  }

  double number(const YAML::Node& map, const std::string& key, const std::string& path, double fallback) {
    YAML::Node v = map[key];
    return v ? number(v, path.empty() ? key : path + "." + key) : fallback;
  }

  std::string string(const YAML::Node& n, const std::string& path) {
    at(n, path);
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, path, "expected a non-empty string, found " + kind(n));
    return n.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& path, size_t count) {
    expectSequence(n, path);
    if (n.size() != count)
      fail(n, path, "expected a list of " + std::to_string(count) + " numbers, found " + std::to_string(n.size()));
    std::vector<double> v;
    for (size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], path + "[" + std::to_string(i) + "]"));
    return v;
  }

  Vec3 vec3(const YAML::Node& n, const std::string& path) {
    std::vector<double> v = numbers(n, path, 3);
    return Vec3(v[0], v[1], v[2]);
  }

  Vec3 unitVec3(const YAML::Node& n, const std::string& path) {
    Vec3 v = vec3(n, path);
    if (v.norm() < 1e-12) fail(n, path, "expected a non-zero axis, found " + vecStr(v));
    return v.normalized();
  }

  // [w, x, y, z] | {axis: [x, y, z], angle: rad} | {rpy: [roll, pitch, yaw]} (URDF convention).
  Quat rotation(const YAML::Node& n, const std::string& path) {
    if (n.IsSequence()) {
      std::vector<double> q = numbers(n, path, 4);
      Quat r(q[0], q[1], q[2], q[3]);
      if (r.norm() < 1e-12) fail(n, path, "expected a unit quaternion [w, x, y, z], found a zero quaternion");
      return r.normalized();
    }
    expectMap(n, path, {"axis", "angle", "rpy"});
    if (n["rpy"]) {
      if (n["axis"] || n["angle"]) fail(n, path, "expected either rpy or axis + angle, found both");
      Vec3 rpy = vec3(n["rpy"], path + ".rpy");
      return Quat(Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()));
    }
    Vec3 axis = unitVec3(required(n, "axis", path), path + ".axis");
    double angle = number(required(n, "angle", path), path + ".angle");
    return Quat(Eigen::AngleAxisd(angle, axis));
  }

  // [Ixx, Iyy, Izz] | [[3x3]] | {diagonal: [Ixx, Iyy, Izz], products: [Ixy, Ixz, Iyz]}.
  Mat3 inertia(const YAML::Node& n, const std::string& path) {
    Mat3 I = Mat3::Zero();
    if (n.IsSequence() && n.size() == 3 && n[0].IsSequence()) {
      for (int r = 0; r < 3; ++r) {
        Vec3 row = vec3(n[r], path + "[" + std::to_string(r) + "]");
        I.row(r) = row.transpose();
      }
      return I;
    }
    if (n.IsSequence()) {
      I.diagonal() = vec3(n, path);
      return I;
    }
    expectMap(n, path, {"diagonal", "products"});
    I.diagonal() = vec3(required(n, "diagonal", path), path + ".diagonal");
    if (n["products"]) {
      Vec3 p = vec3(n["products"], path + ".products");
      I(0, 1) = I(1, 0) = p.x();
      I(0, 2) = I(2, 0) = p.y();
      I(1, 2) = I(2, 1) = p.z();
    }
    return I;
  }

  static std::string kind(const YAML::Node& n) {
    if (!n || n.IsNull()) return "nothing";
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    return "a map";
  }

 private:
  std::string file_;
  std::map<std::string, Location> marks_;
};

ShapeDescription readShape(YamlReader& in, const YAML::Node& n, const std::string& path) {
  in.expectMap(n, path, {"type", "position", "rotation", "radius", "length", "size", "mesh"});
  ShapeDescription s;
  std::string typeName = in.string(in.required(n, "type", path), path + ".type");
  std::optional<ShapeType> type = shapeTypeFromName(typeName);
  if (!type)
    in.fail(n["type"], path + ".type",
            "unknown shape type '" + typeName + "'" + didYouMean(typeName, {"sphere", "capsule", "box", "mesh"}) +
                "; expected sphere, capsule, box or mesh");
  s.type = *type;
  if (n["position"]) s.position = in.vec3(n["position"], path + ".position");
  if (n["rotation"]) s.rotation = in.rotation(n["rotation"], path + ".rotation");
  // Each type takes exactly its own size keys.
  auto require = [&](const char* key) { return in.required(n, key, path); };
  auto refuse = [&](const char* key) {
    if (n[key]) in.fail(n[key], path + "." + key, std::string("a ") + typeName + " has no '" + key + "'");
  };
  switch (s.type) {
    case ShapeType::Sphere:
      s.radius = in.number(require("radius"), path + ".radius");
      refuse("length");
      refuse("size");
      refuse("mesh");
      break;
    case ShapeType::Capsule:
      s.radius = in.number(require("radius"), path + ".radius");
      s.length = in.number(require("length"), path + ".length");
      refuse("size");
      refuse("mesh");
      break;
    case ShapeType::Box:
      s.size = in.vec3(require("size"), path + ".size");
      refuse("radius");
      refuse("length");
      refuse("mesh");
      break;
    case ShapeType::Mesh:
      s.mesh = in.string(require("mesh"), path + ".mesh");
      refuse("radius");
      refuse("length");
      refuse("size");
      break;
  }
  return s;
}

BodyDescription readBody(YamlReader& in, const YAML::Node& n, const std::string& path) {
  in.expectMap(n, path, {"name", "mass", "com", "inertia", "collision", "visual", "contact_points"});
  BodyDescription b;
  b.name = in.string(in.required(n, "name", path), path + ".name");
  b.mass = in.number(in.required(n, "mass", path), path + ".mass");
  if (n["com"]) b.com = in.vec3(n["com"], path + ".com");
  b.inertia = in.inertia(in.required(n, "inertia", path), path + ".inertia");
  for (const char* list : {"collision", "visual"}) {
    YAML::Node shapes = n[list];
    if (!shapes) continue;
    std::string p = path + "." + list;
    in.expectSequence(shapes, p);
    auto& out = std::string(list) == "collision" ? b.collision : b.visual;
    for (size_t k = 0; k < shapes.size(); ++k) out.push_back(readShape(in, shapes[k], p + "[" + std::to_string(k) + "]"));
  }
  if (YAML::Node points = n["contact_points"]) {
    std::string p = path + ".contact_points";
    in.at(points, p);
    if (!points.IsMap()) in.fail(points, p, "expected a map of point name to [x, y, z], found " + YamlReader::kind(points));
    for (auto it = points.begin(); it != points.end(); ++it) {
      std::string local = it->first.Scalar();
      ContactPointDescription c;
      c.name = b.name + "." + local;
      c.position = in.vec3(it->second, p + "." + local);
      b.contactPoints.push_back(c);
    }
  }
  return b;
}

// Default DOF names: the joint's name for one DOF, else "<joint>.<suffix>".
std::vector<std::string> defaultDofNames(const std::string& joint, JointType type) {
  switch (type) {
    case JointType::Revolute:
    case JointType::Prismatic: return {joint};
    case JointType::Planar: return {joint + ".x", joint + ".y", joint + ".rz"};
    case JointType::Free:
      return {joint + ".tx", joint + ".ty", joint + ".tz", joint + ".rx", joint + ".ry", joint + ".rz"};
    default: {
      std::vector<std::string> names;
      for (int k = 0; k < jointDofCount(type); ++k) names.push_back(joint + "." + std::to_string(k));
      return names;
    }
  }
}

JointDescription readJoint(YamlReader& in, const YAML::Node& n, const std::string& path) {
  in.expectMap(n, path, {"name", "type", "parent", "child", "position", "rotation", "axis", "axes", "kp", "kd",
                         "torque_limit", "armature", "dofs"});
  JointDescription j;
  j.name = in.string(in.required(n, "name", path), path + ".name");
  std::string typeName = in.string(in.required(n, "type", path), path + ".type");
  std::optional<JointType> type = jointTypeFromName(typeName);
  std::vector<std::string> typeNames{"fixed", "revolute", "prismatic", "rot2", "rot3", "ball", "planar", "free"};
  if (!type)
    in.fail(n["type"], path + ".type",
            "unknown joint type '" + typeName + "'" + didYouMean(typeName, typeNames) + "; expected one of " +
                joinNames(typeNames));
  j.type = *type;
  if (YAML::Node parent = n["parent"]; parent && !parent.IsNull()) j.parent = in.string(parent, path + ".parent");
  j.child = in.string(in.required(n, "child", path), path + ".child");
  if (n["position"]) j.parentPosition = in.vec3(n["position"], path + ".position");
  if (n["rotation"]) j.parentRotation = in.rotation(n["rotation"], path + ".rotation");

  // Axes: exactly jointAxisCount(type) of them; `axis` is shorthand for a one-axis joint.
  int axisCount = jointAxisCount(j.type);
  if (n["axis"] && n["axes"]) in.fail(n["axis"], path + ".axis", "expected either 'axis' or 'axes', found both");
  if (n["axis"]) {
    if (axisCount != 1)
      in.fail(n["axis"], path + ".axis",
              "a " + typeName + " joint takes " + std::to_string(axisCount) + " axes, found 'axis' (one axis)");
    j.axes[0] = in.unitVec3(n["axis"], path + ".axis");
  } else if (YAML::Node axes = n["axes"]) {
    in.expectSequence(axes, path + ".axes");
    if (static_cast<int>(axes.size()) != axisCount)
      in.fail(axes, path + ".axes",
              "a " + typeName + " joint takes " + std::to_string(axisCount) + " axes, found " +
                  std::to_string(axes.size()));
    for (int k = 0; k < axisCount; ++k) j.axes[k] = in.unitVec3(axes[k], path + ".axes[" + std::to_string(k) + "]");
  } else if (axisCount > 0) {
    in.fail(n, path, "a " + typeName + " joint needs " + std::to_string(axisCount) + (axisCount == 1 ? " axis ('axis')" : " axes ('axes')"));
  }

  // DOFs: joint-level kp/kd/torque_limit/armature are defaults for every DOF.
  DofDescription defaults;
  defaults.kp = in.number(n, "kp", path, 0.0);
  defaults.kd = in.number(n, "kd", path, 0.0);
  defaults.torqueLimit = in.number(n, "torque_limit", path, kUnbounded);
  defaults.armature = in.number(n, "armature", path, 0.0);
  int dofCount = jointDofCount(j.type);
  std::vector<std::string> names = defaultDofNames(j.name, j.type);
  if (YAML::Node dofs = n["dofs"]) {
    std::string p = path + ".dofs";
    in.expectSequence(dofs, p);
    if (static_cast<int>(dofs.size()) != dofCount)
      in.fail(dofs, p,
              "a " + typeName + " joint has " + std::to_string(dofCount) + " DOFs: expected " +
                  std::to_string(dofCount) + " entries in 'dofs', found " + std::to_string(dofs.size()));
    for (int k = 0; k < dofCount; ++k) {
      std::string dp = p + "[" + std::to_string(k) + "]";
      const YAML::Node d = dofs[k];
      in.expectMap(d, dp, {"name", "lower", "upper", "rest", "kp", "kd", "torque_limit", "armature"});
      DofDescription dof = defaults;
      dof.name = d["name"] ? in.string(d["name"], dp + ".name") : names[k];
      dof.lower = in.number(d, "lower", dp, dof.lower);
      dof.upper = in.number(d, "upper", dp, dof.upper);
      dof.rest = in.number(d, "rest", dp, dof.rest);
      dof.kp = in.number(d, "kp", dp, dof.kp);
      dof.kd = in.number(d, "kd", dp, dof.kd);
      dof.torqueLimit = in.number(d, "torque_limit", dp, dof.torqueLimit);
      dof.armature = in.number(d, "armature", dp, dof.armature);
      j.dofs.push_back(dof);
    }
  } else {
    for (int k = 0; k < dofCount; ++k) {
      DofDescription dof = defaults;
      dof.name = names[k];
      j.dofs.push_back(dof);
    }
  }
  return j;
}

// groups: {name: [body, ...]} or {name: {bodies: [...], points: [...]}}.
GroupDescription readGroup(YamlReader& in, const std::string& name, const YAML::Node& n, const std::string& path) {
  GroupDescription g;
  g.name = name;
  // (Never assign to a YAML::Node that aliases another: that overwrites the other's content.)
  const YAML::Node bodies = n.IsMap() ? n["bodies"] : n;
  if (n.IsMap()) {
    in.expectMap(n, path, {"bodies", "points"});
    in.required(n, "bodies", path);
    if (YAML::Node points = n["points"]) {
      in.expectSequence(points, path + ".points");
      for (size_t k = 0; k < points.size(); ++k)
        g.points.push_back(in.string(points[k], path + ".points[" + std::to_string(k) + "]"));
    }
  }
  in.expectSequence(bodies, path);
  for (size_t k = 0; k < bodies.size(); ++k) {
    // Both forms record the body under "<group>.bodies[k]", which is what the validator asks for.
    std::string bp = path + ".bodies[" + std::to_string(k) + "]";
    in.at(bodies[k], bp);
    g.bodies.push_back(in.string(bodies[k], bp));
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// Validation

std::string idx(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

void checkFinite(const Locator& where, const std::string& path, std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) throw ModelError(where(path), "expected finite numbers, found " + num(v));
}

void checkInertia(const Locator& where, const std::string& path, const std::string& body, const Mat3& I) {
  double scale = I.cwiseAbs().maxCoeff();
  if (!I.allFinite()) throw ModelError(where(path), "inertia of body '" + body + "' has a non-finite entry");
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale + 1e-15) {
    throw ModelError(where(path), "inertia of body '" + body + "' is not symmetric: expected I(r,c) = I(c,r), found "
                                      "I(0,1) = " + num(I(0, 1)) + " vs I(1,0) = " + num(I(1, 0)) + ", I(0,2) = " +
                                      num(I(0, 2)) + " vs I(2,0) = " + num(I(2, 0)) + ", I(1,2) = " + num(I(1, 2)) +
                                      " vs I(2,1) = " + num(I(2, 1)));
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  Vec3 p = eig.eigenvalues();  // ascending
  if (p[0] <= 0.0) {
    throw ModelError(where(path), "inertia of body '" + body +
                                      "' is not positive-definite: expected all principal moments > 0, found " +
                                      vecStr(p));
  }
  if (p[0] + p[1] < p[2] * (1.0 - 1e-9)) {
    throw ModelError(where(path), "inertia of body '" + body + "' breaks the triangle inequality: expected the two "
                                      "smaller principal moments to sum to at least the largest, found " +
                                      num(p[0]) + " + " + num(p[1]) + " < " + num(p[2]));
  }
}

void checkShape(const Locator& where, const std::string& path, const ShapeDescription& s) {
  checkFinite(where, path, {s.position.x(), s.position.y(), s.position.z(), s.radius, s.length});
  switch (s.type) {
    case ShapeType::Sphere:
    case ShapeType::Capsule:
      if (s.radius <= 0.0) throw ModelError(where(path + ".radius"), "expected radius > 0, found " + num(s.radius));
      if (s.length < 0.0) throw ModelError(where(path + ".length"), "expected length >= 0, found " + num(s.length));
      break;
    case ShapeType::Box:
      if (s.size.minCoeff() <= 0.0) throw ModelError(where(path + ".size"), "expected all box sizes > 0, found " + vecStr(s.size));
      break;
    case ShapeType::Mesh:
      if (s.mesh.empty()) throw ModelError(where(path + ".mesh"), "expected a mesh file name, found nothing");
      break;
  }
}

void checkUnique(const Locator& where, std::map<std::string, std::string>& seen, const std::string& what,
                 const std::string& name, const std::string& path) {
  auto [it, fresh] = seen.emplace(name, path);
  if (!fresh) {
    Location first = where(it->second);
    throw ModelError(where(path), "duplicate " + what + " name '" + name + "': expected unique names, found it also at " +
                                      (first.line > 0 ? "line " + std::to_string(first.line) : it->second));
  }
}

// Parent-first order of the tree: pairs (joint index, body index). Throws on a bad topology.
std::vector<std::pair<int, int>> treeOrder(const ModelDescription& m, const Locator& where) {
  const int nb = static_cast<int>(m.bodies.size());
  const int nj = static_cast<int>(m.joints.size());
  std::map<std::string, int> bodyOf;
  for (int b = 0; b < nb; ++b) bodyOf[m.bodies[b].name] = b;

  // Each joint names an existing child (and parent); each body is moved by exactly one joint.
  std::vector<int> jointOfBody(nb, -1);
  std::vector<std::string> bodyNames;
  for (const auto& b : m.bodies) bodyNames.push_back(b.name);
  std::vector<int> roots;
  for (int j = 0; j < nj; ++j) {
    const JointDescription& J = m.joints[j];
    auto c = bodyOf.find(J.child);
    if (c == bodyOf.end())
      throw ModelError(where(idx("joints", j) + ".child"),
                       "joint '" + J.name + "' moves body '" + J.child + "', which does not exist" + didYouMean(J.child, bodyNames));
    if (!J.parent.empty() && !bodyOf.count(J.parent))
      throw ModelError(where(idx("joints", j) + ".parent"), "joint '" + J.name + "' has parent body '" + J.parent +
                                                                "', which does not exist" + didYouMean(J.parent, bodyNames));
    if (J.parent == J.child)
      throw ModelError(where(idx("joints", j) + ".parent"), "joint '" + J.name + "' connects body '" + J.child + "' to itself");
    if (jointOfBody[c->second] >= 0)
      throw ModelError(where(idx("joints", j) + ".child"),
                       "body '" + J.child + "' is moved by two joints, '" + m.joints[jointOfBody[c->second]].name +
                           "' and '" + J.name + "': expected exactly one joint per body");
    jointOfBody[c->second] = j;
    if (J.parent.empty()) roots.push_back(j);
  }
  for (int b = 0; b < nb; ++b)
    if (jointOfBody[b] < 0)
      throw ModelError(where(idx("bodies", b)), "body '" + m.bodies[b].name +
                                                    "' is moved by no joint: expected every body to be the child of exactly one joint");
  if (roots.empty())
    throw ModelError(where("joints"), "no root joint: expected exactly one joint without a parent");
  if (roots.size() > 1)
    throw ModelError(where(idx("joints", roots[1])), "two root joints, '" + m.joints[roots[0]].name + "' and '" +
                                                         m.joints[roots[1]].name + "': expected exactly one joint without a parent");

  // Emit joints whose parent is already placed, in file order, until none is left.
  std::vector<std::pair<int, int>> order;
  std::vector<bool> placed(nb, false), done(nj, false);
  for (bool progress = true; progress;) {
    progress = false;
    for (int j = 0; j < nj; ++j) {
      if (done[j]) continue;
      const JointDescription& J = m.joints[j];
      if (J.parent.empty() || placed[bodyOf[J.parent]]) {
        int b = bodyOf[J.child];
        order.emplace_back(j, b);
        placed[b] = done[j] = true;
        progress = true;
      }
    }
  }
  // Whatever is left hangs on a cycle: follow parents from it until a body repeats.
  for (int b = 0; b < nb; ++b) {
    if (placed[b]) continue;
    std::vector<int> chain;
    int at = b;
    while (std::find(chain.begin(), chain.end(), at) == chain.end()) {
      chain.push_back(at);
      at = bodyOf[m.joints[jointOfBody[at]].parent];
    }
    std::string loop;
    auto start = std::find(chain.begin(), chain.end(), at);
    for (auto it = start; it != chain.end(); ++it) loop += m.bodies[*it].name + " -> ";
    loop += m.bodies[at].name;
    throw ModelError(where(idx("joints", jointOfBody[at]) + ".parent"),
                     "joints form a cycle (" + loop + "): expected a tree hanging from the root joint '" +
                         m.joints[roots[0]].name + "'");
  }
  return order;
}

void validateWith(const ModelDescription& m, const Locator& where, bool requireOrder) {
  // Bodies: names, mass, inertia, shapes, contact points.
  std::map<std::string, std::string> bodyNames, jointNames, dofNames, pointNames, groupNames;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const BodyDescription& b = m.bodies[i];
    std::string p = idx("bodies", i);
    if (b.name.empty()) throw ModelError(where(p + ".name"), "expected a body name, found an empty one");
    checkUnique(where, bodyNames, "body", b.name, p + ".name");
    if (!(b.mass > 0.0) || !std::isfinite(b.mass))
      throw ModelError(where(p + ".mass"), "mass of body '" + b.name + "' must be positive: expected mass > 0 kg, found " + num(b.mass));
    checkFinite(where, p + ".com", {b.com.x(), b.com.y(), b.com.z()});
    checkInertia(where, p + ".inertia", b.name, b.inertia);
    for (size_t k = 0; k < b.collision.size(); ++k) checkShape(where, p + ".collision[" + std::to_string(k) + "]", b.collision[k]);
    for (size_t k = 0; k < b.visual.size(); ++k) checkShape(where, p + ".visual[" + std::to_string(k) + "]", b.visual[k]);
    for (const ContactPointDescription& c : b.contactPoints) {
      std::string local = c.name.rfind(b.name + ".", 0) == 0 ? c.name.substr(b.name.size() + 1) : c.name;
      std::string cp = p + ".contact_points." + local;
      checkUnique(where, pointNames, "contact point", c.name, cp);
      checkFinite(where, cp, {c.position.x(), c.position.y(), c.position.z()});
    }
  }

  // Joints: names, DOF and axis counts, limits, gains.
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const JointDescription& j = m.joints[i];
    std::string p = idx("joints", i);
    if (j.name.empty()) throw ModelError(where(p + ".name"), "expected a joint name, found an empty one");
    checkUnique(where, jointNames, "joint", j.name, p + ".name");
    int n = jointDofCount(j.type);
    if (static_cast<int>(j.dofs.size()) != n)
      throw ModelError(where(p + ".dofs"), "joint '" + j.name + "' of type " + jointTypeName(j.type) + " has " +
                                               std::to_string(n) + " DOFs: expected " + std::to_string(n) +
                                               " DOF entries, found " + std::to_string(j.dofs.size()));
    for (int k = 0; k < jointAxisCount(j.type); ++k) {
      if (std::abs(j.axes[k].norm() - 1.0) > 1e-6)
        throw ModelError(where(p + ".axes[" + std::to_string(k) + "]"),
                         "joint '" + j.name + "': expected a unit axis, found " + vecStr(j.axes[k]));
    }
    if (jointAxisCount(j.type) >= 2) {
      for (int k = 1; k < jointAxisCount(j.type); ++k)
        if (j.axes[k - 1].cross(j.axes[k]).norm() < 1e-6)
          throw ModelError(where(p + ".axes[" + std::to_string(k) + "]"),
                           "joint '" + j.name + "': consecutive axes must not be parallel, found " +
                               vecStr(j.axes[k - 1]) + " and " + vecStr(j.axes[k]));
    }
    if (std::abs(j.parentRotation.norm() - 1.0) > 1e-6)
      throw ModelError(where(p + ".rotation"), "joint '" + j.name + "': expected a unit quaternion");
    checkFinite(where, p + ".position", {j.parentPosition.x(), j.parentPosition.y(), j.parentPosition.z()});
    for (size_t k = 0; k < j.dofs.size(); ++k) {
      const DofDescription& d = j.dofs[k];
      std::string dp = p + ".dofs[" + std::to_string(k) + "]";
      if (d.name.empty()) throw ModelError(where(dp + ".name"), "expected a DOF name, found an empty one");
      checkUnique(where, dofNames, "DOF", d.name, dp + ".name");
      if (std::isnan(d.lower) || std::isnan(d.upper) || !(d.lower < d.upper))
        throw ModelError(where(dp + ".upper"), "DOF '" + d.name + "': expected lower < upper, found lower = " +
                                                   num(d.lower) + ", upper = " + num(d.upper));
      if (!(d.rest >= d.lower && d.rest <= d.upper))
        throw ModelError(where(dp + ".rest"), "DOF '" + d.name + "': expected rest within [" + num(d.lower) + ", " +
                                                  num(d.upper) + "], found " + num(d.rest));
      if (!(d.kp >= 0.0) || !(d.kd >= 0.0))
        throw ModelError(where(dp + (d.kp >= 0.0 ? ".kd" : ".kp")), "DOF '" + d.name + "': expected kp, kd >= 0, found kp = " +
                                                                        num(d.kp) + ", kd = " + num(d.kd));
      if (!(d.torqueLimit >= 0.0))
        throw ModelError(where(dp + ".torque_limit"), "DOF '" + d.name + "': expected torque_limit >= 0, found " + num(d.torqueLimit));
      if (!(d.armature >= 0.0) || !std::isfinite(d.armature))
        throw ModelError(where(dp + ".armature"), "DOF '" + d.name + "': expected a finite armature >= 0, found " + num(d.armature));
      if (d.armature > 0.0 && (j.type == JointType::Free || j.type == JointType::Planar))
        throw ModelError(where(dp + ".armature"), "DOF '" + d.name + "': armature is a motor's reflected inertia, for the DOFs of an actuated joint, not of a " +
                                                      std::string(jointTypeName(j.type)) + " joint");
    }
  }

  // Topology: one root, a tree, and (for a built model) parents first with bodies[i] <- joints[i].
  std::vector<std::pair<int, int>> order = treeOrder(m, where);
  if (requireOrder) {
    for (size_t i = 0; i < order.size(); ++i) {
      if (m.joints[i].child != m.bodies[i].name)
        throw ModelError(where(idx("joints", i) + ".child"),
                         "joint '" + m.joints[i].name + "' moves '" + m.joints[i].child + "': expected it to move bodies[" +
                             std::to_string(i) + "] = '" + m.bodies[i].name + "' (call sortModel to order a model)");
      int parent = m.joints[i].parent.empty() ? -1 : m.bodyIndex(m.joints[i].parent);
      if (parent >= static_cast<int>(i))
        throw ModelError(where(idx("joints", i) + ".parent"),
                         "joint '" + m.joints[i].name + "' comes before its parent body '" + m.joints[i].parent +
                             "': expected parents first (call sortModel to order a model)");
    }
  }

  // Groups name existing bodies, and points of those bodies.
  std::vector<std::string> allBodies;
  for (const auto& b : m.bodies) allBodies.push_back(b.name);
  for (const GroupDescription& g : m.groups) {
    std::string p = "groups." + g.name;
    checkUnique(where, groupNames, "group", g.name, p);
    for (size_t k = 0; k < g.bodies.size(); ++k) {
      if (m.bodyIndex(g.bodies[k]) < 0)
        throw ModelError(where(p + ".bodies[" + std::to_string(k) + "]"),
                         "group '" + g.name + "' names body '" + g.bodies[k] + "', which does not exist" +
                             didYouMean(g.bodies[k], allBodies));
    }
    for (size_t k = 0; k < g.points.size(); ++k) {
      std::vector<std::string> candidates;
      bool found = false;
      for (const std::string& bn : g.bodies)
        for (const auto& c : m.bodies[m.bodyIndex(bn)].contactPoints) {
          candidates.push_back(c.name);
          found = found || c.name == g.points[k];
        }
      if (!found)
        throw ModelError(where(p + ".points[" + std::to_string(k) + "]"),
                         "group '" + g.name + "' names contact point '" + g.points[k] +
                             "', which is not a contact point of the group's bodies" + didYouMean(g.points[k], candidates));
    }
  }
  if (!std::isfinite(m.standingRootHeight) || m.standingRootHeight < 0.0)
    throw ModelError(where("standing_root_height"), "expected standing_root_height >= 0 m, found " + num(m.standingRootHeight));
}

void sortWith(ModelDescription& m, const Locator& where) {
  std::vector<std::pair<int, int>> order = treeOrder(m, where);
  std::vector<BodyDescription> bodies;
  std::vector<JointDescription> joints;
  for (auto [j, b] : order) {
    joints.push_back(std::move(m.joints[j]));
    bodies.push_back(std::move(m.bodies[b]));
  }
  m.bodies = std::move(bodies);
  m.joints = std::move(joints);
}

Locator plainLocator(const std::string& file) {
  return [file](const std::string& path) { return Location{file, 0, 0, path}; };
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ModelError(Location{path, 0, 0, ""}, "cannot open model file: expected a readable file, found none");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// URDF writing

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Full precision so that export then import reproduces every number.
std::string exact(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

std::string exact3(const Vec3& v) { return exact(v.x()) + " " + exact(v.y()) + " " + exact(v.z()); }

// URDF rpy: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Vec3 quatToRpy(const Quat& q) {
  Mat3 R = q.normalized().toRotationMatrix();
  double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(2, 0)) < 1.0 - 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put everything in yaw
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return Vec3(roll, pitch, yaw);
}

Quat rpyToQuat(const Vec3& rpy) {
  return Quat(Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
              Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()));
}

std::string origin(const Vec3& p, const Quat& q) {
  return "<origin xyz=\"" + exact3(p) + "\" rpy=\"" + exact3(quatToRpy(q)) + "\"/>";
}

// A URDF cylinder runs along its z; our capsule along its local y.
const Quat kCylinderFromCapsule(Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()));

void writeShape(std::ostringstream& x, const char* element, const ShapeDescription& s) {
  Quat r = s.rotation;
  std::string geometry;
  std::string name;
  switch (s.type) {
    case ShapeType::Sphere: geometry = "<sphere radius=\"" + exact(s.radius) + "\"/>"; break;
    case ShapeType::Box: geometry = "<box size=\"" + exact3(s.size) + "\"/>"; break;
    case ShapeType::Mesh: geometry = "<mesh filename=\"" + xmlEscape(s.mesh) + "\"/>"; break;
    case ShapeType::Capsule:
      name = " name=\"capsule\"";
      r = s.rotation * kCylinderFromCapsule;
      geometry = "<cylinder radius=\"" + exact(s.radius) + "\" length=\"" + exact(s.length) + "\"/>";
      break;
  }
  x << "    <" << element << name << ">" << origin(s.position, r) << "<geometry>" << geometry << "</geometry></"
    << element << ">\n";
}

void writeInertial(std::ostringstream& x, double mass, const Vec3& com, const Mat3& I) {
  x << "    <inertial>" << origin(com, Quat::Identity()) << "<mass value=\"" << exact(mass) << "\"/>"
    << "<inertia ixx=\"" << exact(I(0, 0)) << "\" ixy=\"" << exact(I(0, 1)) << "\" ixz=\"" << exact(I(0, 2))
    << "\" iyy=\"" << exact(I(1, 1)) << "\" iyz=\"" << exact(I(1, 2)) << "\" izz=\"" << exact(I(2, 2))
    << "\"/></inertial>\n";
}

void writeDof(std::ostringstream& x, const DofDescription& d, bool withLimits) {
  x << "    <stuntman_dof name=\"" << xmlEscape(d.name) << "\" kp=\"" << exact(d.kp) << "\" kd=\"" << exact(d.kd)
    << "\" rest=\"" << exact(d.rest) << "\"";
  if (d.armature != 0.0) x << " armature=\"" << exact(d.armature) << "\"";
  if (withLimits)
    x << " lower=\"" << exact(d.lower) << "\" upper=\"" << exact(d.upper) << "\" effort=\"" << exact(d.torqueLimit) << "\"";
  x << "/>\n";
}

// One URDF joint: placement, one axis, one DOF.
void writeUrdfJoint(std::ostringstream& x, const std::string& name, const std::string& type, const std::string& parent,
                    const std::string& child, const Vec3& pos, const Quat& rot, const Vec3* axis,
                    const DofDescription* dof, const std::string& extra) {
  x << "  <joint name=\"" << xmlEscape(name) << "\" type=\"" << type << "\">\n    " << origin(pos, rot)
    << "<parent link=\"" << xmlEscape(parent) << "\"/><child link=\"" << xmlEscape(child) << "\"/>";
  if (axis) x << "<axis xyz=\"" << exact3(*axis) << "\"/>";
  if (dof && type != "continuous" && type != "planar" && type != "floating")
    x << "<limit lower=\"" << exact(dof->lower) << "\" upper=\"" << exact(dof->upper) << "\" effort=\""
      << exact(dof->torqueLimit) << "\" velocity=\"" << exact(kUnbounded) << "\"/>";
  x << "\n";
  if (!extra.empty()) x << extra;
  if (dof) writeDof(x, *dof, type == "continuous");
  x << "  </joint>\n";
}

bool unbounded(const DofDescription& d) { return d.lower <= -kUnbounded && d.upper >= kUnbounded; }

// ---------------------------------------------------------------------------------------------
// URDF reading

class UrdfReader {
 public:
  explicit UrdfReader(std::string file) : file_(std::move(file)) {}

  Location at(const tinyxml2::XMLElement* e, const std::string& path) const {
    return Location{file_, e ? e->GetLineNum() : 0, 0, path};
  }
  [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& path, const std::string& message) const {
    throw ModelError(at(e, path), message);
  }

  std::string attr(const tinyxml2::XMLElement* e, const char* name, const std::string& path) const {
    const char* v = e->Attribute(name);
    if (!v) fail(e, path, std::string("<") + e->Name() + "> is missing the attribute '" + name + "'");
    return v;
  }
  double number(const tinyxml2::XMLElement* e, const char* name, const std::string& path, std::optional<double> fallback = {}) const {
    const char* v = e->Attribute(name);
    if (!v) {
      if (fallback) return *fallback;
      fail(e, path, std::string("<") + e->Name() + "> is missing the attribute '" + name + "'");
    }
    char* end = nullptr;
    double d = std::strtod(v, &end);
    if (end == v || *end != '\0') fail(e, path, std::string("attribute '") + name + "': expected a number, found '" + v + "'");
    return d;
  }
  Vec3 vec3(const tinyxml2::XMLElement* e, const char* name, const std::string& path, const Vec3& fallback) const {
    const char* v = e ? e->Attribute(name) : nullptr;
    if (!v) return fallback;
    std::istringstream s(v);
    Vec3 r;
    if (!(s >> r.x() >> r.y() >> r.z()))
      fail(e, path, std::string("attribute '") + name + "': expected three numbers, found '" + v + "'");
    return r;
  }
  void originOf(const tinyxml2::XMLElement* parent, const std::string& path, Vec3& pos, Quat& rot) const {
    const tinyxml2::XMLElement* o = parent->FirstChildElement("origin");
    pos = vec3(o, "xyz", path, Vec3::Zero());
    rot = rpyToQuat(vec3(o, "rpy", path, Vec3::Zero()));
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

std::optional<ShapeDescription> readUrdfShape(const UrdfReader& in, const tinyxml2::XMLElement* e, const std::string& path) {
  ShapeDescription s;
  in.originOf(e, path, s.position, s.rotation);
  const tinyxml2::XMLElement* g = e->FirstChildElement("geometry");
  if (!g || !g->FirstChildElement()) in.fail(e, path, "expected a <geometry> with a shape");
  const tinyxml2::XMLElement* shape = g->FirstChildElement();
  std::string kind = shape->Name();
  if (kind == "sphere") {
    s.type = ShapeType::Sphere;
    s.radius = in.number(shape, "radius", path);
  } else if (kind == "box") {
    s.type = ShapeType::Box;
    s.size = in.vec3(shape, "size", path, Vec3::Zero());
  } else if (kind == "mesh") {
    s.type = ShapeType::Mesh;
    s.mesh = in.attr(shape, "filename", path);
  } else if (kind == "cylinder" || kind == "capsule") {
    // Our capsules are exported as cylinders named "capsule"; other cylinders become capsules too.
    s.type = ShapeType::Capsule;
    s.radius = in.number(shape, "radius", path);
    s.length = in.number(shape, "length", path);
    s.rotation = s.rotation * kCylinderFromCapsule.conjugate();
  } else {
    in.fail(shape, path, "unknown URDF geometry <" + kind + ">: expected sphere, box, cylinder, capsule or mesh");
  }
  return s;
}

DofDescription readUrdfDof(const UrdfReader& in, const tinyxml2::XMLElement* joint, const tinyxml2::XMLElement* ext,
                           const std::string& defaultName, const std::string& path) {
  DofDescription d;
  d.name = defaultName;
  if (const tinyxml2::XMLElement* lim = joint ? joint->FirstChildElement("limit") : nullptr) {
    d.lower = in.number(lim, "lower", path + ".limit", 0.0);
    d.upper = in.number(lim, "upper", path + ".limit", 0.0);
    d.torqueLimit = in.number(lim, "effort", path + ".limit", kUnbounded);
  }
  if (ext) {
    if (const char* n = ext->Attribute("name")) d.name = n;
    d.kp = in.number(ext, "kp", path, 0.0);
    d.kd = in.number(ext, "kd", path, 0.0);
    d.rest = in.number(ext, "rest", path, 0.0);
    d.armature = in.number(ext, "armature", path, 0.0);
    d.lower = in.number(ext, "lower", path, d.lower);
    d.upper = in.number(ext, "upper", path, d.upper);
    d.torqueLimit = in.number(ext, "effort", path, d.torqueLimit);
  }
  return d;
}

bool isChainLink(const std::string& name) { return name.find(kChainSuffix) != std::string::npos; }

}  // namespace

// =============================================================================================
// Public API

ModelDescription parseModelYaml(const std::string& text, const std::string& fileName) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ModelError(Location{fileName, e.mark.line + 1, e.mark.column + 1, ""}, "YAML syntax error: " + e.msg);
  }
  YamlReader in(fileName);
  in.expectMap(root, "", {"name", "description", "standing_root_height", "bodies", "joints", "groups"});

  ModelDescription m;
  m.sourceFile = fileName;
  m.name = in.string(in.required(root, "name", ""), "name");
  m.standingRootHeight = in.number(root, "standing_root_height", "", 0.0);
  YAML::Node bodies = in.required(root, "bodies", "");
  in.expectSequence(bodies, "bodies");
  for (size_t i = 0; i < bodies.size(); ++i) m.bodies.push_back(readBody(in, bodies[i], idx("bodies", i)));
  YAML::Node joints = in.required(root, "joints", "");
  in.expectSequence(joints, "joints");
  for (size_t i = 0; i < joints.size(); ++i) m.joints.push_back(readJoint(in, joints[i], idx("joints", i)));
  if (YAML::Node groups = root["groups"]) {
    in.at(groups, "groups");
    if (!groups.IsMap()) in.fail(groups, "groups", "expected a map of group name to body list, found " + YamlReader::kind(groups));
    for (auto it = groups.begin(); it != groups.end(); ++it) {
      std::string name = it->first.Scalar();
      in.at(it->first, "groups." + name);
      m.groups.push_back(readGroup(in, name, it->second, "groups." + name));
    }
  }

  // Validate in file order (so key paths match the file), then sort parents first.
  const std::map<std::string, Location> marks = in.marks();
  Locator where = [&marks, &fileName](const std::string& path) { return nearest(marks, fileName, path); };
  validateWith(m, where, false);
  sortWith(m, where);
  return m;
}

void validateModel(const ModelDescription& model) { validateWith(model, plainLocator(model.sourceFile), true); }

void sortModel(ModelDescription& model) { sortWith(model, plainLocator(model.sourceFile)); }

ModelDescription loadModelFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return parseModelYaml(readFile(path), path);
  if (ext == ".urdf") return parseUrdf(readFile(path), path);
  throw ModelError(Location{path, 0, 0, ""}, "unknown model file type '" + ext + "': expected .yaml, .yml or .urdf");
}

std::string modelToUrdf(const ModelDescription& m) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<!-- Exported by Stuntman from " << xmlEscape(m.sourceFile.empty() ? m.name : m.sourceFile) << ".\n"
    << "     rot2/rot3/ball joints are chains of revolute joints through massless links '<joint>__dofN';\n"
    << "     <stuntman_*> elements carry gains, rest angles, contact points and groups. -->\n"
    << "<robot name=\"" << xmlEscape(m.name) << "\">\n"
    << "  <stuntman_model standing_root_height=\"" << exact(m.standingRootHeight) << "\"/>\n";
  bool worldLink = false;
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const JointDescription& j = m.joints[i];
    const BodyDescription& b = m.bodies[i];
    // The body's link.
    x << "  <link name=\"" << xmlEscape(b.name) << "\">\n";
    writeInertial(x, b.mass, b.com, b.inertia);
    for (const auto& s : b.visual) writeShape(x, "visual", s);
    for (const auto& s : b.collision) writeShape(x, "collision", s);
    for (const auto& c : b.contactPoints)
      x << "    <stuntman_contact name=\"" << xmlEscape(c.name) << "\" xyz=\"" << exact3(c.position) << "\"/>\n";
    x << "  </link>\n";

    // A free root is URDF's floating base: no joint, placement and DOFs in <stuntman_root>.
    if (j.parent.empty() && j.type == JointType::Free) {
      x << "  <stuntman_root name=\"" << xmlEscape(j.name) << "\" type=\"free\" child=\"" << xmlEscape(j.child) << "\">\n    "
        << origin(j.parentPosition, j.parentRotation) << "\n";
      for (const auto& d : j.dofs) writeDof(x, d, true);
      x << "  </stuntman_root>\n";
      continue;
    }
    std::string parent = j.parent;
    if (parent.empty()) {
      parent = "world";
      if (!worldLink) x << "  <link name=\"world\"/>\n";
      worldLink = true;
    }
    switch (j.type) {
      case JointType::Fixed:
        writeUrdfJoint(x, j.name, "fixed", parent, j.child, j.parentPosition, j.parentRotation, nullptr, nullptr, "");
        break;
      case JointType::Revolute:
      case JointType::Prismatic: {
        std::string type = j.type == JointType::Prismatic ? "prismatic" : unbounded(j.dofs[0]) ? "continuous" : "revolute";
        writeUrdfJoint(x, j.name, type, parent, j.child, j.parentPosition, j.parentRotation, &j.axes[0], &j.dofs[0], "");
        break;
      }
      case JointType::Planar: {
        Vec3 normal = Vec3::UnitZ();
        std::string extra;
        for (int k = 1; k < 3; ++k) {
          std::ostringstream d;
          writeDof(d, j.dofs[k], true);
          extra += d.str();
        }
        // URDF's planar joint moves in the plane normal to its axis; our planar moves in joint x-y.
        std::ostringstream first;
        writeDof(first, j.dofs[0], true);
        x << "  <joint name=\"" << xmlEscape(j.name) << "\" type=\"planar\">\n    " << origin(j.parentPosition, j.parentRotation)
          << "<parent link=\"" << xmlEscape(parent) << "\"/><child link=\"" << xmlEscape(j.child) << "\"/><axis xyz=\""
          << exact3(normal) << "\"/>\n"
          << first.str() << extra << "  </joint>\n";
        break;
      }
      case JointType::Free:
        // A free joint below the root (a detached prop riding on a body): URDF "floating".
        writeUrdfJoint(x, j.name, "floating", parent, j.child, j.parentPosition, j.parentRotation, nullptr, nullptr, "");
        break;
      case JointType::Rot2:
      case JointType::Rot3:
      case JointType::Ball: {
        // parent --J--> J__dof1 --J__dof1--> ... --> child, one revolute joint per DOF.
        static const std::array<Vec3, 3> ballAxes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
        const std::array<Vec3, 3>& axes = j.type == JointType::Ball ? ballAxes : j.axes;
        int n = jointDofCount(j.type);
        std::string from = parent;
        for (int k = 0; k < n; ++k) {
          std::string jointName = k == 0 ? j.name : j.name + kChainSuffix + std::to_string(k);
          std::string to = k + 1 < n ? j.name + kChainSuffix + std::to_string(k + 1) : j.child;
          if (k + 1 < n) {
            x << "  <link name=\"" << xmlEscape(to) << "\">\n";
            writeInertial(x, kChainLinkMass, Vec3::Zero(), Mat3::Identity() * kChainLinkInertia);
            x << "  </link>\n";
          }
          std::string extra = k == 0 ? "    <stuntman_joint type=\"" + std::string(jointTypeName(j.type)) + "\"/>\n" : "";
          const DofDescription& d = j.dofs[k];
          std::string type = unbounded(d) ? "continuous" : "revolute";
          Vec3 pos = k == 0 ? j.parentPosition : Vec3::Zero();
          Quat rot = k == 0 ? j.parentRotation : Quat::Identity();
          writeUrdfJoint(x, jointName, type, from, to, pos, rot, &axes[k], &d, extra);
          from = to;
        }
        break;
      }
    }
  }
  for (const GroupDescription& g : m.groups) {
    std::string bodies, points;
    for (const auto& b : g.bodies) bodies += (bodies.empty() ? "" : " ") + b;
    for (const auto& p : g.points) points += (points.empty() ? "" : " ") + p;
    x << "  <stuntman_group name=\"" << xmlEscape(g.name) << "\" bodies=\"" << xmlEscape(bodies) << "\"";
    if (!points.empty()) x << " points=\"" << xmlEscape(points) << "\"";
    x << "/>\n";
  }
  x << "</robot>\n";
  return x.str();
}

void writeUrdf(const ModelDescription& model, const std::string& path) {
  // Mesh files are relative to the model file; keep them pointing at the same files.
  ModelDescription copy = model;
  namespace fs = std::filesystem;
  if (!model.sourceFile.empty()) {
    fs::path from = fs::absolute(fs::path(model.sourceFile)).parent_path();
    fs::path to = fs::absolute(fs::path(path)).parent_path();
    for (auto& b : copy.bodies)
      for (auto* shapes : {&b.visual, &b.collision})
        for (auto& s : *shapes)
          if (s.type == ShapeType::Mesh && fs::path(s.mesh).is_relative())
            s.mesh = fs::relative((from / s.mesh).lexically_normal(), to).generic_string();
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) throw ModelError(Location{path, 0, 0, ""}, "cannot write URDF file: expected a writable path");
  f << modelToUrdf(copy);
  if (!f) throw ModelError(Location{path, 0, 0, ""}, "cannot write URDF file: the write failed");
}

ModelDescription parseUrdf(const std::string& text, const std::string& fileName) {
  using tinyxml2::XMLElement;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw ModelError(Location{fileName, doc.ErrorLineNum(), 0, ""}, std::string("XML syntax error: ") + doc.ErrorStr());
  UrdfReader in(fileName);
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ModelError(Location{fileName, 1, 0, ""}, "expected a <robot> element at the top, found none");

  ModelDescription m;
  m.sourceFile = fileName;
  m.name = robot->Attribute("name") ? robot->Attribute("name") : "robot";
  if (const XMLElement* e = robot->FirstChildElement("stuntman_model"))
    m.standingRootHeight = in.number(e, "standing_root_height", "stuntman_model", 0.0);

  // Links, except the world and the massless links of folded chains.
  std::map<std::string, const XMLElement*> links;
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    std::string name = in.attr(l, "name", "link");
    std::string path = "link " + name;
    links[name] = l;
    if (name == "world" || isChainLink(name)) continue;
    BodyDescription b;
    b.name = name;
    if (const XMLElement* inertial = l->FirstChildElement("inertial")) {
      Vec3 com;
      Quat rot;
      in.originOf(inertial, path + ".inertial", com, rot);
      b.com = com;
      const XMLElement* mass = inertial->FirstChildElement("mass");
      if (!mass) in.fail(inertial, path + ".inertial", "expected a <mass> in <inertial>");
      b.mass = in.number(mass, "value", path + ".mass");
      if (const XMLElement* I = inertial->FirstChildElement("inertia")) {
        Mat3 J;
        J << in.number(I, "ixx", path), in.number(I, "ixy", path, 0.0), in.number(I, "ixz", path, 0.0),
            in.number(I, "ixy", path, 0.0), in.number(I, "iyy", path), in.number(I, "iyz", path, 0.0),
            in.number(I, "ixz", path, 0.0), in.number(I, "iyz", path, 0.0), in.number(I, "izz", path);
        Mat3 R = rot.toRotationMatrix();
        b.inertia = R * J * R.transpose();
      }
    }
    for (const XMLElement* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      b.visual.push_back(*readUrdfShape(in, v, path + ".visual"));
    for (const XMLElement* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"))
      b.collision.push_back(*readUrdfShape(in, c, path + ".collision"));
    for (const XMLElement* c = l->FirstChildElement("stuntman_contact"); c; c = c->NextSiblingElement("stuntman_contact"))
      b.contactPoints.push_back({in.attr(c, "name", path), in.vec3(c, "xyz", path, Vec3::Zero())});
    m.bodies.push_back(std::move(b));
  }

  // Joints by parent link, to walk the massless chains.
  std::map<std::string, const XMLElement*> jointByChild;
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    std::string path = "joint " + in.attr(j, "name", "joint");
    const XMLElement* p = j->FirstChildElement("parent");
    const XMLElement* c = j->FirstChildElement("child");
    if (!p || !c) in.fail(j, path, "expected <parent link=...> and <child link=...>");
    std::string child = in.attr(c, "link", path + ".child");
    if (!links.count(child)) in.fail(c, path + ".child", "child link '" + child + "' does not exist");
    if (!links.count(in.attr(p, "link", path + ".parent")))
      in.fail(p, path + ".parent", "parent link '" + in.attr(p, "link", path) + "' does not exist");
    jointByChild[child] = j;
  }

  auto axisOf = [&](const XMLElement* j, const std::string& path) {
    Vec3 a = in.vec3(j->FirstChildElement("axis"), "xyz", path + ".axis", Vec3::UnitX());
    if (a.norm() < 1e-12) in.fail(j, path + ".axis", "expected a non-zero axis");
    return Vec3(a.normalized());
  };

  // One model joint per body: walk up from the body through chain links to a real parent.
  for (const BodyDescription& b : m.bodies) {
    auto it = jointByChild.find(b.name);
    JointDescription J;
    J.child = b.name;
    if (it == jointByChild.end()) {
      // The floating base: a free root, placed and named by <stuntman_root> if present.
      J.type = JointType::Free;
      J.name = "root";
      const XMLElement* ext = nullptr;
      for (const XMLElement* r = robot->FirstChildElement("stuntman_root"); r; r = r->NextSiblingElement("stuntman_root"))
        if (r->Attribute("child") && b.name == r->Attribute("child")) ext = r;
      std::vector<std::string> names = defaultDofNames(J.name, J.type);
      if (ext) {
        J.name = in.attr(ext, "name", "stuntman_root");
        names = defaultDofNames(J.name, J.type);
        in.originOf(ext, "stuntman_root", J.parentPosition, J.parentRotation);
      }
      const XMLElement* d = ext ? ext->FirstChildElement("stuntman_dof") : nullptr;
      for (int k = 0; k < 6; ++k) {
        J.dofs.push_back(readUrdfDof(in, nullptr, d, names[k], "stuntman_root"));
        if (d) d = d->NextSiblingElement("stuntman_dof");
      }
      m.joints.push_back(std::move(J));
      continue;
    }
    // The chain, from the body upwards: [last URDF joint, ..., first URDF joint].
    std::vector<const XMLElement*> chain{it->second};
    while (true) {
      std::string parent = chain.back()->FirstChildElement("parent")->Attribute("link");
      if (!isChainLink(parent)) break;
      auto up = jointByChild.find(parent);
      if (up == jointByChild.end()) in.fail(links[parent], "link " + parent, "massless chain link '" + parent + "' has no parent joint");
      chain.push_back(up->second);
    }
    std::reverse(chain.begin(), chain.end());
    const XMLElement* first = chain.front();
    std::string path = "joint " + std::string(first->Attribute("name"));
    J.name = first->Attribute("name");
    J.parent = first->FirstChildElement("parent")->Attribute("link");
    if (J.parent == "world") J.parent.clear();
    in.originOf(first, path, J.parentPosition, J.parentRotation);
    std::string type = in.attr(first, "type", path);
    if (chain.size() > 1) {
      const XMLElement* mark = first->FirstChildElement("stuntman_joint");
      std::string folded = mark && mark->Attribute("type") ? mark->Attribute("type") : chain.size() == 2 ? "rot2" : "rot3";
      std::optional<JointType> t = jointTypeFromName(folded);
      if (!t || jointDofCount(*t) != static_cast<int>(chain.size()) || jointAxisCount(*t) == 1)
        in.fail(first, path, "a chain of " + std::to_string(chain.size()) + " revolute joints cannot fold into a '" + folded + "' joint");
      J.type = *t;
      for (size_t k = 0; k < chain.size(); ++k) {
        std::string kp = "joint " + std::string(chain[k]->Attribute("name"));
        std::string t2 = in.attr(chain[k], "type", kp);
        if (t2 != "revolute" && t2 != "continuous")
          in.fail(chain[k], kp, "expected a revolute joint in the chain of '" + J.name + "', found '" + t2 + "'");
        if (J.type != JointType::Ball) J.axes[k] = axisOf(chain[k], kp);
        J.dofs.push_back(readUrdfDof(in, chain[k], chain[k]->FirstChildElement("stuntman_dof"),
                                     J.name + "." + std::to_string(k), kp));
      }
    } else if (type == "revolute" || type == "continuous" || type == "prismatic") {
      J.type = type == "prismatic" ? JointType::Prismatic : JointType::Revolute;
      J.axes[0] = axisOf(first, path);
      DofDescription d = readUrdfDof(in, first, first->FirstChildElement("stuntman_dof"), J.name, path);
      if (type == "continuous" && !first->FirstChildElement("stuntman_dof")) d.lower = -kUnbounded, d.upper = kUnbounded;
      J.dofs.push_back(d);
    } else if (type == "fixed") {
      J.type = JointType::Fixed;
    } else if (type == "floating" || type == "planar") {
      J.type = type == "floating" ? JointType::Free : JointType::Planar;
      if (J.type == JointType::Planar) {
        Vec3 normal = in.vec3(first->FirstChildElement("axis"), "xyz", path + ".axis", Vec3::UnitZ());
        if (normal.normalized().cross(Vec3::UnitZ()).norm() > 1e-9)
          in.fail(first, path + ".axis", "a planar joint must have axis 0 0 1 (motion in the joint's x-y plane), found " + vecStr(normal));
      }
      std::vector<std::string> names = defaultDofNames(J.name, J.type);
      const XMLElement* d = first->FirstChildElement("stuntman_dof");
      for (int k = 0; k < jointDofCount(J.type); ++k) {
        J.dofs.push_back(readUrdfDof(in, nullptr, d, names[k], path));
        if (d) d = d->NextSiblingElement("stuntman_dof");
      }
    } else {
      in.fail(first, path, "unknown URDF joint type '" + type + "': expected revolute, continuous, prismatic, fixed, floating or planar");
    }
    m.joints.push_back(std::move(J));
  }

  for (const XMLElement* g = robot->FirstChildElement("stuntman_group"); g; g = g->NextSiblingElement("stuntman_group")) {
    GroupDescription group;
    group.name = in.attr(g, "name", "stuntman_group");
    std::istringstream bodies(g->Attribute("bodies") ? g->Attribute("bodies") : "");
    for (std::string s; bodies >> s;) group.bodies.push_back(s);
    std::istringstream points(g->Attribute("points") ? g->Attribute("points") : "");
    for (std::string s; points >> s;) group.points.push_back(s);
    m.groups.push_back(std::move(group));
  }

  // Joints were created body by body, so each joint moves the body at its index already.
  Locator where = plainLocator(fileName);
  validateWith(m, where, false);
  sortWith(m, where);
  return m;
}

StandingPose computeStandingPose(const ModelDescription& m) {
  StandingPose pose;
  pose.X_world_body.resize(m.bodies.size(), Eigen::Isometry3d::Identity());
  double mass = 0.0;
  pose.lowestContactHeight = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const JointDescription& j = m.joints[i];
    // X_world_body = X_world_parent * joint placement (joint at zero motion).
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    int parent = j.parent.empty() ? -1 : m.bodyIndex(j.parent);
    if (parent >= 0) X = pose.X_world_body[parent];
    X.translate(j.parentPosition);
    X.rotate(j.parentRotation);
    // The root's own coordinates: translation (0, standingRootHeight, 0), identity rotation.
    if (parent < 0 && (j.type == JointType::Free || j.type == JointType::Planar)) X.translate(Vec3(0, m.standingRootHeight, 0));
    pose.X_world_body[i] = X;
    const BodyDescription& b = m.bodies[i];
    pose.com += b.mass * (X * b.com);
    mass += b.mass;
    for (const auto& c : b.contactPoints) {
      double y = (X * c.position).y();
      if (std::isnan(pose.lowestContactHeight) || y < pose.lowestContactHeight) pose.lowestContactHeight = y;
    }
  }
  if (mass > 0.0) pose.com /= mass;
  return pose;
}

std::string describeModel(const ModelDescription& m) {
  std::ostringstream s;
  s << std::fixed;
  // Three decimals, no "-0.000", "inf" for unbounded limits.
  auto limit = [](double v) {
    if (v <= -kUnbounded) return std::string("-inf");
    if (v >= kUnbounded) return std::string("inf");
    std::ostringstream t;
    t << std::fixed << std::setprecision(3) << (std::abs(v) < 5e-4 ? 0.0 : v);
    return t.str();
  };
  auto vec = [&](const Vec3& v) { return "[" + limit(v.x()) + ", " + limit(v.y()) + ", " + limit(v.z()) + "]"; };
  StandingPose pose = computeStandingPose(m);
  s << "model " << m.name;
  if (!m.sourceFile.empty()) s << " (" << m.sourceFile << ")";
  s << "\n  " << m.dofCount() << " DOFs, " << m.positionCount() << " position coordinates, " << m.bodies.size()
    << " bodies, " << m.joints.size() << " joints\n"
    << std::setprecision(3) << "  total mass " << m.totalMass() << " kg\n"
    << "  standing pose (all joints 0, root at (0, " << m.standingRootHeight << ", 0)): COM height "
    << pose.com.y() << " m, COM " << vec(pose.com) << ", lowest contact point y = "
    << (std::isnan(pose.lowestContactHeight) ? std::string("n/a") : limit(pose.lowestContactHeight)) << " m\n";
  s << "bodies:\n";
  for (const BodyDescription& b : m.bodies) {
    s << "  " << std::left << std::setw(12) << b.name << std::right << std::setw(8) << std::setprecision(3) << b.mass
      << " kg  com " << vecStr(b.com) << "  inertia diag " << vecStr(b.inertia.diagonal()) << "  "
      << b.contactPoints.size() << " contact points\n";
  }
  s << "joints:\n";
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const JointDescription& j = m.joints[i];
    s << "  " << std::left << std::setw(12) << j.name << std::setw(10) << jointTypeName(j.type)
      << (j.parent.empty() ? std::string("world") : j.parent) << " -> " << j.child << std::right << "  at "
      << vecStr(j.parentPosition);
    for (int k = 0; k < jointAxisCount(j.type); ++k) s << (k ? " " : "  axes ") << vecStr(j.axes[k]);
    s << "\n";
    for (const DofDescription& d : j.dofs) {
      s << "      " << std::left << std::setw(16) << d.name << std::right << " [" << limit(d.lower) << ", "
        << limit(d.upper) << "]  rest " << std::setprecision(3) << d.rest << "  kp " << std::setprecision(0) << d.kp
        << "  kd " << std::setprecision(d.kd < 10 ? 3 : 0) << d.kd << "  torque limit " << limit(d.torqueLimit) << " N*m";
      if (d.armature > 0.0) s << "  armature " << std::setprecision(3) << d.armature << " kg*m^2";
      s << "\n";
    }
  }
  if (!m.groups.empty()) {
    s << "groups:\n";
    for (const GroupDescription& g : m.groups) {
      s << "  " << g.name << ":";
      for (const auto& b : g.bodies) s << " " << b;
      if (!g.points.empty()) {
        s << "  (points";
        for (const auto& p : g.points) s << " " << p;
        s << ")";
      }
      s << "\n";
    }
  }
  return s.str();
}

}  // namespace stuntman
