// Closed-form leg and arm IK on the model's joints (limb_ik.hpp: the method, Kajita et al. §2.5).
#include "stuntman/biped/limb_ik.hpp"

#include "stuntman/biped/joint_angles.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman::biped {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance = 1e-9;

const JointDescription& jointOf(const ModelDescription& m, const JointChannels& j) {
  return m.joints[static_cast<size_t>(j.joint)];
}

// The angle θ of a hinge about unit n between segments p (before it) and q (after it), both
// normal to n, with |p + Rot(n, θ) q|² = L²: p·q cos θ + p·(n × q) sin θ = (L² − |p|² − |q|²) / 2.
// The root inside [lower, upper] nearest the middle of the range; `clamped` when L is out of reach.
double hingeAngle(const Vec3& p, const Vec3& q, const Vec3& n, double L, const Channel& range, bool& clamped) {
  const double A = p.dot(q), B = p.dot(n.cross(q));
  const double R = std::hypot(A, B), C = 0.5 * (L * L - p.squaredNorm() - q.squaredNorm());
  double c = R > 0 ? C / R : 1.0;
  if (c > 1.0 || c < -1.0) clamped = true;
  c = std::clamp(c, -1.0, 1.0);
  const double phi = std::atan2(B, A), delta = std::acos(c);
  auto wrap = [](double x) { return std::remainder(x, 2 * kPi); };
  const double roots[2] = {wrap(phi + delta), wrap(phi - delta)};
  const double mid = 0.5 * (std::max(range.lower, -kPi) + std::min(range.upper, kPi));
  double best = roots[0], bestCost = 1e18;
  for (double r : roots) {
    const double outside = std::max(0.0, range.lower - r) + std::max(0.0, r - range.upper);
    const double cost = 1e3 * outside + std::abs(r - mid);
    if (cost < bestCost) best = r, bestCost = cost;
  }
  return best;
}

bool parallel(const Vec3& a, const Vec3& b) {
  return a.normalized().cross(b.normalized()).norm() < 1e-9;
}

// Clamps each angle to its channel; false when any moved.
bool clampTo(const JointChannels& j, double* angles, int n) {
  bool inside = true;
  for (int i = 0; i < n && i < j.count; ++i) {
    const double c = j[i].clamp(angles[i]);
    if (std::abs(c - angles[i]) > kTolerance) inside = false;
    angles[i] = c;
  }
  return inside;
}

}  // namespace

void checkLegIk(const ModelDescription& m, const LegModel& leg) {
  const JointDescription &K = jointOf(m, leg.knee), &A = jointOf(m, leg.ankle);
  const Vec3 k = K.parentPosition, a = A.parentPosition, n = K.axes[0].normalized();
  auto fail = [&](const std::string& why) { throw Error("leg IK (" + K.name + ", " + A.name + "): " + why); };
  if (!K.parentRotation.toRotationMatrix().isIdentity(1e-12) || !A.parentRotation.toRotationMatrix().isIdentity(1e-12))
    fail("the knee and ankle joint frames must be aligned with their parents");
  if (std::abs(k.dot(n)) > 1e-9 * (1 + k.norm()) || std::abs(a.dot(n)) > 1e-9 * (1 + a.norm()))
    fail("the thigh and shank must be normal to the knee axis");
  if (!parallel(A.axes[0], n)) fail("the ankle's first (flexion) axis must be parallel to the knee axis");
  if (A.type == JointType::Rot2 && std::abs(A.axes[0].normalized().dot(A.axes[1].normalized())) > 1e-9)
    fail("the ankle's axes must be orthogonal");
}

