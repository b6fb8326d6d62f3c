// PD servos on the rotational DOFs of an articulated model: τ = kp (q_target − q) − kd q̇,
// clamped to the DOF's torque limit. The only way a controller moves a character (§2 of the
// paper: targets, stiffness and damping per DOF, turned into torques by PD controllers).
//
// Only DOFs whose position coordinate is its own angle are servoed (revolute, prismatic, rot2,
// rot3 joints); root joints (free, planar) and quaternion joints are never actuated.
#pragma once

#include "stuntman/model_description.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace stuntman {

// One servoed DOF: where its coordinates live, and its current target and gains.
struct ServoChannel {
  std::string name;     // the DOF's name in the model
  int q = -1, v = -1;   // position and velocity coordinate
  double target = 0.0;  // rad
  double kp = 0.0, kd = 0.0;
  double torqueLimit = 0.0;  // N*m
  double feedForward = 0.0;  // N*m, added before the clamp (a direct torque)
  bool active = true;        // false: no torque at all (a limp DOF)
};

class PdServos {
 public:
  PdServos() = default;
  // One channel per actuated DOF, with the model's rest angles and default gains.
  explicit PdServos(const ModelDescription& model);

  std::vector<ServoChannel>& channels() { return channels_; }
  const std::vector<ServoChannel>& channels() const { return channels_; }
  // Channel index of a DOF name, or -1.
  int find(const std::string& dofName) const;
  ServoChannel& at(const std::string& dofName);

  // Adds the servo torques at state (q, v) into tau (size nv). Allocation-free.
  void apply(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& tau) const;

  // Sets every target to the current angle (a hold where it stands).
  void holdCurrent(const Eigen::VectorXd& q);

 private:
  std::vector<ServoChannel> channels_;
};

}  // namespace stuntman
