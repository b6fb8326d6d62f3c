# The prone-to-kneel controller of The Virtual Stuntman, §4.2.6 (two-dimensional model, Fig. 9:
# "ProneToKneel 6 T & S"), for the 16-DOF robot (assets/models/robot.yaml; hip flexion is a
# negative thigh angle, knee flexion positive, waist flexion forward positive, shoulder flexion —
# arm forward — negative, elbow flexion positive). A pose controller (code:
# actuators/controllers/robot/prone_to_kneel/): poses and time/sensor transitions are data here; the
# feedback is in code — sensor values p2k.* for the transitions (the COM behind the knees), the
# targets and gains blended in from the previous state's, the arms pressing on the ground with a
# set force (shoulder and elbow torques J^T f), the knees holding by extension only, and the torso
# law on the pelvis pitch through the hips. Joint torques only. Grammar: docs/controllers.md.
# From lying face down the robot folds into a child's pose, then raises its trunk over its heels:
#  1. hands: the hands come under the chest;
#  2. fold: the hips flex hard with the knees free: the knees are drawn in under the pelvis and
#     the shanks fold up against the thighs (the head and chest stay down, on the hands);
#  3. sitback: the arms push the body back (each hand pushes the ground toward the head): the
#     folded legs roll back about the knees, the shanks and tucked toes come down and the pelvis
#     sits back over the heels; S: the COM 0.12 m behind the knees;
#  4. sit, 5. lift: seated on the heels, the forearms on the ground, the hips extend slowly (the
#     knees hold by extension only: a knee flexion torque above the shank and foot's weight lifts
#     the shanks, one above the body's load on the knees lifts the knees);
#  6. rise: the torso law takes the pelvis just past upright (O: v^f_y > 0), the arms come up off
#     the ground (hands on the ground behind the knees push the body up off them);
#  7. kneel: the knees extend slowly to 2.8 rad, the pelvis rises off the heels (the kneel that
#     kneel_to_crouch starts from: from the deep kneel on the heels its hold pitched the robot
#     forward off its toes); 8. settle: kneeling on knees and tucked toes until still.
# The child's pose is inside E's first phase (v^f_y < 0 with the hands down, no condition on v^u);
# the pelvis reaches v^u_y > 0.75 with the hands still down, so that the second phase (rise: hands
# free) starts inside its v^u_y > 0.7. The knees must never fold a thigh back by flexion torque:
# the pelvis goes back by the arms' push and gravity once past the knees.
# STATUS: reaches O at ground friction 0.4, 0.6 and 1.0 from a straight or a relaxed prone start
# (tests/actuators/controllers/robot/prone_to_kneel/), 6.7-7.3 s after the start; the sweep
# (assets/sweeps/robot.yaml, row prone_to_kneel: joint noise ±0.05 rad, root velocity ±0.05 m/s)
# succeeds in 299 of 300 runs at the three frictions (the other start is outside P: hip not on
# the ground). The values were found by hand, then by a random search over the sitback, lift and
# rise (scored on the sweep). kneel_to_crouch takes over and reaches its crouch from this kneel
# (in scratch sweeps: all runs at μ 0.6 and 1.0, 3 in 4 at 0.4, where it can run out of its 8 s).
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

# E (§4.2.6, 2D): first phase (hands, fold, sitback, sit, lift): v^f_y < 0, hands or hip on
# ground; second phase (rise): v^u_y > 0.7, a knee on ground and hip not on ground; third phase
# (kneel, settle): knees on ground and hip not on ground, kneeling (1/n) Σ |q_i − q0_i| < 0.8 rad
# over thighs and knees, q0 = [−1.43, 2.92] (n = 4), v^f_y > 0, v^u_y > 0. "Both controllers must
# reach their post-conditions within a limited time": 10 s.
expected:
  - "phase == hands or phase == fold or phase == sitback or phase == sit or phase == lift: facing.y < 0 and (contact.hands or contact.hip)"
  - "phase == rise: up.y > 0.7 and contact.knees and not contact.hip"
  - "phase == kneel or phase == settle: contact.knees and not contact.hip and posture(thigh=-1.43, knee=2.92) < 0.8 and facing.y > 0 and up.y > 0"
  - time < 10

# O (§4.2.6, 2D): v^f_y > 0; v^u_y > 0; knees on ground, hip not on ground; kneeling posture
# < 0.8 rad; |ċ| < 0.05 m/s. Added so that the kneel is one kneel_to_crouch accepts (its P): the
# feet (tucked toes) on the ground and the kneeling posture within its 0.5 rad; and in settle (the
# deep kneel of the rise already holds the rest, and kneel_to_crouch fails from it).
postconditions:
  - facing.y > 0
  - up.y > 0
  - contact.knees
  - not contact.hip
  - posture(thigh=-1.43, knee=2.92) < 0.8
  - com.speed < 0.05
  - contact.feet
  - posture(thigh=-1.43, knee=2.92) < 0.5
  - phase == settle

