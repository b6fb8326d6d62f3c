// The shared sensors of Faloutsos et al. 2001, §3 ("the supervisor controller calculates the
// following common sensor values which are made available to all specialist controllers"), in the
// vocabulary of the controllers' P, E and O of §4.
//
// Notation (the paper's): c, ċ, c̈ the whole-body centre of mass and its derivatives; c^h the
// pelvis ("hip") centre of mass; S the support polygon (convex hull of the feet in contact), S_s
// its front-to-back shrunken subset; v^f, v^u the pelvis facing and up vectors; the posture
// measure (1/n) Σ_i |q_i − q0_i| over a list of joint DOFs.
//
// Per update, in one pass over the bodies and one over the contact records:
//   c   = Σ m_b (p_b + R_b r_b) / M                        r_b: body COM in the body frame
//   ċ   = Σ m_b (v_b + ω_b × R_b r_b) / M
//   c̈   = Σ m_b a_b / M  with the simulator's COM accelerations a_b, else (ċ_k − ċ_{k−1}) / Δt
//   v^f = R_pelvis e_facing, v^u = R_pelvis e_up
// World frame y up; ground coordinates of support_polygon.hpp.
#include "stuntman/sensors.hpp"

#include "stuntman/params.hpp"
#include "stuntman/world.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace stuntman {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGravity = 9.81;  // m/s², the scenes' default (core/src/scene.cpp), for the capture point

