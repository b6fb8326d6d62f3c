# The prone-to-kneel controller of The Virtual Stuntman, §4.2.6 (two-dimensional model, Fig. 9),
# for the 16-DOF robot (assets/models/robot.yaml; hip flexion is a negative thigh angle, knee
# flexion positive, shoulder flexion — arm forward — negative, elbow flexion positive). From lying
# face down: fingertips on the ground, draw the knees under the hips, go back over the
# heels and raise the trunk into a kneel on knees and tucked toes (code:
# actuators/controllers/prone_to_kneel/: phases hands, knees, drop, back, rise, kneel; every target
# is a world-frame angle servo on the measured state). Grammar: docs/controllers.md.
# STATUS: does not reach O yet — drawing the knees under pitches pelvis and trunk over the chest
# (a stable pike: hips high on the tucked toes, head down); `drop` swings the knees down under
# the pelvis, but in `back` the light shanks flip up instead of the hips going back over the heels
# and the pelvis falls back to the ground; E's 10 s end it. See the controller's header.
description: rise from lying face down to kneeling (§4.2.6, 2D)
priority: 5
autonomous: true
on_success: end          # the kneel-to-crouch controller takes over

# P (§4.2.6, 2D): v^f_y < 0 (face down); v^u_y < 0.5; |ċ| < 0.05 m/s; hip on ground.
preconditions:
  - facing.y < 0
  - up.y < 0.5
  - com.speed < 0.05
  - contact.hip

# E (§4.2.6, 2D): first phase (hands, knees, drop, back): v^f_y < 0, hands or hip on ground;
# second phase (rise): v^u_y > 0.7, a knee on ground and hip not on ground; third phase (kneel):
# knees on ground and hip not on ground, kneeling (1/n) Σ |q_i − q0_i| < 0.8 rad over thighs and
# knees, q0 = [−1.43, 2.92] (n = 4), v^f_y > 0, v^u_y > 0. "Both controllers must reach their
# post-conditions within a limited time": 10 s.
expected:
  - "phase == hands or phase == knees or phase == drop or phase == back: facing.y < 0 and (contact.hands or contact.hip)"
  - "phase == rise: up.y > 0.7 and contact.knees and not contact.hip"
  - "phase == kneel: contact.knees and not contact.hip and posture(thigh=-1.43, knee=2.92) < 0.8 and facing.y > 0 and up.y > 0"
  - time < 10

# O (§4.2.6, 2D): v^f_y > 0; v^u_y > 0; knees on ground, hip not on ground; kneeling posture
# < 0.8 rad; |ċ| < 0.05 m/s. Added so that the kneel is one kneel_to_crouch accepts (its P): the
# feet (tucked toes) on the ground and the kneeling posture within its 0.5 rad.
postconditions:
  - facing.y > 0
  - up.y > 0
  - contact.knees
  - not contact.hip
  - posture(thigh=-1.43, knee=2.92) < 0.8
  - com.speed < 0.05
  - contact.feet
  - posture(thigh=-1.43, knee=2.92) < 0.5

params:
  hands_time: 0.4        # s: fingertips on the ground beside the hips
  knees_time: 1.0        # s: the hips flex, the knees come under the pelvis ...
  knees_hip: -1.6        # rad
  knees_thigh: -0.4      # rad: ... until the thighs are this near vertical
  drop_knee: 1.8        # rad: stuck hips-high on the toes, the knees swing under to this
  back_time: 1.5         # s: the hips travel back and down over the heels ...
  back_pitch: -0.6       # rad: ... and the pelvis pitches up to here
  rise_time: 1.0         # s: the trunk rises
  kneel_pitch: 0.12      # rad: pelvis pitch in the kneel (> 0: O's v^f_y > 0)
  kneel_knee: 2.7        # rad
  kneel_ankle: 0.4       # rad: tucked toes (kneel_to_crouch's start)
  torso_stiffness: 600   # N*m/rad
  torso_damping: 80      # N*m*s/rad
  trace: 0               # s: 0.1 logs the phase's measurements
