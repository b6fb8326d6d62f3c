# The supine-to-kneel controller of The Virtual Stuntman, §4.2.4 (two-dimensional model), for the
# 16-DOF robot (assets/models/robot.yaml; hip flexion is a negative thigh angle, knee flexion
# positive, waist flexion forward positive, shoulder flexion — arm forward/up — negative). From
# lying still on the back it rocks up, the way people rock up from the floor: the legs are thrown
# up and the body rocks back onto the shoulders (the throw briefly lifts it off the ground); the
# legs whip forward and down with the arms thrown overhead, so that the body rolls forward; the
# knees fold fully and the spine curls into a sit; then the waist straightens and the hips flex
# fully, which pitches the pelvis forward over the tucked feet and lifts the buttocks off the
# ground; a short squat on the feet (the body's weight folds the knees to ≈ 3.3 rad, past the
# model's 3.0: the scene does not enforce joint limits), then the knees go down to the ground and
# the trunk comes up into the kneel (knees and tucked toes down).
# A quasi-static sit-up cannot do it: the legs (29 kg) are too light to anchor the trunk and any
# hip torque above ≈ 150 N*m lifts them instead; the rolling momentum of the rock carries the COM
# over the feet. Poses and transitions are data; the feedback (sensor values s2k.* for the
# transitions: pelvis pitch, thorax pitch; the ankle strategy in the squat; the torso law on the
# pelvis pitch through the hips in the kneel) is in actuators/controllers/robot/supine_to_kneel/.
# Grammar: docs/controllers.md. The pose values were found by a random search over the rock's
# poses, gains and switching points (scored on reaching the squat), and found again after the
# ankle armature (robot.yaml: 0.014 kg m², the feet no longer slide spuriously; the old values
# skated forward in the squat and pitched the pelvis back past E at μ 0.4, and failed in the Fig. 15
# sequence). The second search (hill climbing, every target inside the model's joint ranges) was
# scored on O and the hand-over to kneel_to_crouch: the sweep row's noisy starts at μ 0.4, 0.6,
# 1.0; the sequence's relaxed lying pose with its flight of stairs 0.80-1.03 m behind the COM (the
# dive and roll leave the robot there: the hands, thrown overhead in the swing, land on the first
# step, which stalled the old rock); and the sequence itself. Sweep (assets/sweeps/robot.yaml,
# 100 runs): 100 % at μ 0.4, 0.6 and 1.0; the sequence row (20 runs): 85 % at 0.6, 100 % at 1.0.
# O ≈ 2.5 s after the start at μ 0.5-1.2, ≈ 4.2 s at 0.4 (the settle is longer); the paper's
# rise works for μ ≥ 0.55. The values are kept to 3 decimals: the rock is chaotic in them.
# (tests/actuators/controllers/robot/supine_to_kneel/ checks μ 0.6, 0.8, 1.0 from both starts.)
description: rise from lying on the back to kneeling (§4.2.4, 2D)
priority: 5
autonomous: true
on_success: end          # the kneel-to-crouch controller takes over (§5.1)

# P (§4.2.4, 2D as 3D): v^f_y > 0.97 (face up); |ċ| < 0.005 m/s; hip on ground.
preconditions:
  - facing.y > 0.97
  - com.speed < 0.005
  - contact.hip

# E (§4.2.4, 2D): first phase (lift, swing, sit, rise): v^f_y > −0.2, v^u_y < 0.99 — as in the 3D
# version of §4.2.4, "if the hip is not on the ground": sitting on the ground the pelvis passes
# through upright; second phase (squat, lower, kneel, settle): v^u_y > 0.7, hip not on ground,
# kneeling (1/n) Σ |q_i − q0_i| < 0.8 rad over thighs and knees, q0 = [−1.43, 2.92] (n = 4);
# "within an appropriate time period": 12 s.
expected:
  - "phase == lift or phase == swing or phase == sit or phase == rise: facing.y > -0.2 and (up.y < 0.99 or contact.hip)"
  - "phase == squat or phase == lower or phase == kneel or phase == settle: up.y > 0.7 and not contact.hip and posture(thigh=-1.43, knee=2.92) < 0.8"
  - time < 12

# O (§4.2.4, 2D): v^u_y > 0.7; hip not on ground; kneeling posture < 0.8 rad; |ċ| < 0.1 m/s.
# Added so that the kneel is one kneel_to_crouch accepts (its P): knees and feet (tucked toes) on
# the ground, v^f_y > −0.5 and the kneeling posture within its 0.5 rad.
postconditions:
  - up.y > 0.7
  - not contact.hip
  - posture(thigh=-1.43, knee=2.92) < 0.8
  - com.speed < 0.1
  - contact.knees
  - contact.feet
  - facing.y > -0.5
  - posture(thigh=-1.43, knee=2.92) < 0.5

