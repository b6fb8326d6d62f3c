# The plunge controller of The Virtual Stuntman, §4.3.2, for the 16-DOF robot (assets/models/
# robot.yaml; hip flexion is a negative thigh angle, knee flexion positive, shoulder flexion — arm
# forward/up — negative). "Lunge forward and upward at an angle specified by the user": `dive 40`
# dives at 40° above the horizontal (default: the `angle` parameter). Grammar: docs/controllers.md.
description: dive forward and upward at the user's angle (§4.3.2)
priority: 5              # voluntary: "bids for control ... only when dictated by the user"
autonomous: false
goals:
  - word: dive
    args: [{name: angle, type: number, optional: true}]
    help: "dive forward and upward: dive [ANGLE in degrees above the horizontal]"
on_success: end          # another controller (or the default one) handles the landing (§4.3.2)

# P (§4.3.2): |ċ| < 0.01 m/s; −0.5 < v^f_y < 0.1; feet on ground, hip and hands not on ground;
# projection(c) ∈ S. The speed bound is 0.1 m/s here (stand-to-sit's "quiet" bound): our balance
# controller's Perlin gaze keeps the robot swaying at about 0.04 m/s, and the supervisor asks P only
# once, when the goal changes.
preconditions:
  - com.speed < 0.1
  - -0.5 < facing.y < 0.1
  - contact.feet
  - not contact.hip
  - not contact.hands
  - com.in_support

# E (§4.3.2): before take-off, leaning forward less than the user's angle (the take-off lean
# λ_0 = 90° − α, with 0.2 rad of slack); after take-off, falling with gravitational acceleration
# (c̈_v < −9.8 m/s² while nothing touches, with 0.5 m/s² of slack for the finite difference, from
# 50 ms after take-off);
# contact with the ground within 2 s.
expected:
  - "phase == crouch or phase == lean: plunge.lean_excess < 0.2"
  - "phase == crouch or phase == lean: plunge.lean > -0.2"     # and not falling backwards
  - "plunge.airtime > 0.05 and contact.count == 0: plunge.vertical_acceleration < -9.3"
  - plunge.airtime < 2

# O (§4.3.2): hands on ground (the last pose also succeeds 2 s after it starts).
postconditions:
  - contact.hands

params:
  angle: 40              # deg above the horizontal when `dive` has no argument

states:
  # 1. Gather: flex knees and hips a little, arms back.
  - name: crouch
    pose: {thigh: -0.3, knee: 0.4, ankle: 0.1, waist: 0.3, back: 0.0, shoulder: 0.3, elbow: 0.2, neck: 0.0}
    transitions:
      - {after: 0.3, to: lean}
  # 2. Tip forward as one piece: the ankles drive the shanks forward as hard as they can (a target
  #    past the 0.4 rad dorsiflexion limit), legs nearly straight, arms forward, until the lean
  #    reaches the take-off lean.
  - name: lean
    pose: {thigh: -0.1, knee: 0.15, ankle: 0.55, waist: 0.2, shoulder: -1.6}
    transitions:
      - {when: plunge.lean_excess > 0, to: push}   # S
      - {after: 2.5, status: failed}
  # 3. Push off: hips, knees and ankles extend hard, arms swing forward and up.
  - name: push
    pose: {thigh: 0.15, knee: 0.0, ankle: -0.7, waist: -0.1, back: 0.0, shoulder: -2.6, elbow: 0.0}
    gain_scale: 1.5
    transitions:
      - {when: not contact.feet, to: flight}                  # S: take-off
      - {after: 0.4, to: flight}                              # T
  # 4. Fly piked, arms overhead, chin in. In the air the angular momentum of take-off is
  #    conserved: flexing hips and waist turns the trunk head-down against the legs and shortens
  #    the body about its pitch axis, so it keeps turning. It lands on its hands with the trunk past
  #    vertical (about 145° of pitch at hand contact in robot_sequence.yaml's `dive 40`, against
  #    about 105° when it flew stretched), the COM coming over the hands, and rolls on over its
  #    shoulders (§5.1's "plunge-and-roll"; the default controller curls and then opens the roll)
  #    instead of stopping on its face or falling back off its head. O stays the paper's.
  - name: flight
    pose: {thigh: -1.0, knee: 0.3, ankle: -0.3, waist: 0.6, shoulder: -2.7, elbow: 0.0, neck: 0.4}
    transitions:
      - {when: contact.hands, status: succeeded}              # S: the hands reach the ground
      - {after: 0.25, to: reach}
  # 5. Reach down towards the ground, head tucked, still piked.
  - name: reach
    pose: {shoulder: -1.9, elbow: 0.1, neck: 0.8, waist: 0.6, thigh: -1.2, knee: 0.6}
    transitions:
      - {when: contact.hands, status: succeeded}
      - {after: 0.4, to: tuck}
  # 6. Tuck for the roll; success 2 s after this last pose starts.
  - name: tuck
    pose: {thigh: -1.2, knee: 1.4, waist: 0.9, back: 0.4, neck: 0.9, shoulder: -1.6, elbow: 0.6}
    transitions:
      - {when: contact.hands, status: succeeded}
      - {after: 2.0, status: succeeded}                       # T: "2 seconds after the last pose"
