# The protective-step controller of The Virtual Stuntman, §4.2.9 (two-dimensional version), for
# the 16-DOF robot: a step forward or backward, its length scaled by the COM velocity at
# take-over; after the step the trunk leans forward (code: actuators/controllers/protective_step/).
description: a balance-restoring step forward or backward (§4.2.9)
priority: 8              # "a higher priority than the fall controller" (fall: 3)
autonomous: true
on_success: end          # double-stance-to-crouch or crouch-to-stand takes over (§5.1)

# P (§4.2.9, 2D): upright, |ċ| < 1 m/s, hip and hands off the ground, standing-up posture
# (1/n) Σ |q_i| < 1.0 rad over thighs and waist (n = 3 DOFs). Ours: a foot on the ground, and the
# COM moving (> 0.15 m/s): the bid follows a failure of the balance controller, and a COM that
# merely rocks out of S at rest is no reason to step.
preconditions:
  - up.y > 0.7
  - com.speed < 1.0
  - not contact.hip
  - not contact.hands
  - posture(thigh, waist) < 1.0
  - contact.feet
  - com.horizontal_speed > 0.15

# E (§4.2.9, 2D): facing "if falling forward v^f_y < 0.1, if falling backward v^f_y > −0.3"; hip
# and hands off the ground; upright.
expected:
  - "protective_step.forward: facing.y < 0.1"
  - "not protective_step.forward: facing.y > -0.3"
  - not contact.hip
  - not contact.hands
  - up.y > 0.7
  - time < 6

# O (§4.2.9, 2D): still, balanced, on both feet, hip and hands off the ground, trunk leaning
# forward (v^u_y · v^f_y < 0), and the step taken (ours: the last phase reached).
postconditions:
  - com.speed < 0.05
  - com.in_support
  - not contact.hip
  - not contact.hands
  - contact.both_feet
  - protective_step.trunk_lean < 0
  - phase == lean

params:
  swing_leg: left
  step_gain: 1.3         # × the capture-point offset ẋ √(h/g) (Pratt et al. 2006)
  forward_margin: 0.06   # m
  backward_margin: 0.0   # m: the ankle at the capture point (longer steps overshoot: the COM grows
                         # during the backward swing and the foot lands beyond the target)
  max_step: 0.65         # m
  back_lift_knee: 1.3    # rad: backward, the swing knee folds deep while the thigh stays forward
  back_stance_knee: 0.0  # rad: backward, the stance leg stays straight and keeps the weight
  back_com_stiffness: 200  # N*m/m: backward, rolls the COM back over both feet after the step
  lean: 0.3              # rad, waist
  pelvis_lean: 0.12      # rad, hips
