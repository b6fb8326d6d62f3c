#include "pd_servo.hpp"

#include "stuntman/error.hpp"

#include <algorithm>

namespace stuntman {

PdServos::PdServos(const ModelDescription& model) {
  int iq = 0, iv = 0;
  for (const auto& j : model.joints) {
    const bool scalar = j.type == JointType::Revolute || j.type == JointType::Prismatic ||
                        j.type == JointType::Rot2 || j.type == JointType::Rot3;
    if (scalar && !j.parent.empty()) {
      for (size_t k = 0; k < j.dofs.size(); ++k) {
        const DofDescription& d = j.dofs[k];
        channels_.push_back(ServoChannel{d.name, iq + static_cast<int>(k), iv + static_cast<int>(k), d.rest, d.kp,
                                         d.kd, d.torqueLimit, 0.0, true});
      }
    }
    iq += jointPositionCount(j.type);
    iv += jointDofCount(j.type);
  }
}

int PdServos::find(const std::string& dofName) const {
  for (size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i].name == dofName) return static_cast<int>(i);
  return -1;
}

ServoChannel& PdServos::at(const std::string& dofName) {
  const int i = find(dofName);
  if (i < 0) throw Error("no actuated DOF named '" + dofName + "'");
  return channels_[static_cast<size_t>(i)];
}

void PdServos::apply(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& tau) const {
  for (const ServoChannel& c : channels_) {
    if (!c.active) continue;
    const double t = c.kp * (c.target - q[c.q]) - c.kd * v[c.v] + c.feedForward;
    tau[c.v] += std::clamp(t, -c.torqueLimit, c.torqueLimit);
  }
}

void PdServos::holdCurrent(const Eigen::VectorXd& q) {
  for (ServoChannel& c : channels_) c.target = q[c.q];
}

}  // namespace stuntman
