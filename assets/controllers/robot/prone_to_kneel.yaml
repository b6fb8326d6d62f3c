# The prone-to-kneel controller of The Virtual Stuntman, §4.2.6 (two-dimensional model, Fig. 9:
# "ProneToKneel 6 T & S"), for the 16-DOF robot (assets/models/robot.yaml; hip flexion is a
# negative thigh angle, knee flexion positive, waist flexion forward positive, shoulder flexion —
# arm forward — negative, elbow flexion positive). A pose controller (code:
# actuators/controllers/prone_to_kneel/): poses and time/sensor transitions are data here; the
# feedback is in code — sensor values p2k.* for the transitions (pelvis and thorax pitch, the COM
# behind the knees), the torso law on the pelvis pitch through the hips, the arms to a world
# angle or pressed on the ground. Grammar: docs/controllers.md.
# From lying face down: the hands come under the chest and the toes tuck (hands); the waist flexes
# hard with the hips slightly extended (pike: the pelvis tucks under and rises onto the knees, the
# chest and head on the hands: a table with the thighs near vertical, pelvis pitch ≈ −0.73 rad);
# then the knees should fold and the pelvis sit back over the heels (rise, with the pelvis held
# within E's v^u_y > 0.7 by the torso law) and the trunk come upright (upright, kneel, settle).
# STATUS: does not reach O yet. `hands` and `pike` work (the table is reached ≈ 1 s after the
# start, still); `back` hands over to `rise` at once (the tucked pelvis already has v^u_y > 0.7),
# and `rise` holds on the knees, but the COM stays ≈ 0.45 m ahead of the knees (p2k.com_behind
# ≈ −0.46): nothing takes the hips back over the heels. What was found (scratch runs):
#  - hip flexion from prone pitches pelvis and trunk over the chest (the previous attempt's
#    pike); the waist, not the hips, lifts the pelvis onto the knees;
#  - hip extension with the trunk on the hands/head slides the knees back instead of raising the
#    trunk (friction 0.6);
#  - folding the knees with the thighs vertical lifts the knee contact points off the ground (E's
#    second phase needs contact.knees), and a knee torque above the shank+foot weight (≈ 10 N*m)
#    flips the shank up instead of pulling the thigh back;
#  - the hands keep contact only while the arms keep their gains (gain changes at a state switch
#    lift them within 10 ms, and E's first phase fails);
#  - hip flexion with the trunk resting on the hands and head draws the knees in (COM to
#    ≈ 0.16 m ahead of them at full flexion) but pitches the pelvis far over (v^u_y < 0.7); a hard
#    curl (hips and waist fully flexed) rolls the robot forward over its head;
#  - the arms (100/80 N*m) can push ≈ 250 N at best: not enough to roll the 90 kg body back over
#    the knees against the COM's ≈ 400 N*m moment; straightening the elbows lifts the hands
#    (the head carries the chest).
# Frictions 0.4 and 0.6, straight or relaxed start: as above (E ends `rise` at its 4 s); at 1.0
# the pike keeps the pelvis at v^u_y < 0.72 and `back` times out.
# Open: a dynamic rock back (e.g. from the table, a push of the arms ahead with the knees
# unloaded) has not been found; random searches (ES over the poses, gains and switching
# points, ≈ 500 scratch runs) found the table and no further.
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

# E (§4.2.6, 2D): first phase (hands, pike, drop, back): v^f_y < 0, hands or hip on ground;
# second phase (rise, upright): v^u_y > 0.7, a knee on ground and hip not on ground; third phase
# (kneel, settle): knees on ground and hip not on ground, kneeling (1/n) Σ |q_i − q0_i| < 0.8 rad over
# thighs and knees, q0 = [−1.43, 2.92] (n = 4), v^f_y > 0, v^u_y > 0. "Both controllers must
# reach their post-conditions within a limited time": 10 s.
expected:
  - "phase == hands or phase == pike or phase == drop or phase == back: facing.y < 0 and (contact.hands or contact.hip)"
  - "phase == rise or phase == upright: up.y > 0.7 and contact.knees and not contact.hip"
  - "phase == kneel or phase == settle: contact.knees and not contact.hip and posture(thigh=-1.43, knee=2.92) < 0.8 and facing.y > 0 and up.y > 0"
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
  torso_states: [rise, upright, kneel, settle]
  torso_pitches: [-0.11, 0.1, 0.1, 0.1]  # rad: the pelvis held within E's v^u_y > 0.7, then just past upright (O: v^f_y > 0)
  torso_stiffness: 600
  torso_damping: 80
  press_states: []
  trace: 0                 # s: 0.05 logs pitch, trunk, joints, COM and contacts

