// Code-built trees for tests and benchmarks.
//
// Anthropometry: segment mass fractions and lengths of adult males from de Leva, "Adjustments to
// Zatsiorsky-Seluyanov's segment inertia parameters", J. Biomech. 29(9), 1996, Table 4, scaled to
// 89.57 kg. Centres of mass are put at segment midpoints and inertias are those of solid cylinders
// of the segment's length and a plausible radius: roughly anthropometric, which is all the tests
// and benchmarks need. Frames: y up, x forward, z to the character's right.
#include "stuntman/featherstone/test_trees.hpp"

#include "stuntman/featherstone/build_model.hpp"

#include <array>
#include <cmath>

namespace stuntman::fs {

namespace {

// splitmix64: a tiny generator whose output is the same on every platform (std:: distributions
// are not).
struct Rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53); }
  Vec3 vec3(double range) { return {uniform(-range, range), uniform(-range, range), uniform(-range, range)}; }
  Vec3 unit() {
    Vec3 a;
    do a = vec3(1.0);
    while (a.norm() < 0.1 || a.norm() > 1.0);
    return a.normalized();
  }
  Quat rotation() {
    Eigen::Vector4d c;
    do c << uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1);
    while (c.norm() < 0.1 || c.norm() > 1.0);
    c.normalize();
    return Quat(c[3], c[0], c[1], c[2]);
  }
};

// Solid cylinder of length L and radius ρ along `axis` (0 x, 1 y, 2 z), about its centre.
Mat3 cylinderInertia(double mass, double length, double radius, int axis) {
  const double along = 0.5 * mass * radius * radius;
  const double across = mass * (3.0 * radius * radius + length * length) / 12.0;
  Vec3 d = Vec3::Constant(across);
  d[axis] = along;
  return d.asDiagonal();
}

struct TreeBuilder {
  ModelDescription d;

  void add(const std::string& body, const std::string& parent, JointType type, const std::string& joint,
           const Vec3& parentPosition, std::array<Vec3, 3> axes, const std::vector<std::string>& dofSuffixes,
           double mass, const Vec3& com, const Mat3& inertia) {
    BodyDescription b;
    b.name = body;
    b.mass = mass;
    b.com = com;
    b.inertia = inertia;
    JointDescription j;
    j.name = joint;
    j.type = type;
    j.parent = parent;
    j.child = body;
    j.parentPosition = parentPosition;
    j.axes = axes;
    for (const std::string& s : dofSuffixes) {
      DofDescription dof;
      dof.name = joint + "." + s;
      j.dofs.push_back(dof);
    }
    d.bodies.push_back(b);
    d.joints.push_back(j);
  }
};

constexpr double kTotalMass = 89.57;  // kg
// de Leva (1996) Table 4, males: mass fractions (%) and segment lengths (m).
constexpr double kHead = 6.94, kUpperTrunk = 15.96, kMidTrunk = 16.33, kLowerTrunk = 11.17;
constexpr double kUpperArm = 2.71, kForearm = 1.62, kHand = 0.61, kThigh = 14.16, kShank = 4.33, kFoot = 1.37;
constexpr double lHead = 0.2033, lUpperTrunk = 0.2421, lMidTrunk = 0.2155, lLowerTrunk = 0.1457;
constexpr double lUpperArm = 0.2817, lForearm = 0.2689, lHand = 0.0862, lThigh = 0.4222, lShank = 0.4340,
                 lFoot = 0.2581;

double mass(double percent) { return kTotalMass * percent / 100.0; }

// "b3", "j3": appending instead of operator+(const char*, string&&), which trips a GCC 12
// -Wrestrict false positive at -O3.
std::string indexed(const char* prefix, std::uint64_t i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

const Vec3 kX = Vec3::UnitX(), kY = Vec3::UnitY(), kZ = Vec3::UnitZ();

}  // namespace

