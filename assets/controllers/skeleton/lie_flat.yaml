# Lie flat: the skeleton at rest on its side — in neither roll-over's P (face up) nor
# prone-to-crouch's (face down) — straightens, the arms along the body, until it has tipped onto
# its back or its front and lies still. Not in the paper: its 3D sequence (§5.2, Fig. 1) shows only
# falls that end face up or face down. A pose machine (docs/controllers.md).
description: from lying on the side, tip onto the back or the front
priority: 5
autonomous: true
on_success: end
# P: lying (v^u_y < 0.5), still (|ċ| < 0.005 m/s, as roll-over's and prone-to-crouch's), and on the
# side: v^f_y between prone-to-crouch's bound and roll-over's.
preconditions:
  - up.y < 0.5
  - com.speed < 0.005
  - -0.55 <= facing.y <= 0.5
# E: still lying, and done within 5 s.
expected:
  - up.y < 0.6
  - com.speed < 3
  - time < 5
# O: off the side and nearly still.
postconditions:
  - phase.time > 1
  - com.speed < 0.05
  - facing.y < -0.55 or facing.y > 0.5

states:
  - name: straighten
    targets: {shoulder_r.abd: 0.3, shoulder_r.flex: 0.0, elbow_r: 0.1, shoulder_l.flex: 0.0,
              shoulder_l.abd: 0.3, elbow_l: 0.1, hip_l.flex: 0.0, hip_l.abd: 0.0, hip_l.twist: 0.0,
              knee_l: 0.0, hip_r.flex: 0.0, hip_r.abd: 0.0, hip_r.twist: 0.0, knee_r: 0.0,
              neck.twist: 0.0, waist.twist: 0.0, waist.bend: 0.0, waist.flex: 0.0}
    gain_scale: 0.5