states:
  # 1. Hands under the chest, knees bent a little, toes pointed (E: hands or hip on the ground).
  - name: hands
    pose: {thigh: -0.23, knee: 0.61, ankle: -0.87, waist: 0.0, back: 0.52, shoulder: 0.0, elbow: 2.6}
    gain_scale: 1.06
    transitions:
      - {after: 0.55, to: pike}
  # 2. The waist flexes hard with the hips slightly extended: the pelvis tucks under and rises
  #    onto the knees, the chest on the hands (a table, thighs near vertical, pelvis ≈ −0.73).
  #    The arms keep these gains until the first phase ends (lower gains lift the hands).
  - name: pike
    pose: {thigh: 0.35, knee: 1.47, ankle: -0.29, waist: 1.22, back: -0.16, shoulder: 0.05, elbow: 1.89}
    gain_scale: 2.48
    transitions:
      - {after: 1.0, to: drop}
  # 3. (Hold: the knees are already down.)
  - name: drop
    pose: {thigh: 0.35, knee: 1.47, ankle: -0.29, waist: 1.22, back: -0.16, shoulder: 0.05, elbow: 1.89}
    gain_scale: 2.48
    transitions:
      - {when: contact.knees, to: back}
      - {after: 1.0, to: back}
  # 4. Second phase when the pelvis is within 45° of upright on the knees, the hip off the ground.
  - name: back
    pose: {thigh: 0.35, knee: 1.47, ankle: -0.29, waist: 1.22, back: -0.16, shoulder: 0.05, elbow: 1.89}
    gain_scale: 2.48
    transitions:
      - {when: [up.y > 0.72, contact.knees, not contact.hip], to: rise}
      - {after: 3.0, status: failed}
  # 5. Soft knees and hips (the knee contacts stay down: folding the knees with the thighs vertical
  #    lifts them), the pelvis held by the torso law: the robot holds on its knees, but the hips
  #    should go back over the heels here (p2k.com_behind > 0) and do not yet.
  - name: rise
    pose: {thigh: -0.62, knee: 2.1, ankle: 0.17, waist: 1.12, back: 0.0, shoulder: -0.58, elbow: 1.82}
    gain_scale: 0.3
    gains: {knee: 0.4, thigh: 0.3}
    transitions:
      - {when: ["posture(thigh=-1.43, knee=2.92) < 0.6", p2k.com_behind > 0.0], to: upright}
      - {after: 4.0, status: failed}
  # 6. The trunk comes upright over the heels, the pelvis just past upright.
  - name: upright
    pose: {thigh: -1.43, knee: 2.9, ankle: 0.4, waist: 0.0, back: 0.0, shoulder: 0.3, elbow: 0.3}
    transitions:
      - {when: [facing.y > 0.02, "posture(thigh=-1.43, knee=2.92) < 0.45"], to: kneel}
      - {after: 2.0, to: kneel}
  # 7. Kneel on knees and tucked toes (kneel_to_crouch's start).
  - name: kneel
    pose: {thigh: -1.43, knee: 2.9, ankle: 0.4, waist: 0.0, neck: 0.0, shoulder: 0.1, elbow: 0.2}
    transitions:
      - {after: 0.8, to: settle}
  # 8. Settle with softer servos until still (O ends the controller).
  - name: settle
    pose: {thigh: -1.43, knee: 2.9, ankle: 0.4, waist: 0.0, shoulder: 0.1}
    gain_scale: 0.8
    transitions:
      - {after: 5.0, status: failed}
