// The shared sensors of the paper's §3, computed once per control step for one character and read
// by every controller's pre-conditions P, expected performance E and post-conditions O (§4).
//
//   SensorMapping  which model groups, bodies and DOFs play which role (defaults fit
//                  assets/models/robot.yaml and skeleton.yaml)
//   SensorConfig   the mapping resolved against one ModelDescription (indices, masks), built once
//   Sensors        the values of one control step: c, ċ, c̈, c^h (pelvis COM), S, S_s, contacts,
//                  v^f, v^u, posture, plus a lookup by name for data-driven conditions
//   SensorState    keeps the previous step for finite differences; update() fills Sensors in one
//                  pass and does not allocate after its first call
//
// Frames and units: world frame, y up, SI (m, m/s, m/s², N, rad, s). The character faces +x of its
// pelvis frame and its up is the pelvis +y. Ground (support polygon) coordinates are those of
// support_polygon.hpp. Every name the lookup knows is listed, with unit and frame, in
// docs/sensors.md and by sensorCatalogue().
#pragma once

#include "stuntman/error.hpp"
#include "stuntman/model_description.hpp"
#include "stuntman/object.hpp"
#include "stuntman/support_polygon.hpp"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace stuntman {

class World;
struct ContactRecord;

// A sensor name that does not exist, a posture term that names no DOF, a flag read as a value...
// The message lists what is known and suggests the closest name.
class SensorError : public Error { using Error::Error; };

// ---------------------------------------------------------------------------------------------
// Forward kinematics

// World poses and velocities of every body of `model` at (q, v): the same BodyState a simulator
// commits (frame origin p, axes R, ω, velocity of the origin). Coordinates as in
// simulators/featherstone/include/stuntman/featherstone/model.hpp: Planar (x, y, θ) with q̇ = v;
// Ball and Free quaternions in Eigen order (x, y, z, w); the Ball/Free velocities are the child's
// angular (and origin) velocity in child coordinates. `v` may be empty (zero velocities).
// `out` is resized to the body count; no allocation once it has that size.
void poseBodies(const ModelDescription& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                std::vector<BodyState>& out);
std::vector<BodyState> poseBodies(const ModelDescription& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v = {});

// Whole-body centre of mass of committed body states, m (world).
Vec3 centreOfMass(const ModelDescription& model, std::span<const BodyState> bodies);

// ---------------------------------------------------------------------------------------------
// Configuration

// The body groups sensors report contacts for. "hip" is the paper's word for the pelvis.
enum class BodyGroup : int { Feet, LeftFoot, RightFoot, Hands, Knees, Head, Hip, Thighs, Back };
constexpr int kBodyGroupCount = 9;
// "feet", "left_foot", "right_foot", "hands", "knees", "head", "hip", "thighs", "back".
const char* bodyGroupName(BodyGroup group);

struct SensorMapping {
  // For each BodyGroup (in enum order): a model group name, or else a body name (the whole body
  // counts; a foot body also keeps the foot group's point filter, if any).
  std::array<std::string, kBodyGroupCount> groups{"feet",  "foot_l", "foot_r", "hands", "knees",
                                                  "head",  "pelvis", "thighs", "back"};
  // The body whose frame gives v^f and v^u and whose COM is c^h. Empty: the model's root body.
  std::string pelvisBody = "pelvis";
  Vec3 facingAxis = Vec3::UnitX();  // pelvis frame
  Vec3 upAxis = Vec3::UnitY();      // pelvis frame
  // Posture roles: role name -> DOF names ("hip_l.flex") or joint names ("hip_l" = the joint's
  // first DOF, which is flexion for the hips, knees and waist of both characters).
  std::vector<std::pair<std::string, std::vector<std::string>>> roles{
      {"thigh", {"hip_l", "hip_r"}},  {"knee", {"knee_l", "knee_r"}},   {"waist", {"waist"}},
      {"back", {"back"}},             {"neck", {"neck"}},               {"ankle", {"ankle_l", "ankle_r"}},
      {"shoulder", {"shoulder_l", "shoulder_r"}},                       {"elbow", {"elbow_l", "elbow_r"}},
      {"left_thigh", {"hip_l"}},      {"right_thigh", {"hip_r"}},       {"left_knee", {"knee_l"}},
      {"right_knee", {"knee_r"}}};
  // Objects (geometries or systems, by name) whose contacts are not "ground": a chair. Contacts
  // with them set touch.* but not contact.*, and their feet points are not part of S.
  std::vector<std::string> notGround;
  // Auto: SagittalLine for a model whose root joint is planar, Plane otherwise.
  std::optional<GroundProjection> projection;
  SupportPolygonSettings polygon;
  double shrinkFactor = 0.5;  // S_s keeps this fraction of S's front-to-back extent
  // Throw SensorError when a group, body, role DOF or pelvis body of the mapping is not in the
  // model. Off: such items are left empty and listed in SensorConfig::missing.
  bool strict = false;
};

