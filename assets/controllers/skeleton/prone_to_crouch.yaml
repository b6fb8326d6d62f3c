# The prone-to-crouch controller of The Virtual Stuntman, §4.2.6 (Fig. 1, frames 5–9), for the
# 37-DOF skeleton: from lying face down, still, it pushes up on all fours, rises into a downward dog
# on flat feet and sinks back over them into a crouch that crouch-to-stand takes (its P). A pose
# machine with limb feedback (actuators/controllers/skeleton/prone_to_crouch/; DOF signs of
# docs/model_format.md).
# Why this route: the robot's (kneel, then rock back onto the feet) does not fit this body. Its knee
# stop (2.27 rad) keeps the pelvis ≥ 0.3 m ahead of the feet when kneeling on tucked toes, and its
# ankle dorsiflexion stop (0.4 rad) lets a flat foot carry a hip only behind the ankle; rocking back
# from the knees stops with the COM 0.33–0.37 m ahead of the toes (tools/wip_prone_to_crouch on the
# branch wip/prone-to-crouch, README). Straight-legged, a flat foot carries the hip 0.34 m ahead of
# it: the dog puts the feet flat first, and the crouch law then carries the pelvis back over them.
description: rise from lying face down to a crouch (§4.2.6)
priority: 5
autonomous: true
on_success: end
# P (§4.2.6): v^f_y < −0.3; v^u_y < 0.5; |ċ| < 0.005 m/s ("lying face down but not on its arms").
# Ours: v^f_y < −0.55. From −0.55 to −0.3 the body lies on its side, and the push-up then rolled it
# onto its back (every start of that band failed, 5 of 5 of a 100-run look at μ 1.0); lie_flat
# (lie_flat.yaml) tips such a body onto its front or back first.
preconditions:
  - facing.y < -0.55
  - up.y < 0.5
  - com.speed < 0.005
# E (§4.2.6): v^f_y < 0.5; v^u_y < 0.99; |ċ| < 5 m/s; done within 15 s.
expected:
  - facing.y < 0.5
  - up.y < 0.99
  - com.speed < 5
  - time < 15
# O (§4.2.6): the COM over the feet, v^u_y > 0.7. Ours, so that crouch-to-stand's P holds: the
# rise is over (phase settle), still, facing no further down than its P's −0.6, on both feet only,
# and crouched (the posture measure of its P).
postconditions:
  - phase == settle
  - phase.time > 0.5
  - com.speed < 0.1
  - facing.y > -0.6
  - up.y > 0.7
  - not contact.hip
  - not contact.hands
  - not contact.knees
  - contact.both_feet
  - com.in_support
  - posture(waist, thigh, knee) > 0.3

