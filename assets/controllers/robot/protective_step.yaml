# The protective-step controller of The Virtual Stuntman, §4.2.9 (two-dimensional version), for
# the 16-DOF robot: a step forward or backward, its length scaled by the COM velocity at
# take-over; after a backward step the trunk leans forward, a forward step ends with the trailing
# foot brought up beside the leading one in a slight crouch (§5.1; code:
# actuators/controllers/robot/protective_step/).
description: a balance-restoring step forward or backward (§4.2.9)
priority: 8              # "a higher priority than the fall controller" (fall: 3)
autonomous: true
on_success: end          # backward: double-stance-to-crouch takes over; forward: crouch-to-stand (§5.1)

# P (§4.2.9, 2D): upright, |ċ| < 1 m/s, hip and hands off the ground, standing-up posture
# (1/n) Σ |q_i| < 1.0 rad over thighs and waist (n = 3 DOFs). Ours: a foot on the ground, and the
# COM moving (> 0.15 m/s): the bid follows a failure of the balance controller, and a COM that
# merely rocks out of S at rest is no reason to step.
preconditions:
  - up.y > 0.7
  - com.speed < 1.0
  - not contact.hip
  - not contact.hands
  - posture(thigh, waist) < 1.0
  - contact.feet
  - com.horizontal_speed > 0.15
  # §5.1: a ball "with excessive force" at the head "induces a large acceleration to the center of
  # mass of the character, which exceeds the pre-conditions of the protective-step controller",
  # and the robot falls at once (the paper, after its ref. [20], Pai, bounds balance by ċ and c̈; it
  # gives no number). Measured at the bid: balls of 10-18 m/s at the head give up to ~31 m/s²,
  # balls of 22 m/s and more ~49 m/s² and more (the 2 kg ball of assets/models/ball.yaml).
  - abs(com.acceleration.x) < 40

# E (§4.2.9, 2D): facing "if falling forward v^f_y < 0.1, if falling backward v^f_y > −0.3"; hip
# and hands off the ground; upright.
expected:
  - "protective_step.forward: facing.y < 0.1"
  - "not protective_step.forward: facing.y > -0.3"
  - not contact.hip
  - not contact.hands
  - up.y > 0.7
  - time < 6

# O (§4.2.9, 2D): still, balanced, on both feet, hip and hands off the ground, trunk leaning
# forward (v^u_y · v^f_y < 0), and the step taken (ours: the last phase reached, for 0.5 s, and
# the stance settled). Forward, ours: the step ends as the paper's does (§5.1: "a forward
# protective-step behavior, followed by the crouch-to-stand"): the trailing foot brought up beside
# the leading one (`close_step`) and a crouch with the legs together, the COM well inside S; so
# crouch-to-stand's P holds (posture(waist, thigh, knee) > 0.3, balanced) and
# double-stance-to-crouch's does not (legs.asymmetry > 0.2). Backward, the feet stay apart and
# double-stance-to-crouch gathers them (§5.1).
postconditions:
  - com.speed < 0.05
  - com.in_support
  - not contact.hip
  - not contact.hands
  - contact.both_feet
  - protective_step.trunk_lean < 0
  - "not protective_step.forward: phase == lean"
  - "protective_step.forward: phase == crouch"
  - "protective_step.forward: legs.asymmetry <= 0.1"
  - "protective_step.forward: posture(waist, thigh, knee) > 0.35"
  - "protective_step.forward: com.in_shrunk_support"
  - phase.time > 0.5     # ours: the last phase has lasted, and both feet have been down with |ċ| < 0.1
  - protective_step.settled_time > 0.3   # for 0.3 s (a rocking body passes |ċ| < 0.05 at each
                         # turn, and a foot just landed again bounces: the next controller's E fails)

