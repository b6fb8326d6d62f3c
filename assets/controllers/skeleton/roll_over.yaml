# The roll-over controller of The Virtual Stuntman, §4.2.5 (the fourth frame of Fig. 1), for the
# 37-DOF skeleton: from lying on the back, still, it rolls onto its front and lies extended. A pose
# machine (docs/controllers.md; DOF signs of docs/model_format.md). The paper's has 11 poses and
# notes "the lack of synergy between different body parts"; ours has three, found by a seeded random
# search over the two key poses, the switch time and the gain scale, each candidate scored by rolling
# over from six supine starts (joints ±0.2 rad, friction 0.4, 0.6, 1.0): the kept one rolls from
# 6/6, and from 23 of 24 starts it was not chosen on (the search and its scoring are described in
# docs/robustness.md).
description: roll over from supine to prone (§4.2.5)
priority: 5
autonomous: true
on_success: end
# P (§4.2.5): v^f_y > 0.5; v^u_y < 0.3; |ċ| < 0.005 m/s; hip on the ground.
preconditions:
  - facing.y > 0.5
  - up.y < 0.3
  - com.speed < 0.005
  - contact.hip
# E (§4.2.5): v^u_y < 0.5; |ċ| < 5 m/s; first phase facing up (v^f_y > 0), second phase facing
# down (v^f_y < 0). Within 10 s (the paper: "a limited time period").
expected:
  - up.y < 0.5
  - com.speed < 5
  - "phase == curl: facing.y > 0"
  - "phase == extend: facing.y < 0"
  - time < 10
# O (§4.2.5): v^f_y < −0.5, |ċ| < 0.1 m/s; extended and straight, no limb crossed (the scenario test
# checks each hand and foot on its own side of the body).
postconditions:
  - facing.y < -0.5
  - com.speed < 0.1
  - phase == extend

states:
  # Curl: a sit-up (waist flexed), both knees up and apart, the left arm out on the ground (the
  # body will roll over it, not onto it), the right bent across the chest.
  - name: curl
    targets: {shoulder_l.flex: -0.93, shoulder_l.abd: 1.45, elbow_l: 0.49, shoulder_r.flex: -0.78,
              shoulder_r.abd: -0.35, elbow_r: 1.47, hip_l.flex: -0.56, hip_l.abd: 0.61,
              hip_l.twist: 0.48, knee_l: 0.66, hip_r.flex: -0.93, hip_r.abd: 0.33,
              hip_r.twist: 0.19, knee_r: 1.11, waist.twist: -0.22, waist.bend: -0.11,
              waist.flex: 0.75, neck.twist: 0.24,
              # the DOFs no state names: at rest, loose (0.1 × the model's gains) — what the
              # default's relaxed lying gave when the search ran, now set here so that the roll
              # does not depend on the controller before it
              back.flex: 0, neck.flex: 0, neck.bend: 0, shoulder_l.twist: 0, shoulder_r.twist: 0,
              wrist_l: 0, wrist_r: 0, ankle_l: 0, ankle_r: 0}
    gains: {back.flex: 0.1, neck.flex: 0.1, neck.bend: 0.1, shoulder_l.twist: 0.1, shoulder_r.twist: 0.1,
            wrist_l: 0.1, wrist_r: 0.1, ankle_l: 0.1, ankle_r: 0.1}
    transitions:
      - {after: 0.65, to: roll}
  # Roll: the right arm swings up and over, the left goes up beside the head, the right leg
  # straightens while the left stays bent: the body turns onto its left side and on onto its
  # front (v^f turns toward the character's left, −z of the pelvis, then down).
  - name: roll
    targets: {shoulder_l.flex: -1.95, shoulder_l.abd: -0.16, elbow_l: 1.42, shoulder_r.flex: -1.87,
              shoulder_r.abd: 2.3, elbow_r: 1.68, hip_l.flex: -0.87, hip_l.abd: -0.2,
              hip_l.twist: -0.67, knee_l: 1.18, hip_r.flex: -0.07, hip_r.abd: -0.3,
              hip_r.twist: -0.15, knee_r: 0.56, waist.twist: -0.03, waist.bend: 0.11,
              waist.flex: 0.29, neck.twist: 0.47}
    gain_scale: 1.68
    transitions:
      - {when: facing.y < -0.1, to: extend}
      - {after: 4.0, status: failed}
  # Extend: face down, everything straightens, the arms along the body.
  - name: extend
    targets: {shoulder_r.abd: 0.3, shoulder_r.flex: 0.0, elbow_r: 0.1, shoulder_l.flex: 0.0,
              shoulder_l.abd: 0.3, elbow_l: 0.1, hip_l.flex: 0.0, hip_l.abd: 0.0, hip_l.twist: 0.0,
              knee_l: 0.0, hip_r.flex: 0.0, hip_r.abd: 0.0, hip_r.twist: 0.0, knee_r: 0.0,
              neck.twist: 0.0, waist.twist: 0.0, waist.bend: 0.0, waist.flex: 0.0}
    gain_scale: 0.5