states:
  # The hands go to the ground beside the chest (hand_ahead), the knees bend a little.
  - name: reach
    targets: {knee_l: 0.3, knee_r: 0.3, ankle_l.flex: 0.0, ankle_r.flex: 0.0, wrist_l.flex: 0, wrist_r.flex: 0}
    transitions:
      - {after: 0.5, to: place}
  - name: place
    transitions:
      - {after: 0.4, to: tuck}
  # The knees come in under the hips, wide, the toes tucked.
  - name: tuck
    targets: {hip_l.flex: -1.4, hip_r.flex: -1.4, knee_l: 2.0, knee_r: 2.0, hip_l.abd: 0.5, hip_r.abd: 0.5,
              ankle_l.flex: -0.5, ankle_r.flex: -0.5}
    gains: {hip_l: 0.5, hip_r: 0.5}
    transitions:
      - {after: 1.0, to: push}
  # The push-up (shoulders to 0.5 m, hand feedback below): on hands, knees and toes.
  - name: push
    gain_scale: 1.5
    targets: {hip_l.flex: -1.4, hip_r.flex: -1.4, knee_l: 1.6, knee_r: 1.6, hip_l.abd: 0.4, hip_r.abd: 0.4,
              ankle_l.flex: 0.0, ankle_r.flex: 0.0}
    transitions:
      - {after: 1.0, to: fours}
  - name: fours
    gain_scale: 1.5
    transitions:
      - {after: 0.3, to: sway_r}
  # One short step back per hand (0.1 m: the dog's feet then land nearer the hands).
  - name: sway_r
    gain_scale: 1.5
    transitions:
      - {after: 0.1, to: hand_l}
  - name: hand_l
    gain_scale: 1.5
    transitions:
      - {when: p2c.swing_done > 0.5, to: sway_l}
  - name: sway_l
    gain_scale: 1.5
    transitions:
      - {after: 0.3, to: hand_r}
  - name: hand_r
    gain_scale: 1.5
    transitions:
      - {when: p2c.swing_done > 0.5, to: centre}
  - name: centre
    gain_scale: 1.5
    transitions:
      - {after: 0.5, to: dog}
  # The downward dog: knees nearly straight, hips up and flexed 2.0, arms overhead and firm, the
  # ankles at their dorsiflexion stop: the heels come down and the feet are flat (at μ 1.0, where
  # they cannot slide toward the hands, 0.2–0.3 rad short of flat). The sweep row at μ 1.0, 100 runs:
  # knees 0.3 58 %, 0.1 (these) with hips 1.9 92 %, 2.0 95 %, 2.05 96 %; ankles at 0.45, 64 %.
  # The get-up direction is taken again from the pelvis here.
  - name: dog
    targets: {hip_l.flex: -2.0, hip_r.flex: -2.0, knee_l: 0.1, knee_r: 0.1, hip_l.abd: 0.15, hip_r.abd: 0.15,
              ankle_l.flex: 0.38, ankle_r.flex: 0.38, waist.flex: 0.3, back.flex: 0.1,
              shoulder_l.flex: -2.5, shoulder_r.flex: -2.5, shoulder_l.abd: 0.2, shoulder_r.abd: 0.2,
              elbow_l: 0.05, elbow_r: 0.05}
    gain_scale: 1.5
    gains: {shoulder_l: 2, shoulder_r: 2, elbow_l: 2, elbow_r: 2}
    transitions:
      - {after: 2.5, to: sink}
  # The sink: the crouch law carries the pelvis back and down behind the ankles; the arms, soft,
  # stay overhead and the hands leave the ground once the COM is over the feet.
  - name: sink
    targets: {waist.flex: 0.6, back.flex: 0.2, shoulder_l.flex: -2.5, shoulder_r.flex: -2.5,
              shoulder_l.abd: 0.2, shoulder_r.abd: 0.2, elbow_l: 0.05, elbow_r: 0.05}
    gain_scale: 1.5
    gains: {shoulder_l: 0.5, shoulder_r: 0.5, elbow_l: 0.5, elbow_r: 0.5}
    transitions:
      - {after: 3.0, to: rise}
  # The trunk rises (pelvis pitch 0.4) and the pelvis goes up to 0.8 m, the COM kept over the feet.
  - name: rise
    targets: {waist.flex: 0.8, back.flex: 0.2, shoulder_l.flex: -2.5, shoulder_r.flex: -2.5,
              shoulder_l.abd: 0.2, shoulder_r.abd: 0.2, elbow_l: 0.05, elbow_r: 0.05}
    gain_scale: 1.5
    gains: {shoulder_l: 2, shoulder_r: 2, elbow_l: 2, elbow_r: 2}
    transitions:
      - {after: 2.5, to: settle}
  # The arms come down (crouch-to-stand would swing them down from overhead onto the ground).
  - name: settle
    targets: {waist.flex: 0.6, back.flex: 0.2, shoulder_l.flex: -0.5, shoulder_r.flex: -0.5,
              shoulder_l.abd: 0.2, shoulder_r.abd: 0.2, elbow_l: 0.3, elbow_r: 0.3}
    gain_scale: 1.5
    transitions:
      - {after: 3, status: failed}

params:
  hand_states: [reach, place, tuck, push, fours, sway_r, hand_l, sway_l, hand_r, centre]
  hand_modes: [hold, hold, hold, hold, hold, hold, swing_l, hold, swing_r, hold]
  hand_lifts: [0.12, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  hand_backs: [0, 0, 0, 0, 0, 0, 0.1, 0, 0.1, 0]
  shoulder_heights: [-1, -1, -1, 0.5, 0.5, 0.45, 0.45, 0.45, 0.45, 0.45]
  hand_ahead: -0.15        # m: the hands beside the chest
  hand_width: 0.25
  shoulder_centre: 1.2     # all fours from perturbed starts: 7/15 at 0, 12/15 at 1.2
  # the sweep row at μ 1.0 (100 runs): 58 % at 0 (the pelvis rolls onto its side as the push-up
  # lifts the chest), 88 % at 0.3 and 0.5, 73 % at 1.0
  shoulder_level: 0.5
  step_height: 0.1
  step_time: 0.5
  blend_time: 0.5
  reframe_states: [dog]    # seeds 10-29 × 3 frictions, prone to balance: 38/60 without, 57/60 with
  crouch_states: [sink, rise, settle]
  hip_heights: [0.6, 0.8, 0.8]
  hip_backs: [0.2, 0.2, 0.2]
  hip_pitches: [1.4, 0.4, 0.4]
  plant_time: 3.0
  com_gain: 2.0
  # crouch-to-stand's d_ref is 0.07 m ahead of the ankles; this law settles ~0.07 m short of its
  # target: 0.05 gave 23/30, 0.08 24/30, 0.1 27/30, 0.12 0/30 (the sink then falls forward).
  com_offset: 0.1
  com_lead: 0.25           # s: ≈ √(h/g) at the sink's 0.6 m, the capture point
  toe_ankle: 0.38
