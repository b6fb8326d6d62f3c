# The stand-to-sit controller of The Virtual Stuntman, §4.2.3, for the 16-DOF robot (assets/models/
# robot.yaml; hip flexion is a negative thigh angle, knee flexion positive; docs/model_format.md).
# Sits down on a 40 cm chair behind the robot. The chair is a `notGround` object of the supervisor,
# so sitting on it shows as touch.hip, not contact.hip (docs/sensors.md). Grammar: docs/controllers.md.
description: sit down on a chair behind the character (§4.2.3)
priority: 5              # voluntary: bids only under the goal `sit`, then 15 (§5.1)
autonomous: false
goals: [sit]
on_success: continue     # "The robot sits ... and it will stay there" until the goal changes (§5.1)

# P (§4.2.3): |ċ| < 0.1 m/s; upright (1/n) Σ |q_i − 0| < 0.1 rad over thighs, knees and waist
# (n = 5); projection(c) ∈ S; hip not on ground, hands not on ground.
preconditions:
  - com.speed < 0.1
  - posture(thigh, knee, waist) < 0.1
  - com.in_support
  - not contact.hip
  - not contact.hands

# E (§4.2.3): v^u_y > 0.7; no sideways lean |v^u_z| < 0.05.
expected:
  - up.y > 0.7
  - abs(up.z) < 0.05

# O (§4.2.3): v^u_y > 0.7, |ċ| < 0.1 m/s, |v^u_z| < 0.05. Standing still satisfies these too, so
# O also asks for what "sitting" means (footnote 1: post-conditions may say more than the paper's
# final-state list): the hips rest on the seat, in the sitting posture of §4.2.3 within 0.5 rad.
postconditions:
  - up.y > 0.7
  - com.speed < 0.1
  - abs(up.z) < 0.05
  - touch.hip
  - posture(thigh=-1.5, knee=1.5, waist=0) < 0.5

# Key poses (rad). Foot flat with the pelvis upright needs ankle = thigh + knee.
poses:
  lower: {thigh: -1.2, knee: 1.45, ankle: 0.25, waist: 0.45, back: 0.15, shoulder: -0.9, elbow: 0.3}
  sitting: {thigh: -1.5, knee: 1.5, ankle: 0.0, waist: 0.0, back: 0.0, shoulder: -0.2, elbow: 0.3}

states:
  # Flex hips and knees with the trunk forward: the pelvis goes back and down onto the seat.
  - name: lower
    pose: lower
    gain_scale: 0.6
    gains: {ankle: 1.5}
    transitions:
      - {when: touch.hip, to: sit}        # S: the seat is reached
      - {after: 3.0, status: failed}      # no seat behind: give up (another controller takes over)
  # Settle into the sitting posture of §4.2.3.
  - name: sit
    pose: sitting
    gain_scale: 0.5
    transitions:
      - {after: 0.6, to: rest}            # T
  # Hold it with softer servos while the goal is `sit`.
  - name: rest
    pose: sitting
    gain_scale: 0.3
