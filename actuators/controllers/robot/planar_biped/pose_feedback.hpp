// Feedback pieces shared by the robot's pose controllers that rise from the ground (supine_to_kneel,
// prone_to_kneel): a body's world angle (the per-state parameter lists are the toolkit's,
// pose_states.hpp), and the torso law applied through both
// hips with the hip's range guarded. Angles in rad, torques in N*m, planar (x forward, y up).
#pragma once

#include "stuntman/biped/sagittal_biped.hpp"

#include "stuntman/biped/pose_states.hpp"

#include "stuntman/pose_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace stuntman::biped {

// The world angle of body `body` about z (rad, in (−π, π]): 0 for a segment hanging straight down.
inline double angleOf(const ControlContext& c, int body) {
  const Mat3& R = Biped::body(c, body).R;
  return std::atan2(R(1, 0), R(0, 0));
}

// The torso law's torque `torso` (torsoTorque) shared by both hips (the legs are the base).
inline void addHipTorso(const ControlContext& ctx, const Biped& b, double torso, ControlOutput& out) {
  for (int l = 0; l < 2; ++l) {
    // Never past the hip's range (robot.yaml: flexion to −2.09 rad): the flexing part of the
    // torque fades out over the last 0.15 rad.
    const double q = Biped::q(ctx, b.leg[l].hip), room = std::clamp((q + 2.09) / 0.15, 0.0, 1.0);
    const double tau = 0.5 * torso;
    out.addTorque(static_cast<size_t>(b.leg[l].hip.ch), tau < 0.0 ? tau * room : tau);
  }
}

}  // namespace stuntman::biped