// One term of a posture metric: a position coordinate of System::q and its target.
struct PostureTerm {
  int q = -1;
  double q0 = 0.0;  // rad
};
// The paper's posture measure (1/n) Σ |q_i − q0_i| over n terms (§4.2.1).
struct PostureSpec {
  std::vector<PostureTerm> terms;
};

class SensorConfig {
 public:
  // Resolves `mapping` against `model`. Throws SensorError (strict mapping, or a role DOF that is
  // not an angle: ball and free joints).
  static SensorConfig fromModel(const ModelDescription& model, const SensorMapping& mapping = {});

  std::string modelName;
  int bodyCount = 0;
  int pelvisBody = 0;
  Vec3 facingAxis = Vec3::UnitX(), upAxis = Vec3::UnitY();
  GroundProjection projection = GroundProjection::Plane;
  SupportPolygonSettings polygon;
  double shrinkFactor = 0.5;
  std::vector<std::string> notGround;

  // Group membership: bodyMask[b] has bit g when every contact of body b counts for group g;
  // a PointMask adds bits for one named contact point.
  std::vector<uint32_t> bodyMask;
  struct PointMask {
    int body = -1;
    std::string name;  // ContactPointDescription::name, "foot_l.heel"
    uint32_t mask = 0;
  };
  std::vector<PointMask> pointMasks;

  // Role name -> position coordinates (indices of System::q).
  std::vector<std::pair<std::string, std::vector<int>>> roles;
  // Every angular DOF name (and joint name, for its first DOF) -> position coordinate.
  std::vector<std::pair<std::string, int>> dofs;
  // What the mapping named that the model lacks ("role thigh: hip_l"...), when not strict.
  std::vector<std::string> missing;

  // Position coordinates of a role, a DOF name or a joint name; nullptr/empty if unknown.
  const std::vector<int>* role(std::string_view name) const;
  std::optional<int> dof(std::string_view name) const;

  // A posture spec from (role or DOF name, q0) pairs: every DOF of a role gets the role's q0.
  // posture({{"thigh", -1.5}, {"knee", 1.5}, {"waist", 0.0}}). Throws SensorError for a name that
  // is neither, with a did-you-mean.
  PostureSpec posture(std::initializer_list<std::pair<std::string_view, double>> terms) const;
  // The same from text: "posture(thigh=-1.5, knee=1.5, waist)"; a term without "=q0" has q0 = 0.
  PostureSpec parsePosture(std::string_view text) const;
};

// ---------------------------------------------------------------------------------------------
// Values of one control step

struct GroupContact {
  bool active = false;        // at least one contact point of the group touches
  int points = 0;             // number of contact records
  Vec3 force = Vec3::Zero();  // total force on the group's bodies, world, N
};

struct Sensors {
  double time = 0.0;            // s, world time of the update
  double controllerTime = 0.0;  // s since the active controller started (SensorState::startController)

  // Centre of mass c (world, m), ċ (m/s), c̈ (m/s²: from System::comAccelerations when the
  // simulator fills them, else a finite difference of ċ between updates; 0 on the first update).
  Vec3 com = Vec3::Zero(), comVelocity = Vec3::Zero(), comAcceleration = Vec3::Zero();
  // Pelvis centre of mass c^h, ċ^h, c̈^h (same frames and rules).
  Vec3 pelvisCom = Vec3::Zero(), pelvisComVelocity = Vec3::Zero(), pelvisComAcceleration = Vec3::Zero();

  // v^f and v^u: the pelvis facing and up axes in world coordinates (unit).
  Vec3 facing = Vec3::UnitX(), up = Vec3::UnitY();
  // Unit ground direction the character faces: v^f projected on the ground (v^u projected when
  // v^f is vertical, as when lying; +x if both are). lateral = heading × y (the character's right).
  Vec3 heading = Vec3::UnitX(), lateral = Vec3::UnitZ();

