# The sit-to-crouch controller of The Virtual Stuntman, §4.2.3, for the 16-DOF robot (assets/models/
# robot.yaml; hip flexion is a negative thigh angle, knee flexion positive). From sitting on a
# chair (a `notGround` object: touch.hip, not contact.hip), lean forward, lift the hips off the
# seat and hold a balanced crouch over the feet. The pelvis tilt, the hip strategy and the ankle
# catch are feedback in code (actuators/controllers/robot/sit_to_crouch/). Grammar:
# docs/controllers.md.
description: lean forward from sitting into a balanced crouch (§4.2.3)
priority: 5              # voluntary: bids only under the goal `lean`, then 15 (§5.1)
autonomous: false
goals: [{word: lean, help: "lean forward from sitting into a crouch"}]
on_success: end          # the crouch-to-stand controller takes over (§5.1)

# P (§4.2.3): v^u_y > 0.7; |ċ| < 0.1 m/s; sitting (1/n) Σ |q_i − q0_i| < 0.5 rad over thighs, knees
# and waist with q0 = [−1.5, 1.5, 0] (n = 5); projection(c) ∉ S; hip and hands not on ground.
preconditions:
  - up.y > 0.7
  - com.speed < 0.1
  - posture(thigh=-1.5, knee=1.5, waist=0) < 0.5
  - not com.in_support
  - not contact.hip
  - not contact.hands

# E (§4.2.3): v^u_y > 0.7; |v^u_z| < 0.05; done within 4 s.
expected:
  - up.y > 0.7
  - abs(up.z) < 0.05
  - time < 4

# O (§4.2.3): v^u_y > 0.7; |v^u_z| < 0.05; projection(c) ∈ S_s. Also (footnote 1: O may say more)
# slow (|ċ| < 0.3 m/s), off the hands, off the seat with the feet flat (S longer than 0.2 m: S_s
# of a heel-only or toe-only S is no balance) and the lift over (phase crouch): crouch-to-stand,
# which lowers the arms at once, must take over a crouch on the feet, not a seated lean. And (ours)
# settled: c has stayed in S_s with both feet flat for 0.1 s without a break (sit_to_crouch.settled,
# in code) — an instant in S_s between two rocks of the feet is no crouch to hand over.
postconditions:
  - up.y > 0.7
  - abs(up.z) < 0.05
  - com.in_shrunk_support
  - com.speed < 0.3
  - not contact.hands
  - not touch.hip
  - support.length > 0.2
  - phase == crouch
  - sit_to_crouch.settled > 0.1

params:
  catch_stiffness: 1500  # N*m/m: the ankles catch the COM over the middle of the feet
  catch_damping: 600     # N*m*s/m
  catch_offset: 0.14     # m ahead of the ankles (heel -0.055, toe 0.219). crouch_to_stand's rise
                         # draws the COM back (the trunk comes up from ~-0.6 rad): from 0.08 the
                         # toes lifted 0.3 s into it and S shrank to the heels (E com.in_support),
                         # once the feet's toes carried their load (the ankle armature, issue 8).
                         # The sequence at friction 0.4, 20 runs at each of seeds 1-5: 0.11 -> 93 %
                         # (the hand-over to crouch_to_stand failed in 4 of 100), 0.13 -> 95 %
                         # (seeds 2/4/5), 0.14 -> 97 %; at 0.6 and 1.0 (seeds 1, 2) 100 %
  lean_tilt: 0.65        # rad: the pelvis's forward tilt on the seat (E: below 0.795)
  lift_tilt: 0.6         # rad, off the seat (plus the hip strategy)
  max_tilt: 0.7          # rad: the largest tilt reference, with margin to E (0.795)
  lean_time: 2.0         # s: the tilt reference eases in over this (a faster lean arrives over the
                         # feet with too much forward speed to stop before the toes)
  # Ours (beyond the paper): the ankle torques keep each foot's centre of pressure this far inside
  # its heel (-0.055 m) and toe (0.219 m; params heel, toe): a catch torque past what a light foot
  # can hold lifts its heel or toes, S shrinks to the other end and c falls out of it (the sweep's
  # E up.y / time failures and the flicker of S at the hand-over to crouch_to_stand).
  cop_margin: 0.03       # m
  settle_support: 0.2    # m: S this long counts as both feet flat for sit_to_crouch.settled (O)

states:
  # 1. Lean: the pelvis tilts forward (closed-loop, in code), the trunk bends a little, the feet
  # are drawn back under the knees (softly, so that they slide rather than lift) and the arms
  # reach forward and up, clear of the ground: the centre of mass travels forward over the feet
  # while the hips still rest on the seat.
  - name: lean
    pose: {knee: 2.1, ankle: 0.4, waist: 0.4, back: 0.2, neck: -0.3, shoulder: -2.4, elbow: 0.2}
    gains: {knee: 0.5}
    transitions:
      - {when: [com.support_distance > 0.07, support.length > 0.2, com.sagittal_velocity < 0.2], to: lift}   # S: c well over the flat feet, slow
      - {after: 2.5, status: failed}       # T: the lean did not bring c over the feet
  # 2. Lift (seat-off): the knees extend slowly to the crouch of crouch_to_stand's own scene
  # (knees 1.2, ankles 0.35, waist 0.45) and the arms come down to level; the hip strategy and the
  # ankles (in code) keep the centre of mass over the middle of the feet.
  - name: lift
    pose: {knee: 1.2, ankle: 0.35, waist: 0.45, back: 0.0, shoulder: -1.6}
    gains: {knee: 0.4, ankle: 1.5}
    transitions:
      - {when: [not touch.hip, posture(knee=1.2) < 0.15], to: crouch}
  # 3. Crouch: hold it, the ankles keeping c over the middle of the feet, until O holds (the
  # supervisor ends the controller then); E's 4 s bound the whole.
  - name: crouch
    transitions:
      - {after: 3.0, status: failed}
