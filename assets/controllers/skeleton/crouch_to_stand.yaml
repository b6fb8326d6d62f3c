# The crouch-to-stand controller of The Virtual Stuntman, §4.2.10 ("for both the three dimensional
# and the two dimensional case"), for the 37-DOF skeleton (assets/models/skeleton.yaml): from a
# balanced crouch to an upright stance by continuous control. The same plugin as the robot's
# (actuators/controllers/crouch_to_stand/): the joints unfold along a min-jerk blend while the
# ankles hold the COM over the feet along the heading (sensors' v^f on the ground) and the hips
# shift the trunk against the same error; the skeleton's other leg and trunk DOFs hold their rest
# angles. It takes over after prone-to-crouch (§5.2, Fig. 1).
description: rise from a balanced crouch to an upright stance (§4.2.10, 3D)
priority: 6              # autonomous; above balance (5), which cannot bid in a crouch anyway
autonomous: true
goals: [{word: rise, help: "stand up from a crouch"}]
on_success: end          # the balance controller takes over (§5.2)
# P (§4.2.10), as the robot's (assets/controllers/robot/crouch_to_stand.yaml).
preconditions:
  - facing.y > -0.6
  - up.y > 0.7
  - com.speed < 1.0
  - not contact.hip
  - not contact.hands
  - contact.feet
  - posture(waist, thigh, knee) > 0.3
  - com.in_support
# E (§4.2.10), and (ours) the rise ends within 8 s.
expected:
  - not contact.hip
  - not contact.hands
  - contact.feet
  - up.y > 0.7
  - com.in_support
  - posture(waist, thigh, knee) > 0.03
  - time < 8
# O (§4.2.10): still, balanced, on the feet, straightened; ours: the rise is over (phase settle)
# and straight enough for the skeleton balance's P (< 0.1 rad).
postconditions:
  - phase == settle
  - com.speed < 0.1
  - com.in_support
  - not contact.hip
  - not contact.hands
  - contact.both_feet
  - posture(waist, thigh, knee) <= 0.1
params:
  cop_margin: 0.015      # m: as the robot's
  # × the model's inversion gains (113 N*m/rad, set for the light foot in the air): on them a
  # loaded foot rolls onto its edge as the legs straighten. 20 sweep runs at μ 0.6: ×0.1 25 %,
  # ×0.5 35 %, ×1 60 %, ×2 80 %, ×4 and ×8 100 %.
  ankle_inversion_stiffness: 4.0