ModelDescription randomTreeDescription(std::uint64_t seed, const RandomTreeOptions& options) {
  Rng rng{seed * 0x2545F4914F6CDD1Dull + 1};
  TreeBuilder b;
  b.d.name = indexed("random_tree_", seed);
  std::vector<JointType> types = options.jointTypes;
  if (types.empty()) {
    types = {JointType::Revolute, JointType::Prismatic, JointType::Rot2, JointType::Rot3,
             JointType::Ball,     JointType::Planar,    JointType::Free, JointType::Fixed};
  }
  const int nTypes = static_cast<int>(types.size());
  const int offset = static_cast<int>(rng.next() % static_cast<std::uint64_t>(nTypes));
  for (int i = 0; i < options.bodies; ++i) {
    const JointType type = i == 0 ? options.rootType.value_or(JointType::Free) : types[(i - 1 + offset) % nTypes];
    const int back = std::max(1, options.maxBranchBack);
    const int parent = i == 0 ? -1 : std::max(0, i - 1 - static_cast<int>(rng.next() % back));
    // Inertia of a random box (so the triangle inequality holds), randomly rotated, off the origin.
    const double m = rng.uniform(0.5, 3.0);
    const Vec3 size(rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5));
    const Vec3 diag = m / 12.0 *
                      Vec3(size.y() * size.y() + size.z() * size.z(), size.x() * size.x() + size.z() * size.z(),
                           size.x() * size.x() + size.y() * size.y());
    const Mat3 R = rng.rotation().toRotationMatrix();
    const Mat3 inertia = R * diag.asDiagonal() * R.transpose();
    // Axes: orthonormal for Rot3 so the set is independent, random otherwise.
    const Mat3 frame = rng.rotation().toRotationMatrix();
    std::array<Vec3, 3> axes{rng.unit(), rng.unit(), rng.unit()};
    if (type == JointType::Rot3) axes = {frame.col(0), frame.col(1), frame.col(2)};
    if (type == JointType::Rot2) axes = {frame.col(0), frame.col(1), Vec3::UnitZ()};
    const std::string name = indexed("b", static_cast<std::uint64_t>(i));
    b.add(name, parent < 0 ? "" : indexed("b", static_cast<std::uint64_t>(parent)), type,
          indexed("j", static_cast<std::uint64_t>(i)),
          i == 0 ? Vec3::Zero() : rng.vec3(0.5), axes, {}, m, rng.vec3(0.2), inertia);
    b.d.joints.back().parentRotation = i == 0 ? Quat::Identity() : rng.rotation();
  }
  return b.d;
}

Model makeRandomTree(std::uint64_t seed, const RandomTreeOptions& options) {
  return buildModel(randomTreeDescription(seed, options));
}

void randomConfiguration(const Model& model, std::uint64_t seed, Eigen::VectorXd& q, double angleRange) {
  Rng rng{seed * 0x9E3779B97F4A7C15ull + 7};
  q.resize(model.nq);
  for (int k = 0; k < model.nq; ++k) q[k] = rng.uniform(-angleRange, angleRange);
  for (const Joint& j : model.joints) {
    const int iq = j.idxQ;
    if (j.type == JointType::Ball) q.segment<4>(iq) = rng.rotation().coeffs();
    if (j.type == JointType::Free) q.segment<4>(iq + 3) = rng.rotation().coeffs();
  }
}

void randomVector(std::uint64_t seed, Eigen::VectorXd& x, double range) {
  Rng rng{seed * 0xD1B54A32D192ED03ull + 3};
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = rng.uniform(-range, range);
}

ModelDescription planarRobotDescription() {
  TreeBuilder b;
  b.d.name = "planar_robot_16dof";
  const std::array<Vec3, 3> z{kZ, kY, kX};
  const double mForearm = mass(kForearm + kHand);  // no hands: their mass goes to the forearms
  b.add("pelvis", "", JointType::Planar, "root", Vec3::Zero(), z, {"x", "y", "rz"}, mass(kLowerTrunk),
        Vec3(0, 0.5 * lLowerTrunk, 0), cylinderInertia(mass(kLowerTrunk), lLowerTrunk, 0.15, 1));
  b.add("abdomen", "pelvis", JointType::Revolute, "waist", Vec3(0, lLowerTrunk, 0), z, {"flex"}, mass(kMidTrunk),
        Vec3(0, 0.5 * lMidTrunk, 0), cylinderInertia(mass(kMidTrunk), lMidTrunk, 0.15, 1));
  b.add("thorax", "abdomen", JointType::Revolute, "back", Vec3(0, lMidTrunk, 0), z, {"flex"}, mass(kUpperTrunk),
        Vec3(0, 0.5 * lUpperTrunk, 0), cylinderInertia(mass(kUpperTrunk), lUpperTrunk, 0.16, 1));
  b.add("head", "thorax", JointType::Revolute, "neck", Vec3(0, lUpperTrunk, 0), z, {"flex"}, mass(kHead),
        Vec3(0, 0.5 * lHead, 0), cylinderInertia(mass(kHead), lHead, 0.09, 1));
  for (const char* side : {"l", "r"}) {
    const double s = side[0] == 'l' ? -1.0 : 1.0;
    const std::string S = std::string("_") + side;
    b.add("upper_arm" + S, "thorax", JointType::Revolute, "shoulder" + S, Vec3(0, 0.2, s * 0.18), z, {"flex"},
          mass(kUpperArm), Vec3(0, -0.5 * lUpperArm, 0), cylinderInertia(mass(kUpperArm), lUpperArm, 0.045, 1));
    b.add("forearm" + S, "upper_arm" + S, JointType::Revolute, "elbow" + S, Vec3(0, -lUpperArm, 0), z, {"flex"},
          mForearm, Vec3(0, -0.5 * lForearm, 0), cylinderInertia(mForearm, lForearm, 0.04, 1));
  }
  for (const char* side : {"l", "r"}) {
    const double s = side[0] == 'l' ? -1.0 : 1.0;
    const std::string S = std::string("_") + side;
    b.add("thigh" + S, "pelvis", JointType::Revolute, "hip" + S, Vec3(0, 0, s * 0.09), z, {"flex"}, mass(kThigh),
          Vec3(0, -0.5 * lThigh, 0), cylinderInertia(mass(kThigh), lThigh, 0.07, 1));
    b.add("shank" + S, "thigh" + S, JointType::Revolute, "knee" + S, Vec3(0, -lThigh, 0), z, {"flex"}, mass(kShank),
          Vec3(0, -0.5 * lShank, 0), cylinderInertia(mass(kShank), lShank, 0.05, 1));
    b.add("foot" + S, "shank" + S, JointType::Revolute, "ankle" + S, Vec3(0, -lShank, 0), z, {"flex"}, mass(kFoot),
          Vec3(0.06, -0.04, 0), cylinderInertia(mass(kFoot), lFoot, 0.04, 0));
  }
  return b.d;
}

