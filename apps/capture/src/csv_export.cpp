// CSV export of state and sensor trajectories: one row per sample per system.
#include "stuntman/capture/atomic_file.hpp"
#include "stuntman/capture/exporters.hpp"

#include "stuntman/error.hpp"

#include <cstdio>
#include <sstream>

namespace stuntman::capture {

std::vector<std::string> positionNames(const ModelDescription& m) {
  std::vector<std::string> out;
  for (const JointDescription& j : m.joints) {
    const int nq = jointPositionCount(j.type), nv = jointDofCount(j.type);
    if (nq == nv && int(j.dofs.size()) == nv) {
      for (const auto& d : j.dofs) out.push_back(d.name);
    } else if (j.type == JointType::Ball) {
      for (const char* c : {".qx", ".qy", ".qz", ".qw"}) out.push_back(j.name + c);
    } else if (j.type == JointType::Free) {
      for (const char* c : {".x", ".y", ".z", ".qx", ".qy", ".qz", ".qw"}) out.push_back(j.name + c);
    } else {
      for (int i = 0; i < nq; ++i) out.push_back(j.name + ".q" + std::to_string(i));
    }
  }
  return out;
}

std::vector<std::string> velocityNames(const ModelDescription& m) {
  std::vector<std::string> out;
  for (const JointDescription& j : m.joints) {
    const int nv = jointDofCount(j.type);
    for (int i = 0; i < nv; ++i)
      out.push_back(i < int(j.dofs.size()) ? j.dofs[size_t(i)].name : j.name + ".v" + std::to_string(i));
  }
  return out;
}

void writeCsv(const std::string& path, std::span<const MotionClip> clips) {
  // Systems have different coordinate counts: the header is the widest, shorter rows leave blanks.
  size_t widestQ = 0, widestV = 0;
  const MotionClip* widest = nullptr;
  for (const MotionClip& c : clips) {
    if (!c.model) continue;
    if (!widest || positionNames(*c.model).size() > widestQ) {
      widest = &c;
      widestQ = positionNames(*c.model).size();
      widestV = velocityNames(*c.model).size();
    }
  }
  if (!widest) throw Error(path + ": nothing to export (no character was recorded)");
  std::ostringstream out;
  out << "time,system";
  const std::vector<std::string> qn = positionNames(*widest->model), vn = velocityNames(*widest->model);
  // With one system the columns carry its coordinate names; with several, q0.. v0.. stay generic.
  const bool named = clips.size() == 1;
  for (size_t i = 0; i < widestQ; ++i) out << ",q:" << (named ? qn[i] : std::to_string(i));
  for (size_t i = 0; i < widestV; ++i) out << ",v:" << (named ? vn[i] : std::to_string(i));
  out << ",com_x,com_y,com_z,com_vx,com_vy,com_vz,contact_force,contact_count\n";
  char buf[40];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return std::string(buf);
  };
  // Rows in time order, systems in scene order within one time.
  size_t samples = 0;
  for (const MotionClip& c : clips) samples = std::max(samples, c.size());
  for (size_t k = 0; k < samples; ++k) {
    for (const MotionClip& c : clips) {
      if (k >= c.size()) continue;
      out << num(c.times[k]) << "," << c.systemName;
      for (size_t i = 0; i < widestQ; ++i) out << "," << (Eigen::Index(i) < c.q[k].size() ? num(c.q[k][Eigen::Index(i)]) : "");
      for (size_t i = 0; i < widestV; ++i) out << "," << (Eigen::Index(i) < c.v[k].size() ? num(c.v[k][Eigen::Index(i)]) : "");
      for (const Vec3* v : {&c.com[k], &c.comVelocity[k]})
        for (int a = 0; a < 3; ++a) out << "," << num((*v)[a]);
      out << "," << num(c.contactForce[k]) << "," << c.contactCount[k] << "\n";
    }
  }
  writeFileAtomically(path, out.str());
}

}  // namespace stuntman::capture
