# The kneel-to-crouch controller of The Virtual Stuntman, §4.2.7 (two-dimensional model), for the
# 16-DOF robot (assets/models/robot.yaml; hip flexion is a negative thigh angle, knee flexion
# positive, ankle dorsiflexion positive). From kneeling on knees and tucked toes, bring the left
# foot forward flat (half kneel), shift the centre of mass over it and rise, then bring the back
# foot beside it into a symmetric crouch (code: actuators/controllers/robot/kneel_to_crouch/: phases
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
# and the thighs within 0.2 rad of each other. Ours: the rest of crouch_to_stand's P
# (crouch_to_stand.yaml), so that O implies it and the hand-over of §5.1 cannot end in no bid.
postconditions:
  - phase == settle
  - phase.time > 0.5
  - com.speed < 0.1
  - com.in_support
  - com.in_shrunk_support
  - not contact.knees
  - contact.both_feet
  - legs.asymmetry < 0.2
  - facing.y > -0.6
  - up.y > 0.7
  - not contact.hip
  - not contact.hands
  - posture(waist, thigh, knee) > 0.3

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
  # The front ankle ahead of the hip joints (half kneel). The swing lags its target: the foot
  # lands short, toe first, and the leg then drags it forward as it flattens (at the goal the IK's
  # hip angle lies past the flexion stop, -2.09 rad, and is clamped). In the row's run 2 at μ 1.0
  # it touched 0.23 m short of a 0.25 m goal: with the feet no longer sliding spuriously (the
  # ankle armature) the sole held and the leg pushed the body back off its back knee and toes (row
  # 82 % at μ 1.0, the §5.1 sequence 0/20). At 0.18 it touches 0.15 m short and slides to within
  # 0.03 m. Measured (100 runs, μ 0.4 / 0.6 / 1.0): 0.12: 62 / 62 / 72 %; 0.14: 97 / 100 / 100;
  # 0.15, 0.17, 0.18, 0.19: 100 / 100 / 100; 0.21: 100 / 100 / 99; 0.23: 100 / 100 / 97.
  step: 0.18             # m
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