  double comSpeed = 0.0;            // |ċ|, m/s
  double comHorizontalSpeed = 0.0;  // |(ċx, ċz)|, m/s
  double comSagittalVelocity = 0.0; // ċ · heading, m/s (positive forward)
  double comLateralVelocity = 0.0;  // ċ · lateral, m/s (positive to the right)

  // S from the ground contacts of the feet, and S_s; ground coordinates.
  SupportPolygon support, supportShrunk;
  // Signed distances (m, positive inside) of the ground projections of c and c^h.
  double comSupportDistance = 0.0, comShrunkDistance = 0.0, pelvisSupportDistance = 0.0;
  bool comInSupport = false, comInShrunk = false, pelvisInSupport = false;
  // Capture point c + ċ √(h/g) (h: above the lowest foot contact; g = 9.81 m/s²), world, at the
  // contact's height; its signed distance to S (−inf without S).
  Vec3 capturePoint = Vec3::Zero();
  double captureSupportDistance = 0.0;
  bool captureInSupport = false;

  // Contacts per BodyGroup: `ground` excludes objects listed in SensorMapping::notGround, `touch`
  // counts everything.
  std::array<GroupContact, kBodyGroupCount> ground{}, touch{};
  int contactCount = 0;  // contact records of this system

  // |q_left_thigh − q_right_thigh|, rad (NaN without both roles).
  double legAsymmetry = 0.0;

  // The system's generalized coordinates at the update.
  Eigen::VectorXd q, v;
  std::shared_ptr<const SensorConfig> config;

  const GroupContact& contact(BodyGroup g) const { return ground[static_cast<int>(g)]; }
  // (1/n) Σ |q_i − q0_i| over the spec's terms, rad; NaN for an empty spec.
  double posture(const PostureSpec& spec) const;

  // Lookup by name for data-driven conditions (docs/sensors.md). value() also reads flags (1 or
  // 0) and "posture(...)" (parsed each call: compile it once with SensorConfig::parsePosture in
  // the step loop). flag() reads flags only. Both throw SensorError for an unknown name, naming
  // the closest known one and listing all of them.
  double value(std::string_view name) const;
  bool flag(std::string_view name) const;
  std::optional<double> tryValue(std::string_view name) const;
  std::optional<bool> tryFlag(std::string_view name) const;
};

// One entry of the name catalogue.
struct SensorInfo {
  std::string name;
  const char* unit = "";
  const char* frame = "";
  std::string description;
  bool isFlag = false;
  std::function<double(const Sensors&)> read;  // flags read 1 or 0
};
// Every fixed sensor name, in documentation order ("posture(...)" is a pattern, not listed).
std::span<const SensorInfo> sensorCatalogue();
std::vector<std::string> sensorNames();
// The catalogue entry of `name`, or nullptr. Resolve names once, then call info->read(sensors).
const SensorInfo* findSensor(std::string_view name);

// ---------------------------------------------------------------------------------------------
// Updating

class SensorState {
 public:
  explicit SensorState(SensorConfig config);

  // Computes every sensor of `system` at `time` from its committed bodies (or, if the simulator
  // has not filled them, from q and v) and world.contacts(). Never throws; no allocation after
  // the first call (as long as the contact count does not exceed the largest seen).
  void update(const World& world, const System& system, double time);
  void update(std::span<const ContactRecord> contacts, const System& system, double time);
  // The supervisor calls this when it activates a controller: controllerTime counts from `time`.
  void startController(double time) { controllerStart_ = time; }
  // Forgets the previous update (after a rewind or a teleport): the next c̈ is 0.
  void reset() { hasPrevious_ = false; }

  const Sensors& sensors() const { return sensors_; }
  const SensorConfig& config() const { return *config_; }

 private:
  std::shared_ptr<const SensorConfig> config_;
  Sensors sensors_;
  std::vector<BodyState> bodies_;  // FK scratch when the system has no committed bodies
  std::vector<Vec2> feetPoints_;
  bool hasPrevious_ = false;
  double previousTime_ = 0.0;
  Vec3 previousComVelocity_ = Vec3::Zero(), previousPelvisVelocity_ = Vec3::Zero();
  double controllerStart_ = 0.0;
};

}  // namespace stuntman
