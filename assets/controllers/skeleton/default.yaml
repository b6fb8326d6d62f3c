# The default controller of The Virtual Stuntman, §4.1, for the 37-DOF skeleton: the robot's
# (../default.yaml) but, while lying, the limbs stay where they landed (lying_hold) at half the
# model's gains. With the robot's settings — every unlisted DOF pulled to its rest angle at 0.1 ×
# the gains — the arms the fall had reached out were dragged back over the ground and crept for
# seconds: pushed from 45°, 90°, 270° or 315° the body still moved at 0.11–0.34 m/s 3 s after the
# impact. Held at 0.5 ×, all 24 falls of tests/actuators/controllers/skeleton/fall/ (8 directions ×
# friction 0.4, 0.6, 1.0) are at rest 3 s after the hands' impact (every contact point < 1.2 mm/s);
# at 0.05, 0.1, 0.2 × one to three of them were not (stick-slip of an arm pinned under the body).
# It never bids itself, so it has no conditions; only its parameters.
description: moderate upright stance with loose arms, or lying still where it landed (§4.1)
params:
  lying_slant: 0.8         # rad from vertical: beyond it the character is lying (v^u_y < 0.7)
  upright_stiffness: 0.6   # × the model's gains: "moderate force"
  arm_stiffness: 0.1       # "keeping the arms loose"
  lying_stiffness: 0.5     # × the model's gains while lying
  lying_hold: true         # the DOFs relaxed_pose does not list hold their angles at landing
  relaxed_pose: {knee: 0.3, thigh: -0.3, elbow: 0.4}