ModelDescription skeletonDescription() {
  TreeBuilder b;
  b.d.name = "skeleton_37dof";
  // Flexion about z (sagittal plane), then adduction about x, then axial rotation about y.
  const std::array<Vec3, 3> zxy{kZ, kX, kY};
  const std::vector<std::string> rot3{"flex", "add", "rot"};
  b.add("pelvis", "", JointType::Free, "root", Vec3::Zero(), zxy, {"x", "y", "z", "rx", "ry", "rz"},
        mass(kLowerTrunk), Vec3(0, 0.5 * lLowerTrunk, 0), cylinderInertia(mass(kLowerTrunk), lLowerTrunk, 0.15, 1));
  b.add("abdomen", "pelvis", JointType::Rot3, "lumbar", Vec3(0, lLowerTrunk, 0), zxy, rot3, mass(kMidTrunk),
        Vec3(0, 0.5 * lMidTrunk, 0), cylinderInertia(mass(kMidTrunk), lMidTrunk, 0.15, 1));
  b.add("thorax", "abdomen", JointType::Revolute, "thoracic", Vec3(0, lMidTrunk, 0), zxy, {"flex"},
        mass(kUpperTrunk), Vec3(0, 0.5 * lUpperTrunk, 0), cylinderInertia(mass(kUpperTrunk), lUpperTrunk, 0.16, 1));
  b.add("head", "thorax", JointType::Rot3, "neck", Vec3(0, lUpperTrunk, 0), zxy, rot3, mass(kHead),
        Vec3(0, 0.5 * lHead, 0), cylinderInertia(mass(kHead), lHead, 0.09, 1));
  for (const char* side : {"l", "r"}) {
    const double s = side[0] == 'l' ? -1.0 : 1.0;
    const std::string S = std::string("_") + side;
    b.add("upper_arm" + S, "thorax", JointType::Rot3, "shoulder" + S, Vec3(0, 0.2, s * 0.18), zxy, rot3,
          mass(kUpperArm), Vec3(0, -0.5 * lUpperArm, 0), cylinderInertia(mass(kUpperArm), lUpperArm, 0.045, 1));
    b.add("forearm" + S, "upper_arm" + S, JointType::Revolute, "elbow" + S, Vec3(0, -lUpperArm, 0), zxy, {"flex"},
          mass(kForearm), Vec3(0, -0.5 * lForearm, 0), cylinderInertia(mass(kForearm), lForearm, 0.04, 1));
    b.add("hand" + S, "forearm" + S, JointType::Rot2, "wrist" + S, Vec3(0, -lForearm, 0), zxy, {"flex", "dev"},
          mass(kHand), Vec3(0, -0.5 * lHand, 0), cylinderInertia(mass(kHand), lHand, 0.035, 1));
  }
  for (const char* side : {"l", "r"}) {
    const double s = side[0] == 'l' ? -1.0 : 1.0;
    const std::string S = std::string("_") + side;
    b.add("thigh" + S, "pelvis", JointType::Rot3, "hip" + S, Vec3(0, 0, s * 0.09), zxy, rot3, mass(kThigh),
          Vec3(0, -0.5 * lThigh, 0), cylinderInertia(mass(kThigh), lThigh, 0.07, 1));
    b.add("shank" + S, "thigh" + S, JointType::Revolute, "knee" + S, Vec3(0, -lThigh, 0), zxy, {"flex"},
          mass(kShank), Vec3(0, -0.5 * lShank, 0), cylinderInertia(mass(kShank), lShank, 0.05, 1));
    b.add("foot" + S, "shank" + S, JointType::Rot2, "ankle" + S, Vec3(0, -lShank, 0), zxy, {"flex", "inv"},
          mass(kFoot), Vec3(0.06, -0.04, 0), cylinderInertia(mass(kFoot), lFoot, 0.04, 0));
  }
  return b.d;
}

}  // namespace stuntman::fs