params:
  swing_leg: left
  step_gain: 1.3         # × the capture-point offset ẋ √(h/g) (Pratt et al. 2006)
  forward_margin: 0.06   # m
  backward_margin: 0.0   # m: the ankle at the capture point (longer steps overshoot: the COM grows
                         # during the backward swing and the foot lands beyond the target)
  max_step: 0.6          # m: forward (the closing step gathers the stance itself: a ball of
                         # 18 m/s from behind at friction 0.6 needs the longer step), and ...
  back_max_step: 0.52    # m: ... backward: the foot lands up to ~0.2 m beyond the target, and
                         # double-stance-to-crouch must gather the stance (the paper's sequence
                         # hands the step over to it). With cop_margin, 100 runs at μ 0.4/0.6/1.0:
                         # 0.52 gave the backward row 100/95/96 %, 0.55 100/100/100 %, but in the
                         # sequence (20 runs at μ 1.0) the wider stance left double-stance-to-crouch
                         # failing E com.in_support in 3 runs (0.52: none)
  stance_hip_limit: 200  # N*m: the stance hip's torso torque, clamped: with the weight on the
                         # heels or toes at take-over the full swing-hip reaction kicks the stance
                         # foot away (a split)
  lift_knee: 2.2         # rad: forward, the swing knee folds deep at once: a ball at the head from
                         # behind pitches the body forward and lowers the hip, and with the default
                         # 0.9 the foot rose ~2 cm, touched down 6 cm ahead while the stance foot slid
                         # back at μ 0.4 and lifted: the body pivoted over the wrong foot (E: up.y).
                         # The sequence at μ 0.4, 20 runs (seeds 1/2/3): 0.9 -> 65 % (seed 1),
                         # 1.6 -> 85 %, 1.9 -> 100/80/95 %, 2.2 -> 100/85/95 % (the rest fail elsewhere);
                         # the forward row 100 % at 0.4/0.6/1.0 with 1.9 and 2.2
  back_lift_knee: 1.6    # rad: backward, the swing knee folds deep while the thigh stays forward
                         # (a foot that clears the ground at once: with 1.3 the stance foot slid
                         # 0.18 m forward in the lift at μ 0.4 and the stance was too wide for
                         # double-stance-to-crouch). The backward row, 100 runs at μ 0.4/0.6/1.0:
                         # 1.0 -> 93/82/90 %, 1.3 -> 100/95/96 %, 1.6 and 1.9 -> 100/100/100 %;
                         # the sequence, 20 runs at seeds 1-5: 1.3 -> 97/100/100 % (0.6, 1.0:
                         # seeds 1-3), 1.6 -> 99/100/99 %, 1.9 -> 94 % at μ 0.4
  back_stance_knee: 0.15 # rad: backward, the stance leg a little bent: the hip lowers, the
                         # swing foot reaches the ground behind
  back_com_stiffness: 200  # N*m/m: backward, rolls the COM back over both feet after the step
  fwd_feet_down: true    # forward, after the landing: the ankle torque only through the feet on
                         # the ground (the rear foot often lifts while the body pivots on the front one)
  cop_margin: 0.03       # m: in double stance the ankle torques stay what each foot holds flat, its
                         # centre of pressure 3 cm inside heel and toe (planar_biped.hpp): past it a
                         # heel or the toes rose and S shrank to the other end. 100 runs at μ 0.4/0.6/1.0,
                         # forward / backward: unclamped 83/99/98 / 90/88/90 %; 0.02 99/100/100 /
                         # 100/90/94; 0.03 98/100/100 / 100/95/96; 0.04 98/100/100 / 100/91/94
  land_fraction: 0.95    # the swing foot has landed once down beyond 95 % of the step (0.7 took a
                         # toe scuffing the floor at 0.42 of a 0.6 m step for the landing, and the
                         # COM ran past the front foot: the sequence's ball from behind at μ 0.4)
  fwd_leg_stiffness: 3.5 # x the model's hip and knee gains in the forward step's absorb and hold
                         # (the backward step keeps leg_stiffness 1.5): a softer frame gave way
                         # after the landing and rocked the body back onto the rear foot, which
                         # slid back at friction 0.4 until the stance was too wide to close.
                         # Sweep, 100 runs at 0.4: 1.5 -> 48 %, 2.5 -> 78 %, 3.5 -> 80 %, 4.5 -> 79 %
  fwd_com_damping: 300   # N*s: forward, the ankles damp the COM velocity harder (the pelvis
                         # otherwise pitches forward over the front foot after a fast step)
  lean: 0.3              # rad, waist
  pelvis_lean: 0.12      # rad, hips
  close_step: true       # forward: the trailing foot is brought up beside the leading one and the
                         # step ends in a crouch, legs together (phases shift, close, crouch: the
                         # law of double-stance-to-crouch, §4.2.11, with its gains)
  close_start_speed: 0.2 # m/s: after the landing, the shift starts with both feet down and
                         # |ċ| below this (waiting for stillness, the body rocks between the feet)
  close_shift_time: 1.5  # s: the COM onto the front foot (E allows 6 s in all: a closing step
                         # ends 3.5-5.5 s after the take-over)
  close_over: -0.1       # m: the pelvis behind the front ankle; the trunk leans over it
  close_settle_over: -0.03 # m: crouched, the pelvis just behind the mean ankle
  close_settle_time: 0.4 # s: the landed back leg blends to the symmetric crouch
  close_heel_raise: 0.4  # rad: in a wide stance the back heel rises in the shift ...
  close_raise_below: 0.6 # m: ... where, flat, the back leg would hold the pelvis lower than this
  close_lean_pitch: 0.15 # rad: pelvis pitched forward ...
  close_lean_waist: 0.3  # rad: ... and the waist bent: the trunk leans forward (O)
  close_crouch_height: 0.72 # m: a pelvis the wide stance left lower (0.5 m) rises to this above
  close_rise_time: 0.5   # s: the ankles, in this time: a slight crouch (from a deep one
                         # crouch-to-stand loses its balance at once)