params:
  balance_states: [squat]
  com_ahead: 0.046         # m: the COM over the feet in the squat
  torso_states: [lower, kneel, settle]
  torso_pitch: -0.3        # rad: pelvis pitch held by the torso law (kneel_to_crouch's -0.4 start)
  trace: 0                 # s: 0.1 logs pitch, trunk, COM and contacts

states:
  # 1. Lift: the straight legs are thrown up over the body (hips fully flexed), the arms go
  #    forward. The throw is fast: the whole body leaves the ground for ≈ 0.4 s (the COM rises to
  #    ≈ 0.5 m, as in a kip) and pitches back. S: the pelvis rolled back past `s2k.pitch` 2.02
  #    (it is still turning back, ≈ 3.8 rad/s, when the whip starts).
  - name: lift
    pose: {thigh: -2.09, knee: -0.05, ankle: 0.4, waist: 0.193, back: 0.52, neck: 0.8, shoulder: -2.065, elbow: 0.3}
    gain_scale: 1.465
    transitions:
      - {when: s2k.pitch > 2.023, to: swing}
      - {after: 1.0, to: swing}
  # 2. Swing (the whip): the legs are thrown forward and down, the spine straightens and the arms
  #    reach overhead. The body lands on the upper back and hands (in the sequence the hands
  #    land on the first stair), turns there (pelvis ≈ 2.8 rad:
  #    the rock's turning point) and rolls forward (≈ −3.5 rad/s) on its back toward the buttocks.
  - name: swing
    pose: {thigh: -1.167, knee: 0.64, waist: 0.004, back: 0.148, shoulder: -2.839}
    gain_scale: 2.116
    transitions:
      - {when: s2k.pitch < 0.5, to: sit}
      - {after: 0.503, to: sit}
  # 3. Sit: rolling forward, the knees fold fully (the heels come to the buttocks), the spine
  #    curls and the arms come forward; the trunk rises over the pelvis. S: the thorax just past
  #    upright, leaning forward (`s2k.trunk` < −0.09 rad).
  - name: sit
    pose: {thigh: -1.699, knee: 2.9, ankle: 0.4, waist: 0.857, back: 0.461, shoulder: -1.369}
    gain_scale: 1.203
    transitions:
      - {when: s2k.trunk < -0.088, to: rise}
      - {after: 0.83, to: rise}
  # 4. Rise: the waist straightens, the upper back curls forward and the hips flex fully: with the trunk's forward momentum the
  #    pelvis pitches forward (≈ −6 rad/s) over the tucked feet and the buttocks leave the ground.
  #    S: hip off the ground on the feet, the pelvis well within E's second phase (v^u_y > 0.7 is
  #    |pitch| < 0.795): pitch < 0.51.
  - name: rise
    pose: {thigh: -2.09, knee: 2.9, ankle: 0.4, waist: 0.009, back: 0.52, shoulder: -2.13}
    gain_scale: 1.873
    transitions:
      - {when: [not contact.hip, contact.feet, s2k.pitch < 0.514], to: squat}
      - {after: 2.0, status: failed}
  # 5. Squat on the feet (second phase: hip off the ground); the ankles hold the COM over them.
  - name: squat
    pose: {thigh: -1.199, knee: 2.9, ankle: 0.197, waist: -0.011, back: 0.269, shoulder: -1.513}
    gain_scale: 0.602
    transitions:
      - {after: 0.518, to: lower}
  # 6. Let the knees down to the ground in front of the toes.
  - name: lower
    pose: {thigh: -1.5, knee: 2.9, ankle: 0.4, waist: 0.3, back: 0.0, shoulder: -0.6}
    gain_scale: 0.7
    transitions:
      - {when: contact.knees, to: kneel}
      - {after: 2.0, to: kneel}
  # 7. Kneel: knees and tucked toes on the ground, trunk upright.
  - name: kneel
    pose: {thigh: -1.1, knee: 2.65, ankle: 0.4, waist: -0.2, back: 0.0, neck: 0.0, shoulder: 0.2, elbow: 0.1}
    transitions:
      - {after: 0.8, to: settle}
  # 8. Settle with softer servos until still (O ends the controller).
  - name: settle
    pose: {thigh: -1.1, knee: 2.65, ankle: 0.4, waist: -0.2, shoulder: 0.2}
    gain_scale: 0.8
    transitions:
      - {after: 5.0, status: failed}