Mat3 axisRotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Mat3 quaternionRotation(const double* xyzw) {
  return Eigen::Map<const Quat>(xyzw).normalized().toRotationMatrix();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool isAngular(JointType type) {
  return type == JointType::Revolute || type == JointType::Prismatic || type == JointType::Rot2 ||
         type == JointType::Rot3 || type == JointType::Planar;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Forward kinematics

void poseBodies(const ModelDescription& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                std::vector<BodyState>& out) {
  out.resize(model.bodies.size());
  const bool hasVelocity = v.size() == model.dofCount();
  static const double kZeros[6] = {0, 0, 0, 0, 0, 0};
  int iq = 0, iv = 0;
  for (size_t i = 0; i < model.joints.size() && i < out.size(); ++i) {
    const JointDescription& j = model.joints[i];
    const double* qj = q.data() + iq;
    const double* qd = hasVelocity ? v.data() + iv : kZeros;
    iq += jointPositionCount(j.type);
    iv += jointDofCount(j.type);
    if (iq > q.size()) break;

    // The joint frame (at zero motion) in the world, moving with the parent.
    const int parent = j.parent.empty() ? -1 : model.bodyIndex(j.parent);
    Mat3 R_joint = j.parentRotation.toRotationMatrix();
    Vec3 p_joint = j.parentPosition, omegaParent = Vec3::Zero(), v_joint = Vec3::Zero();
    if (parent >= 0) {
      const BodyState& P = out[parent];
      R_joint = P.R * R_joint;
      p_joint = P.toWorld(j.parentPosition);
      omegaParent = P.omega;
      v_joint = P.pointVelocity(p_joint);
    }

    // The joint's motion in joint-frame coordinates: child axes E, origin offset r, angular
    // velocity w, origin velocity u relative to the joint frame.
    Mat3 E = Mat3::Identity();
    Vec3 r = Vec3::Zero(), w = Vec3::Zero(), u = Vec3::Zero();
    const auto& a = j.axes;
    switch (j.type) {
      case JointType::Fixed:
        break;
      case JointType::Revolute:
        E = axisRotation(a[0], qj[0]);
        w = a[0].normalized() * qd[0];
        break;
      case JointType::Prismatic:
        r = a[0].normalized() * qj[0];
        u = a[0].normalized() * qd[0];
        break;
      case JointType::Rot2: {
        const Mat3 R0 = axisRotation(a[0], qj[0]);
        E = R0 * axisRotation(a[1], qj[1]);
        w = a[0].normalized() * qd[0] + R0 * a[1].normalized() * qd[1];
        break;
      }
      case JointType::Rot3: {
        const Mat3 R0 = axisRotation(a[0], qj[0]);
        const Mat3 R01 = R0 * axisRotation(a[1], qj[1]);
        E = R01 * axisRotation(a[2], qj[2]);
        w = a[0].normalized() * qd[0] + R0 * a[1].normalized() * qd[1] + R01 * a[2].normalized() * qd[2];
        break;
      }
      case JointType::Ball:
        E = quaternionRotation(qj);
        w = E * Vec3(qd[0], qd[1], qd[2]);
        break;
      case JointType::Planar:
        E = axisRotation(Vec3::UnitZ(), qj[2]);
        r = Vec3(qj[0], qj[1], 0.0);
        w = Vec3(0.0, 0.0, qd[2]);
        u = Vec3(qd[0], qd[1], 0.0);
        break;
      case JointType::Free:
        E = quaternionRotation(qj + 3);
        r = Vec3(qj[0], qj[1], qj[2]);
        w = E * Vec3(qd[0], qd[1], qd[2]);
        u = E * Vec3(qd[3], qd[4], qd[5]);
        break;
    }

    BodyState& b = out[i];
    const Vec3 rWorld = R_joint * r;
    b.R = R_joint * E;
    b.p = p_joint + rWorld;
    b.omega = omegaParent + R_joint * w;
    b.v = v_joint + omegaParent.cross(rWorld) + R_joint * u;
  }
}

std::vector<BodyState> poseBodies(const ModelDescription& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  std::vector<BodyState> out;
  poseBodies(model, q, v, out);
  return out;
}

Vec3 centreOfMass(const ModelDescription& model, std::span<const BodyState> bodies) {
  Vec3 c = Vec3::Zero();
  double mass = 0.0;
  for (size_t i = 0; i < bodies.size() && i < model.bodies.size(); ++i) {
    c += model.bodies[i].mass * bodies[i].toWorld(model.bodies[i].com);
    mass += model.bodies[i].mass;
  }
  return mass > 0.0 ? Vec3(c / mass) : c;
}

// ---------------------------------------------------------------------------------------------
// Configuration

const char* bodyGroupName(BodyGroup group) {
  switch (group) {
    case BodyGroup::Feet: return "feet";
    case BodyGroup::LeftFoot: return "left_foot";
    case BodyGroup::RightFoot: return "right_foot";
    case BodyGroup::Hands: return "hands";
    case BodyGroup::Knees: return "knees";
    case BodyGroup::Head: return "head";
    case BodyGroup::Hip: return "hip";
    case BodyGroup::Thighs: return "thighs";
    case BodyGroup::Back: return "back";
  }
  return "?";
}

SensorConfig SensorConfig::fromModel(const ModelDescription& model, const SensorMapping& mapping) {
  SensorConfig c;
  c.modelName = model.name;
  c.bodyCount = static_cast<int>(model.bodies.size());
  c.facingAxis = mapping.facingAxis.normalized();
  c.upAxis = mapping.upAxis.normalized();
  c.polygon = mapping.polygon;
  c.shrinkFactor = mapping.shrinkFactor;
  c.notGround = mapping.notGround;
  c.bodyMask.assign(model.bodies.size(), 0u);
  const std::string context = "sensors of model '" + model.name + "'";
  auto lack = [&](const std::string& what, const std::string& name, std::span<const std::string> candidates) {
    if (mapping.strict)
      throw SensorError(context + ": " + what + " '" + name + "' is not in the model" + didYouMean(name, candidates));
    c.missing.push_back(what + " " + name);
  };
  std::vector<std::string> bodyNames, groupNames;
  for (const BodyDescription& b : model.bodies) bodyNames.push_back(b.name);
  for (const GroupDescription& g : model.groups) groupNames.push_back(g.name);

  // Ground projection: a planar root moves in x–y only.
  const bool planarRoot = !model.joints.empty() && model.joints[0].type == JointType::Planar;
  c.projection = mapping.projection.value_or(planarRoot ? GroundProjection::SagittalLine : GroundProjection::Plane);

  // The pelvis body.
  if (!mapping.pelvisBody.empty()) {
    const int b = model.bodyIndex(mapping.pelvisBody);
    if (b >= 0) c.pelvisBody = b;
    else lack("pelvis body", mapping.pelvisBody, bodyNames);
  }

  // Group membership masks: whole bodies, or the named contact points of a group.
  auto addPoint = [&](int body, const std::string& point, uint32_t bit) {
    for (PointMask& pm : c.pointMasks) {
      if (pm.body == body && pm.name == point) {
        pm.mask |= bit;
        return;
      }
    }
    c.pointMasks.push_back({body, point, bit});
  };
  auto bodyOfPoint = [&](const GroupDescription& g, const std::string& point) {
    for (const std::string& bn : g.bodies) {
      const int b = model.bodyIndex(bn);
      if (b < 0) continue;
      for (const ContactPointDescription& cp : model.bodies[b].contactPoints)
        if (cp.name == point) return b;
    }
    return -1;
  };
  const GroupDescription* feet = model.group(mapping.groups[static_cast<int>(BodyGroup::Feet)]);
  for (int g = 0; g < kBodyGroupCount; ++g) {
    const std::string& name = mapping.groups[g];
    const uint32_t bit = 1u << g;
    if (name.empty()) continue;
    if (const GroupDescription* group = model.group(name)) {
      for (const std::string& bn : group->bodies) {
        const int b = model.bodyIndex(bn);
        if (b >= 0 && group->points.empty()) c.bodyMask[b] |= bit;
      }
      for (const std::string& point : group->points) {
        const int b = bodyOfPoint(*group, point);
        if (b >= 0) addPoint(b, point, bit);
      }
      continue;
    }
    const int b = model.bodyIndex(name);
    if (b < 0) {
      lack(std::string("group ") + bodyGroupName(static_cast<BodyGroup>(g)) + ": group or body", name, groupNames);
      continue;
    }
    // A single body (a foot): keep the feet group's point filter if it has one for this body.
    bool filtered = false;
    if (feet && !feet->points.empty()) {
      for (const std::string& point : feet->points) {
        if (bodyOfPoint(*feet, point) == b) {
          addPoint(b, point, bit);
          filtered = true;
        }
      }
    }
    if (!filtered) c.bodyMask[b] |= bit;
  }

  // Angular coordinates by DOF name and by joint name (a joint's first DOF).
  std::vector<std::string> notAngles;
  int iq = 0;
  for (const JointDescription& j : model.joints) {
    if (isAngular(j.type)) {
      if (!j.dofs.empty()) c.dofs.emplace_back(j.name, iq);
      for (size_t k = 0; k < j.dofs.size(); ++k) c.dofs.emplace_back(j.dofs[k].name, iq + static_cast<int>(k));
    } else if (j.type != JointType::Fixed) {
      notAngles.push_back(j.name);
      for (const DofDescription& d : j.dofs) notAngles.push_back(d.name);
    }
    iq += jointPositionCount(j.type);
  }
  std::vector<std::string> dofNames;
  for (const auto& [n, i] : c.dofs) dofNames.push_back(n);

  // Posture roles.
  for (const auto& [roleName, names] : mapping.roles) {
    std::vector<int> indices;
    for (const std::string& n : names) {
      if (std::optional<int> i = c.dof(n)) {
        indices.push_back(*i);
      } else if (std::find(notAngles.begin(), notAngles.end(), n) != notAngles.end()) {
        throw SensorError(context + ": posture role '" + roleName + "' names '" + n +
                          "', a ball or free joint coordinate, which is not an angle");
      } else {
        lack("posture role " + roleName + ": DOF or joint", n, dofNames);
      }
    }
    c.roles.emplace_back(roleName, std::move(indices));
  }
  return c;
}

const std::vector<int>* SensorConfig::role(std::string_view name) const {
  for (const auto& [n, indices] : roles)
    if (n == name) return &indices;
  return nullptr;
}

std::optional<int> SensorConfig::dof(std::string_view name) const {
  for (const auto& [n, i] : dofs)
    if (n == name) return i;
  return std::nullopt;
}

namespace {

void addPostureTerm(const SensorConfig& c, std::string_view name, double q0, PostureSpec& spec) {
  if (const std::vector<int>* indices = c.role(name)) {
    if (indices->empty())
      throw SensorError("posture: role '" + std::string(name) + "' has no DOFs in model '" + c.modelName + "'");
    for (int i : *indices) spec.terms.push_back({i, q0});
    return;
  }
  if (std::optional<int> i = c.dof(name)) {
    spec.terms.push_back({*i, q0});
    return;
  }
  std::vector<std::string> known;
  for (const auto& [n, indices] : c.roles) known.push_back(n);
  for (const auto& [n, i] : c.dofs) known.push_back(n);
  std::string list;
  for (const auto& [n, indices] : c.roles) list += (list.empty() ? "" : ", ") + n;
  throw SensorError("posture: '" + std::string(name) + "' is neither a posture role nor a DOF or joint of model '" +
                    c.modelName + "'" + didYouMean(std::string(name), known) + " (roles: " + list + ")");
}

}  // namespace

PostureSpec SensorConfig::posture(std::initializer_list<std::pair<std::string_view, double>> terms) const {
  PostureSpec spec;
  for (const auto& [name, q0] : terms) addPostureTerm(*this, name, q0, spec);
  return spec;
}

PostureSpec SensorConfig::parsePosture(std::string_view text) const {
  const std::string_view whole = trim(text);
  const std::string expected = "expected posture(NAME[=Q0], ...), e.g. posture(thigh=-1.5, knee=1.5, waist)";
  if (whole.substr(0, 8) != "posture(" || whole.back() != ')')
    throw SensorError("'" + std::string(text) + "': " + expected);
  std::string_view body = whole.substr(8, whole.size() - 9);
  PostureSpec spec;
  while (true) {
    const size_t comma = body.find(',');
    const std::string_view term = trim(body.substr(0, comma));
    if (term.empty()) throw SensorError("'" + std::string(text) + "': empty term; " + expected);
    const size_t eq = term.find('=');
    double q0 = 0.0;
    if (eq != std::string_view::npos) {
      const std::string number(trim(term.substr(eq + 1)));
      char* end = nullptr;
      q0 = std::strtod(number.c_str(), &end);
      if (number.empty() || *end != '\0' || !std::isfinite(q0))
        throw SensorError("'" + std::string(text) + "': q0 of '" + std::string(trim(term.substr(0, eq))) +
                          "' should be a number in rad, found '" + number + "'");
    }
    addPostureTerm(*this, trim(term.substr(0, eq)), q0, spec);
    if (comma == std::string_view::npos) break;
    body.remove_prefix(comma + 1);
  }
  return spec;
}

// ---------------------------------------------------------------------------------------------
// Lookup by name

double Sensors::posture(const PostureSpec& spec) const {
  if (spec.terms.empty()) return kNaN;
  double sum = 0.0;
  for (const PostureTerm& t : spec.terms) {
    if (t.q < 0 || t.q >= q.size()) return kNaN;
    sum += std::abs(q[t.q] - t.q0);
  }
  return sum / static_cast<double>(spec.terms.size());
}

namespace {

std::vector<SensorInfo> makeCatalogue() {
  std::vector<SensorInfo> c;
  auto num = [&](std::string name, const char* unit, const char* frame, std::string what,
                 std::function<double(const Sensors&)> read) {
    c.push_back({std::move(name), unit, frame, std::move(what), false, std::move(read)});
  };
  auto flag = [&](std::string name, std::string what, std::function<bool(const Sensors&)> read) {
    c.push_back({std::move(name), "flag", "", std::move(what), true,
                 [read = std::move(read)](const Sensors& s) { return read(s) ? 1.0 : 0.0; }});
  };
  using Member = Vec3 Sensors::*;
  auto vec = [&](const std::string& name, const char* unit, const std::string& what, Member m) {
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      num(name + "." + axes[k], unit, "world", what + ", " + axes[k] + " component",
          [m, k](const Sensors& s) { return (s.*m)[k]; });
  };

  num("world.time", "s", "", "world time of the update", [](const Sensors& s) { return s.time; });
  num("controller.time", "s", "", "time since the active controller started",
      [](const Sensors& s) { return s.controllerTime; });

  vec("com", "m", "whole-body centre of mass c", &Sensors::com);
  vec("com.velocity", "m/s", "COM velocity ċ", &Sensors::comVelocity);
  vec("com.acceleration", "m/s^2", "COM acceleration c̈", &Sensors::comAcceleration);
  num("com.speed", "m/s", "world", "|ċ|", [](const Sensors& s) { return s.comSpeed; });
  num("com.horizontal_speed", "m/s", "world", "|ċ_h| = |(ċx, ċz)|",
      [](const Sensors& s) { return s.comHorizontalSpeed; });
  num("com.vertical_velocity", "m/s", "world", "ċ_v = ċy", [](const Sensors& s) { return s.comVelocity.y(); });
  num("com.vertical_acceleration", "m/s^2", "world", "c̈_v = c̈y",
      [](const Sensors& s) { return s.comAcceleration.y(); });
  num("com.sagittal_velocity", "m/s", "heading", "ċ_sag = ċ · heading (positive forward)",
      [](const Sensors& s) { return s.comSagittalVelocity; });
  num("com.lateral_velocity", "m/s", "heading", "ċ_lat = ċ · lateral (positive to the right)",
      [](const Sensors& s) { return s.comLateralVelocity; });
  num("com.support_distance", "m", "ground", "signed distance of projection(c) to S (positive inside; -inf without S)",
      [](const Sensors& s) { return s.comSupportDistance; });
  num("com.shrunk_support_distance", "m", "ground", "signed distance of projection(c) to S_s",
      [](const Sensors& s) { return s.comShrunkDistance; });
  flag("com.in_support", "projection(c) ∈ S", [](const Sensors& s) { return s.comInSupport; });
  flag("com.in_shrunk_support", "projection(c) ∈ S_s", [](const Sensors& s) { return s.comInShrunk; });
  vec("capture", "m", "capture point c + ċ √(h/g), h above the lowest foot contact (at its height)", &Sensors::capturePoint);
  num("capture.support_distance", "m", "ground", "signed distance of the capture point's projection to S",
      [](const Sensors& s) { return s.captureSupportDistance; });
  flag("capture.in_support", "projection(capture point) ∈ S", [](const Sensors& s) { return s.captureInSupport; });

  vec("pelvis", "m", "pelvis centre of mass c^h", &Sensors::pelvisCom);
  vec("pelvis.velocity", "m/s", "pelvis COM velocity", &Sensors::pelvisComVelocity);
  vec("pelvis.acceleration", "m/s^2", "pelvis COM acceleration", &Sensors::pelvisComAcceleration);
  num("pelvis.speed", "m/s", "world", "|ċ^h|", [](const Sensors& s) { return s.pelvisComVelocity.norm(); });
  num("pelvis.support_distance", "m", "ground", "signed distance of projection(c^h) to S",
      [](const Sensors& s) { return s.pelvisSupportDistance; });
  flag("pelvis.in_support", "projection(c^h) ∈ S", [](const Sensors& s) { return s.pelvisInSupport; });

  vec("facing", "1", "pelvis facing vector v^f (unit)", &Sensors::facing);
  vec("up", "1", "pelvis up vector v^u (unit)", &Sensors::up);
  vec("heading", "1", "ground direction the character faces (unit, y = 0)", &Sensors::heading);

  num("support.vertices", "1", "ground", "number of vertices of S (0 none, 1 point, 2 segment)",
      [](const Sensors& s) { return static_cast<double>(s.support.vertices().size()); });
  num("support.area", "m^2", "ground", "area of S (0 for a point or segment)",
      [](const Sensors& s) { return s.support.area(); });
  num("support.length", "m", "ground", "front-to-back extent of S along the heading",
      [](const Sensors& s) { return s.support.extent(Vec2(s.heading.x(), s.heading.z())); });

  // Contacts per group, against the ground and against anything.
  for (int g = 0; g < kBodyGroupCount; ++g) {
    const std::string group = bodyGroupName(static_cast<BodyGroup>(g));
    for (const char* alias : {group.c_str(), g == static_cast<int>(BodyGroup::Hip) ? "pelvis" : nullptr}) {
      if (!alias) continue;
      const std::string a = alias;
      flag("contact." + a, "a point of group " + group + " touches the ground",
           [g](const Sensors& s) { return s.ground[g].active; });
      num("contact." + a + ".force", "N", "world", "|total ground force on group " + group + "|",
          [g](const Sensors& s) { return s.ground[g].force.norm(); });
      num("contact." + a + ".force.y", "N", "world", "vertical ground force on group " + group,
          [g](const Sensors& s) { return s.ground[g].force.y(); });
      num("contact." + a + ".points", "1", "", "number of ground contact records of group " + group,
          [g](const Sensors& s) { return static_cast<double>(s.ground[g].points); });
      flag("touch." + a, "a point of group " + group + " touches anything (ground, chair, other systems)",
           [g](const Sensors& s) { return s.touch[g].active; });
      num("touch." + a + ".force", "N", "world", "|total contact force on group " + group + "|",
          [g](const Sensors& s) { return s.touch[g].force.norm(); });
    }
  }
  flag("contact.both_feet", "both the left and the right foot touch the ground", [](const Sensors& s) {
    return s.contact(BodyGroup::LeftFoot).active && s.contact(BodyGroup::RightFoot).active;
  });
  num("contact.count", "1", "", "contact records of this system", [](const Sensors& s) {
    return static_cast<double>(s.contactCount);
  });

  num("legs.asymmetry", "rad", "joint", "|q_left_thigh − q_right_thigh|",
      [](const Sensors& s) { return s.legAsymmetry; });
  return c;
}

std::string unknownSensor(std::string_view name) {
  const std::vector<std::string> names = sensorNames();
  std::string list;
  for (const std::string& n : names) list += n + ", ";
  list += "posture(NAME[=Q0], ...)";
  const std::string suggestion = didYouMean(std::string(name), names);
  return "unknown sensor '" + std::string(name) + "'" + (suggestion.empty() ? "." : suggestion) +
         " Known sensors: " + list;
}

bool isPosture(std::string_view name) { return trim(name).substr(0, 8) == "posture("; }

}  // namespace

std::span<const SensorInfo> sensorCatalogue() {
  static const std::vector<SensorInfo> catalogue = makeCatalogue();
  return catalogue;
}

std::vector<std::string> sensorNames() {
  std::vector<std::string> names;
  for (const SensorInfo& info : sensorCatalogue()) names.push_back(info.name);
  return names;
}

const SensorInfo* findSensor(std::string_view name) {
  for (const SensorInfo& info : sensorCatalogue())
    if (info.name == name) return &info;
  return nullptr;
}

double Sensors::value(std::string_view name) const {
  if (const SensorInfo* info = findSensor(name)) return info->read(*this);
  if (isPosture(name)) {
    if (!config) throw SensorError("'" + std::string(name) + "': these sensors have no configuration (never updated)");
    return posture(config->parsePosture(name));
  }
  throw SensorError(unknownSensor(name));
}

bool Sensors::flag(std::string_view name) const {
  const SensorInfo* info = findSensor(name);
  if (!info) throw SensorError(unknownSensor(name));
  if (!info->isFlag)
    throw SensorError("sensor '" + std::string(name) + "' is a value (" + info->unit +
                      "), not a flag: compare it, e.g. '" + std::string(name) + " < 0.1'");
  return info->read(*this) != 0.0;
}

std::optional<double> Sensors::tryValue(std::string_view name) const {
  if (const SensorInfo* info = findSensor(name)) return info->read(*this);
  if (isPosture(name) && config) {
    try {
      return posture(config->parsePosture(name));
    } catch (const SensorError&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::optional<bool> Sensors::tryFlag(std::string_view name) const {
  const SensorInfo* info = findSensor(name);
  if (!info || !info->isFlag) return std::nullopt;
  return info->read(*this) != 0.0;
}

// ---------------------------------------------------------------------------------------------
// Updating

SensorState::SensorState(SensorConfig config) : config_(std::make_shared<const SensorConfig>(std::move(config))) {
  sensors_.config = config_;
  feetPoints_.reserve(64);
  sensors_.support.reserve(64);
  sensors_.supportShrunk.reserve(64);
}

void SensorState::update(const World& world, const System& system, double time) {
  update(std::span<const ContactRecord>(world.contacts()), system, time);
}

void SensorState::update(std::span<const ContactRecord> contacts, const System& system, double time) {
  const SensorConfig& c = *config_;
  Sensors& s = sensors_;
  s.time = time;
  s.controllerTime = time - controllerStart_;
  const ModelDescription* model = system.model();
  if (!model || static_cast<int>(model->bodies.size()) != c.bodyCount) return;

  // Body states: the simulator's committed ones, else forward kinematics of q, v.
  std::span<const BodyState> bodies(system.bodies);
  if (system.bodies.size() != model->bodies.size()) {
    poseBodies(*model, system.q, system.v, bodies_);
    bodies = bodies_;
  }
  s.q = system.q;
  s.v = system.v;

  // c, ċ and (when the simulator gives them) c̈ as mass-weighted sums over the bodies.
  const bool haveAccelerations = system.comAccelerations.size() == bodies.size();
  Vec3 com = Vec3::Zero(), comVelocity = Vec3::Zero(), comAcceleration = Vec3::Zero();
  double mass = 0.0;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const BodyDescription& bd = model->bodies[i];
    const BodyState& b = bodies[i];
    const Vec3 r = b.R * bd.com;
    com += bd.mass * (b.p + r);
    comVelocity += bd.mass * (b.v + b.omega.cross(r));
    if (haveAccelerations) comAcceleration += bd.mass * system.comAccelerations[i];
    mass += bd.mass;
  }
  if (mass > 0.0) {
    com /= mass;
    comVelocity /= mass;
    comAcceleration /= mass;
  }
  const BodyState& pelvis = bodies[c.pelvisBody];
  const Vec3 rPelvis = pelvis.R * model->bodies[c.pelvisBody].com;
  s.com = com;
  s.comVelocity = comVelocity;
  s.pelvisCom = pelvis.p + rPelvis;
  s.pelvisComVelocity = pelvis.v + pelvis.omega.cross(rPelvis);
  const double dt = time - previousTime_;
  if (haveAccelerations) {
    s.comAcceleration = comAcceleration;
    s.pelvisComAcceleration = system.comAccelerations[c.pelvisBody];
  } else if (hasPrevious_ && dt > 0.0) {
    s.comAcceleration = (s.comVelocity - previousComVelocity_) / dt;
    s.pelvisComAcceleration = (s.pelvisComVelocity - previousPelvisVelocity_) / dt;
  } else {
    s.comAcceleration.setZero();
    s.pelvisComAcceleration.setZero();
  }
  hasPrevious_ = true;
  previousTime_ = time;
  previousComVelocity_ = s.comVelocity;
  previousPelvisVelocity_ = s.pelvisComVelocity;

  // Orientation v^f, v^u and the ground heading for sagittal / lateral velocities.
  s.facing = pelvis.R * c.facingAxis;
  s.up = pelvis.R * c.upAxis;
  Vec3 heading(s.facing.x(), 0.0, s.facing.z());
  if (heading.norm() < 1e-3) heading = Vec3(s.up.x(), 0.0, s.up.z());
  s.heading = heading.norm() < 1e-3 ? Vec3::UnitX() : Vec3(heading.normalized());
  s.lateral = s.heading.cross(Vec3::UnitY());
  s.comSpeed = s.comVelocity.norm();
  s.comHorizontalSpeed = std::hypot(s.comVelocity.x(), s.comVelocity.z());
  s.comSagittalVelocity = s.comVelocity.dot(s.heading);
  s.comLateralVelocity = s.comVelocity.dot(s.lateral);

  // Contacts per group; the feet's ground contacts make S.
  for (GroupContact& g : s.ground) g = GroupContact{};
  for (GroupContact& g : s.touch) g = GroupContact{};
  s.contactCount = 0;
  feetPoints_.clear();
  double groundHeight = std::numeric_limits<double>::infinity();  // the lowest foot contact, world y
  for (const ContactRecord& rec : contacts) {
    if (rec.system != &system || rec.body < 0 || rec.body >= c.bodyCount) continue;
    ++s.contactCount;
    uint32_t mask = c.bodyMask[rec.body];
    for (const SensorConfig::PointMask& pm : c.pointMasks)
      if (pm.body == rec.body && rec.label && std::strcmp(pm.name.c_str(), rec.label) == 0) mask |= pm.mask;
    // The ground is the scene's geometry: another system (a thrown ball on the head, another
    // character) is touched, not stood on — a ball at the head read as "head on ground" ended
    // the fall controller at once (its O).
    bool isGround = !(rec.other && rec.other->kind() == Kind::System);
    for (const std::string& name : c.notGround)
      if (rec.other && rec.other->name() == name) isGround = false;
    for (int g = 0; g < kBodyGroupCount; ++g) {
      if (!(mask & (1u << g))) continue;
      for (GroupContact* gc : {&s.touch[g], isGround ? &s.ground[g] : nullptr}) {
        if (!gc) continue;
        gc->active = true;
        ++gc->points;
        gc->force += rec.force;
      }
    }
    if (isGround && (mask & (1u << static_cast<int>(BodyGroup::Feet)))) {
      feetPoints_.push_back(projectToGround(rec.point, c.projection));
      groundHeight = std::min(groundHeight, rec.point.y());
    }
  }
  s.support.build(feetPoints_, c.polygon);
  s.supportShrunk.buildShrunk(s.support, projectToGround(s.heading, c.projection), c.shrinkFactor);

  // projection(c) and projection(c^h) against S and S_s.
  const Vec2 gCom = projectToGround(s.com, c.projection);
  s.comSupportDistance = s.support.signedDistance(gCom);
  s.comShrunkDistance = s.supportShrunk.signedDistance(gCom);
  s.pelvisSupportDistance = s.support.signedDistance(projectToGround(s.pelvisCom, c.projection));
  s.comInSupport = s.comSupportDistance >= 0.0;
  s.comInShrunk = s.comShrunkDistance >= 0.0;
  s.pelvisInSupport = s.pelvisSupportDistance >= 0.0;
  // The capture point c + ċ √(h/g) of the linear inverted pendulum (Pratt et al. 2006), h the
  // COM's height above the lowest foot contact: the point the COM comes to rest over. Inside S,
  // the COM can still be stopped over the feet; a COM inside S but moving fast toward its edge
  // (a hard push, before it leaves S) is already outside.
  if (std::isfinite(groundHeight)) {
    const double h = std::max(0.05, s.com.y() - groundHeight);
    s.capturePoint = s.com + s.comVelocity * std::sqrt(h / kGravity);
    s.capturePoint.y() = groundHeight;
  } else {
    s.capturePoint = s.com;
  }
  s.captureSupportDistance = s.support.signedDistance(projectToGround(s.capturePoint, c.projection));
  s.captureInSupport = s.captureSupportDistance >= 0.0;

  // Leg asymmetry |q_left_thigh − q_right_thigh|.
  const std::vector<int>* left = c.role("left_thigh");
  const std::vector<int>* right = c.role("right_thigh");
  s.legAsymmetry = (left && right && !left->empty() && !right->empty() && left->front() < s.q.size() &&
                    right->front() < s.q.size())
                       ? std::abs(s.q[left->front()] - s.q[right->front()])
                       : kNaN;
}

}  // namespace stuntman