LegAngles3 solveLeg(const ModelDescription& m, const LegModel& leg, const BodyState& pelvis, const Vec3& ankle,
                    const Mat3& Rf) {
  const JointDescription &H = jointOf(m, leg.hip), &K = jointOf(m, leg.knee), &Aj = jointOf(m, leg.ankle);
  const Vec3 k = K.parentPosition, a = Aj.parentPosition, n = K.axes[0].normalized();
  LegAngles3 out;
  bool clamped = false;
  // 1. The hip seen from the foot, and the knee from its distance.
  const Vec3 hipWorld = pelvis.toWorld(H.parentPosition);
  const Vec3 r = Rf.transpose() * (hipWorld - ankle);
  out.knee = hingeAngle(k, a, n, r.norm(), leg.knee[0], clamped);
  const Vec3 w = axisRotation(n, out.knee).transpose() * k + a;  // hip → ankle, shank frame
  // 2. The ankle: inversion makes s normal to the flexion axis, flexion turns it onto w.
  const Vec3 s = -r, a0 = Aj.axes[0].normalized();
  Vec3 u = s;
  if (Aj.type == JointType::Rot2) {
    const Vec3 a1 = Aj.axes[1].normalized();
    const double X = s.dot(a0), Y = s.dot(a1.cross(a0));
    out.ankle[1] = std::abs(Y) > 1e-12 ? std::atan(X / Y) : (X > 0 ? 0.5 * kPi : -0.5 * kPi);
    u = axisRotation(a1, out.ankle[1]) * s;
  }
  out.ankle[0] = std::atan2(a0.dot(u.cross(w)), u.dot(w));
  // 3. The thigh's rotation, and the hip's angles for it.
  const Mat3 Ea = jointRotation(Aj, {out.ankle[0], out.ankle[1], 0.0});
  const Mat3 R_thigh = Rf * Ea.transpose() * axisRotation(n, out.knee).transpose();
  const Mat3 E_hip = H.parentRotation.toRotationMatrix().transpose() * pelvis.R.transpose() * R_thigh;
  out.hip = jointAngles(H, E_hip);
  // Within range.
  bool inside = clampTo(leg.hip, out.hip.data(), 3);
  inside = clampTo(leg.knee, &out.knee, 1) && inside;
  inside = clampTo(leg.ankle, out.ankle.data(), 2) && inside;
  out.reached = inside && !clamped;
  return out;
}

ArmAngles solveArm(const ModelDescription& m, const ArmModel& arm, const BodyState& trunk, const Vec3& wrist,
                   const Vec3& elbowHint) {
  const JointDescription &S = jointOf(m, arm.shoulder), &E = jointOf(m, arm.elbow);
  const Vec3 e = E.parentPosition, n = E.axes[0].normalized();
  // The wrist in the forearm frame: its joint, or the hand's farthest contact point.
  Vec3 f = Vec3::Zero();
  if (arm.wrist.ok()) {
    f = jointOf(m, arm.wrist).parentPosition;
  } else {
    for (const ContactPointDescription& cp : m.bodies[static_cast<size_t>(arm.hand)].contactPoints)
      if (cp.position.norm() > f.norm()) f = cp.position;
  }
  ArmAngles out;
  bool clamped = false;
  const Vec3 shoulderWorld = trunk.toWorld(S.parentPosition);
  const Vec3 d = wrist - shoulderWorld;
  out.elbow = hingeAngle(e, f, n, d.norm(), arm.elbow[0], clamped);
  // The arm's own frame (upper-arm coordinates) and the target's (world).
  const Vec3 v = e + axisRotation(n, out.elbow) * f;
  const Vec3 xl = v.normalized(), zl = n, yl = zl.cross(xl);
  const Vec3 elbowSide = e - e.dot(xl) * xl;
  const double side = elbowSide.dot(yl) < 0 ? -1.0 : 1.0;
  const Vec3 xt = d.norm() > 1e-9 ? Vec3(d.normalized()) : Vec3(trunk.R * xl);
  Vec3 hint = elbowHint - elbowHint.dot(xt) * xt;
  if (hint.norm() < 1e-9) hint = xt.unitOrthogonal();
  const Vec3 yt = side * hint.normalized(), zt = xt.cross(yt);
  Mat3 L, T;
  L << xl, yl, zl;
  T << xt, yt, zt;
  const Mat3 R_upper = T * L.transpose();
  const Mat3 E_sh = S.parentRotation.toRotationMatrix().transpose() * trunk.R.transpose() * R_upper;
  out.shoulder = jointAngles(S, E_sh);
  bool inside = clampTo(arm.shoulder, out.shoulder.data(), 3);
  inside = clampTo(arm.elbow, &out.elbow, 1) && inside;
  out.reached = inside && !clamped;
  return out;
}

void setLegTargets(ControlOutput& out, const LegModel& leg, const LegAngles3& a) {
  for (int i = 0; i < leg.hip.count; ++i)
    out.setTarget(static_cast<size_t>(leg.hip[i].ch), a.hip[static_cast<size_t>(i)]);
  out.setTarget(static_cast<size_t>(leg.knee[0].ch), a.knee);
  for (int i = 0; i < leg.ankle.count && i < 2; ++i)
    out.setTarget(static_cast<size_t>(leg.ankle[i].ch), a.ankle[static_cast<size_t>(i)]);
}

void setArmTargets(ControlOutput& out, const ArmModel& arm, const ArmAngles& a) {
  for (int i = 0; i < arm.shoulder.count; ++i)
    out.setTarget(static_cast<size_t>(arm.shoulder[i].ch), a.shoulder[static_cast<size_t>(i)]);
  out.setTarget(static_cast<size_t>(arm.elbow[0].ch), a.elbow);
}

}  // namespace stuntman::biped
