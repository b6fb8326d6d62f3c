// BVH export (the Biovision hierarchy format, as read by Blender, MotionBuilder and most mocap
// tools).
//
// Each body is a BVH joint placed at its body frame origin (the model's joint). BVH assumes every
// joint frame is parallel to the world in the rest pose; our rest pose is the model's standing pose,
// whose body axes R_rest_b need not be. So, with D_b = R_b R_rest_bᵀ the rotation of body b away
// from rest (world axes):
//   OFFSET_b = p_rest_b − p_rest_parent(b)            (world axes at rest, m)
//   L_b      = D_parent(b)ᵀ D_b                       (the joint's local rotation; D_root for the root)
//   L        = Rz(z) Rx(x) Ry(y)  →  channels "Zrotation Xrotation Yrotation" = (z, x, y), degrees
// and the root's position channels are its world position p_root (its OFFSET is zero). A reader
// then recovers p_b = p_parent + D_parent OFFSET_b, which is the recorded position.
#include "stuntman/capture/atomic_file.hpp"
#include "stuntman/capture/exporters.hpp"

#include "stuntman/error.hpp"
#include "stuntman/model_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace stuntman::capture {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// (z, x, y) with L = Rz(z) Rx(x) Ry(y), radians; x in [-π/2, π/2].
Vec3 zxyAngles(const Mat3& L) {
  const double x = std::asin(std::clamp(L(2, 1), -1.0, 1.0));
  double z, y;
  if (std::abs(L(2, 1)) < 1.0 - 1e-9) {
    z = std::atan2(-L(0, 1), L(1, 1));
    y = std::atan2(-L(2, 0), L(2, 2));
  } else {
    // Gimbal lock: put all of the remaining rotation in z.
    z = std::atan2(L(1, 0), L(0, 0));
    y = 0.0;
  }
  return Vec3(z, x, y);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return buf;
}

}  // namespace

void writeBvh(const std::string& path, const MotionClip& clip) {
  if (!clip.model || clip.size() == 0) throw Error(path + ": nothing to export (no samples)");
  const ModelDescription& m = *clip.model;
  const StandingPose rest = computeStandingPose(m);
  const size_t n = m.bodies.size();
  std::vector<int> parent(n, -1);
  std::vector<std::vector<int>> children(n);
  for (size_t b = 0; b < n; ++b) {
    const std::string& p = m.joints[b].parent;
    parent[b] = p.empty() ? -1 : m.bodyIndex(p);
    if (parent[b] >= 0) children[size_t(parent[b])].push_back(int(b));
  }
  std::ostringstream out;
  out << "HIERARCHY\n";
  // Depth-first, children in model order; `order` is the channel order of the MOTION lines.
  std::vector<int> order;
  auto writeJoint = [&](auto&& self, int b, int depth) -> void {
    const std::string pad(size_t(2 * depth), ' ');
    const size_t ub = size_t(b);
    const Vec3 offset = parent[ub] < 0 ? Vec3::Zero()
                                       : Vec3(rest.X_world_body[ub].translation() -
                                              rest.X_world_body[size_t(parent[ub])].translation());
    out << pad << (parent[ub] < 0 ? "ROOT " : "JOINT ") << m.bodies[ub].name << "\n" << pad << "{\n";
    out << pad << "  OFFSET " << number(offset.x()) << " " << number(offset.y()) << " " << number(offset.z()) << "\n";
    if (parent[ub] < 0) out << pad << "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    else out << pad << "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
    order.push_back(b);
    if (children[ub].empty()) {
      // The end site: at twice the body's centre of mass (the far end of a limb), in rest axes.
      Vec3 end = rest.X_world_body[ub].linear() * (2.0 * m.bodies[ub].com);
      if (end.norm() < 1e-3) end = Vec3(0, 0.05, 0);
      out << pad << "  End Site\n" << pad << "  {\n"
          << pad << "    OFFSET " << number(end.x()) << " " << number(end.y()) << " " << number(end.z()) << "\n"
          << pad << "  }\n";
    }
    for (int c : children[ub]) self(self, c, depth + 1);
    out << pad << "}\n";
  };
  int roots = 0;
  for (size_t b = 0; b < n; ++b)
    if (parent[b] < 0) {
      if (++roots > 1) throw Error(path + ": BVH holds one tree; model '" + m.name + "' has several roots");
      writeJoint(writeJoint, int(b), 0);
    }

  const double frameTime = clip.size() > 1 ? clip.duration() / double(clip.size() - 1) : 1.0 / 30.0;
  out << "MOTION\nFrames: " << clip.size() << "\nFrame Time: " << number(frameTime) << "\n";
  std::vector<Mat3> D(n);
  for (const auto& frame : clip.poses) {
    for (size_t b = 0; b < n; ++b) D[b] = frame[b].rotation.toRotationMatrix() * rest.X_world_body[b].linear().transpose();
    std::string line;
    for (int b : order) {
      const size_t ub = size_t(b);
      if (parent[ub] < 0) {
        const Vec3& p = frame[ub].position;
        line += number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + " ";
      }
      const Mat3 L = parent[ub] < 0 ? D[ub] : Mat3(D[size_t(parent[ub])].transpose() * D[ub]);
      const Vec3 a = zxyAngles(L) * kDegPerRad;
      line += number(a[0]) + " " + number(a[1]) + " " + number(a[2]) + " ";
    }
    line.pop_back();
    out << line << "\n";
  }
  writeFileAtomically(path, out.str());
}

}  // namespace stuntman::capture
