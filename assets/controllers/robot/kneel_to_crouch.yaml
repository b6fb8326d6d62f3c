# The kneel-to-crouch controller of The Virtual Stuntman, §4.2.7 (two-dimensional model), for the
# 16-DOF robot (assets/models/robot.yaml; hip flexion is a negative thigh angle, knee flexion
# positive, ankle dorsiflexion positive). From kneeling on knees and tucked toes, bring the left
# foot forward flat (half kneel), shift the centre of mass over it and rise, then bring the back
# foot beside it into a symmetric crouch (code: actuators/controllers/kneel_to_crouch/: phases
# hold, step, shift, gather, settle). Grammar: docs/controllers.md.
description: rise from kneeling to a crouch on the feet (§4.2.7)
priority: 5
autonomous: true
on_success: end          # the crouch-to-stand controller takes over (§5.1)

# P (§4.2.7): v^f_y > −0.5; |ċ| < 0.5 m/s; feet and knees on ground; kneeling (1/n) Σ |q_i − q0_i|
# < 0.5 rad over thighs and knees, q0 = [−1.43, 2.92] (n = 4).
preconditions:
  - facing.y > -0.5
  - com.speed < 0.5
  - contact.feet
  - contact.knees
  - posture(thigh=-1.43, knee=2.92) < 0.5

# E (§4.2.7): |ċ| < 5 m/s; first phase: v^f_y > −0.5, a foot on ground, hip not on ground; second
# phase (rising onto the feet: ours shift, gather, settle): v^u_y > 0.5, feet on ground, hip not
# on ground.
expected:
  - com.speed < 5.0
  - not contact.hip
  - "phase == hold or phase == step: facing.y > -0.5 and (contact.feet or contact.knees)"
  - "phase == shift or phase == gather or phase == settle: up.y > 0.5 and contact.feet"
  - time < 8

# O (§4.2.7): |ċ| < 0.1 m/s; projection(c) ∈ S. A crouch is "any balanced posture ... for which the
# legs ... are symmetrically positioned" (footnote 4), on the feet: the knees are off the ground
# and the thighs within 0.2 rad of each other.
postconditions:
  - phase == settle
  - phase.time > 0.5
  - com.speed < 0.1
  - com.in_support
  - com.in_shrunk_support
  - not contact.knees
  - contact.both_feet
  - legs.asymmetry < 0.2

params:
  # The hold waits for stillness, not a time: the kneel supine_to_kneel and prone_to_kneel hand
  # over may still move (their O allows |ċ| < 0.1 m/s), and a step begun then rocked the robot off
  # its knees and toes in the §5.1 sequence. At least hold_time; then |ċ| < hold_speed and the
  # pelvis and every leg joint slower than hold_rate for hold_still; at most hold_max.
  hold_time: 0.6         # s: also the blend of the pelvis to the hold's kneel posture ...
  kneel_height: 0.17     # m: ... pelvis above the ankles (a deep kneel on the heels is raised) ...
  kneel_over: 0.13       # m: ... and ahead of them
  kneel_pitch: -0.2      # rad: pelvis pitch in the hold and step (E's facing.y > -0.5 is -0.52 rad)
  hold_speed: 0.05       # m/s
  hold_rate: 0.2         # rad/s
  hold_still: 0.15       # s
  hold_max: 3.0          # s
  step_lean: 0.4         # rad: waist forward bend as the front leg swings (keeps the COM forward)
  step: 0.25             # m: the front ankle ahead of the hip joints (half kneel)
  shift_time: 3.0        # s: pelvis over the front foot and up
  height: 0.78           # m: pelvis above the front ankle at the end of the shift ...
  over: -0.06            # m: ... and ahead of it
  lean: 0.7              # rad: waist forward bend (the trunk carries the COM forward)
  com_offset: 0.03       # m: COM target ahead of the ankle(s)
  com_feedback: 1.0      # shift: a COM past its target draws the pelvis target back by this × the
                         # excess (feet that creep forward at high friction carried it past the
                         # front toes), and the front ankle strategy then acts in full
  settle_height: 0.74    # m: the crouch: pelvis above the ankles ...
  settle_over: -0.08     # m: ... and ahead of them
  torso_stiffness: 1500  # N*m/rad
  torso_damping: 150     # N*m*s/rad
  trace: 0               # s: 0.1 logs the COM, feet and pelvis
