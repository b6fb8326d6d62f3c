// A recorded motion: per sample time, every body pose and the generalized state of one system.
// What the glTF, BVH and CSV exporters write; sampled from a World as it runs. World frame, y up,
// SI units (s, m, rad, N).
#pragma once

#include "stuntman/world.hpp"

#include <string>
#include <vector>

namespace stuntman::capture {

struct BodyPose {
  Quat rotation = Quat::Identity();  // body axes in the world (unit)
  Vec3 position = Vec3::Zero();      // body frame origin, world
};

struct MotionClip {
  std::string systemName;
  const ModelDescription* model = nullptr;  // owned by the system, which outlives the clip's use
  std::vector<double> times;                // s, increasing
  std::vector<std::vector<BodyPose>> poses; // [sample][body]
  std::vector<Eigen::VectorXd> q, v;        // [sample]
  std::vector<Vec3> com, comVelocity;       // [sample], m and m/s
  std::vector<double> contactForce;         // [sample], sum of |f| over the system's contacts, N
  std::vector<int> contactCount;            // [sample]

  size_t size() const { return times.size(); }
  // The duration covered, s (0 for fewer than two samples).
  double duration() const { return times.size() > 1 ? times.back() - times.front() : 0.0; }
};

// One clip per system that has a model and bodies, filled by sample().
class MotionRecorder {
 public:
  // Appends one sample of every character of `world` at world.time(). The set of systems is fixed
  // by the first call.
  void sample(const World& world);
  const std::vector<MotionClip>& clips() const { return clips_; }

 private:
  std::vector<MotionClip> clips_;
  std::vector<const System*> systems_;
  bool started_ = false;
};

}  // namespace stuntman::capture