params:
  # The torso law: the pelvis just past upright (v^f_y > 0), heavily damped (a fast rise rocks
  # the robot back onto its toes and off its knees).
  torso_states: [rise, kneel, settle]
  torso_pitches: [0.16, 0.12, 0.12]   # rad
  torso_stiffness: 840
  torso_damping: 130
  # A state's targets and gains blend in from the previous state's (a step in the arms' gains
  # lifts the hands, one in the hips' throws the trunk).
  blend_states: [fold, sitback, sit, lift, rise, kneel]
  blend_times: [0.26, 0.5, 0.8, 2.3, 0.78, 1.0]      # s
  # The arms' force on the ground, per hand: down (< 0: the hand is drawn up, unloading it) and
  # toward the head (the body is pushed back toward the heels), blended from the previous state's.
  push_states: [fold, sitback, sit, lift]
  push_down: [0, -43, -51, -100]      # N
  push_ahead: [18, 140, 150, 148]     # N
  push_time: 0.5
  # The knees by extension only (the pose leaves them limp), at most knee_flex of flexion; the
  # target blends in as the poses do in blend_states.
  knee_states: [lift, rise, kneel, settle]
  knee_targets: [3.05, 3.0, 2.8, 2.8]   # rad
  knee_kp: 1860
  knee_kd: 98
  knee_flex: 8
  trace: 0                 # s: 0.1 logs pitch, trunk, joints, COM and contacts
  trace_geometry: false    # with trace, also the stick figure's joint points and torques

states:
  # 1. Hands under the chest, knees bent a little, toes pointed (E: hands or hip on the ground).
  - name: hands
    pose: {thigh: -0.23, knee: 0.61, ankle: -0.87, waist: 0.0, back: 0.52, shoulder: 0.0, elbow: 2.6}
    gain_scale: 1.06
    transitions:
      - {after: 0.25, to: fold}
  # 2. The hips flex hard, the knees free: the knees come in under the pelvis, the shanks fold up.
  - name: fold
    pose: {thigh: -1.89, knee: 2.5, ankle: 0.4, waist: 0.26, back: 0.0, shoulder: -2.32, elbow: 0.0}
    gains: {knee: 0.0, thigh: 0.42, shoulder: 0.28}
    transitions:
      - {after: 1.2, to: sitback}
  # 3. The arms push the body back: the folded legs roll back about the knees, the toes come down
  #    and the pelvis goes back over the heels (a knee torque only eases the fold).
  - name: sitback
    pose: {thigh: -1.95, knee: 2.9, ankle: 0.4, waist: 0.3, back: 0.0, neck: 0.0, shoulder: -2.5, elbow: 0.0}
    gains: {knee: 0.05, thigh: 0.4, shoulder: 0.38, elbow: 0.1}
    transitions:
      - {when: p2k.com_behind > 0.12, to: sit}
      - {after: 5.0, status: failed}
  # 4. Seated on the heels (a child's pose, the forearms on the ground).
  - name: sit
    pose: {thigh: -1.9, knee: 2.9, ankle: 0.4, waist: 0.3, back: 0.0, shoulder: -2.5, elbow: 0.0}
    gains: {knee: 0.05, thigh: 0.4, shoulder: 0.3, elbow: 0.1}
    transitions:
      - {after: 0.22, to: lift}
  # 5. The hips extend slowly with the hands down; S: the pelvis within E's second phase.
  - name: lift
    pose: {thigh: -1.44, ankle: 0.4, waist: 0.27, back: 0.0, shoulder: -2.5, elbow: 0.0}
    gains: {thigh: 0.42, shoulder: 0.3, elbow: 0.1}
    limp: [knee]
    transitions:
      - {when: up.y > 0.75, to: rise}
      - {after: 3.0, status: failed}
  # 6. The torso law raises the pelvis just past upright; the arms come up, forward and bent.
  - name: rise
    pose: {thigh: -0.97, ankle: 0.4, waist: 0.37, back: 0.0, shoulder: -0.99, elbow: 2.5}
    gains: {thigh: 0.06, shoulder: 0.52, elbow: 0.52}
    limp: [knee]
    transitions:
      - {when: [facing.y > 0.02, "posture(thigh=-1.43, knee=2.92) < 0.45"], to: kneel}
      - {after: 2.0, status: failed}
  # 7. The knees extend, the pelvis rises off the heels; the arms come down, a little bent.
  - name: kneel
    pose: {thigh: -1.1, ankle: 0.4, waist: 0.2, neck: 0.0, shoulder: 0.2, elbow: 0.5}
    gains: {thigh: 0.06, shoulder: 0.52, elbow: 0.52}
    limp: [knee]
    transitions:
      - {after: 1.2, to: settle}
  # 8. Settle with softer servos until still on knees and tucked toes (O ends the controller;
  #    kneel_to_crouch's start).
  - name: settle
    pose: {thigh: -1.1, ankle: 0.4, waist: 0.2, shoulder: 0.2, elbow: 0.5}
    gain_scale: 0.8
    gains: {thigh: 0.06, shoulder: 0.52}
    limp: [knee]
    transitions:
      - {after: 5.0, status: failed}
