# The walk controller of The Virtual Stuntman, §4.2.12, for the 16-DOF robot: `walk N`, a slow,
# statically balanced gait ending in double stance (code: actuators/controllers/robot/walk/: phases
# shift and swing per step, then settle).
description: "walk N: N slow, statically balanced steps (§4.2.12)"
priority: 5
autonomous: false        # voluntary: bids only under the goal `walk N` (§5.1), then 15
goals: [{word: walk, args: [{name: steps, type: integer}], help: "walk N steps"}]
on_success: end
preconditions:
  - facing.y > -0.5
  - up.y > 0.9
  - com.speed < 0.5
  - not contact.hip
  - not contact.hands
  - contact.feet
  - posture(thigh, waist, knee) < 0.1
  - com.in_support
expected:
  - com.speed < 1.0
  - time < 60
  - not contact.hip
  - not contact.hands
  - contact.feet
  - up.y > 0.7
  - com.in_support
postconditions:
  - com.speed < 0.1
  - com.in_support
  - not contact.hip
  - not contact.hands
  - contact.both_feet
  - up.y > 0.7
  - phase == settle      # ours: the N steps are taken ...
  - walk.remaining <= 0
  - phase.time > 0.5     # ... and the feet have settled

params:
  steps: 4               # when `walk` has no number
  step_length: 0.25      # m, ankle to ankle
  com_offset: 0.06       # m: the COM over the middle of the stance foot (heel 5.5 cm behind the ankle)
  cop_margin: 0.01       # m: the ankle strategy's torque stays what each foot holds flat, its centre
                         # of pressure 1 cm inside heel and toe (planar_biped.hpp): past it the
                         # front heel rose in a shift and S shrank to the toes (E com.in_support after a
                         # 4 N*s push, 3 % of the sweep's runs). Sweep, 100 runs: 0.01 and 0.02 100 %
                         # at every friction, 0.03 82 % at 0.4, 0.05 0 % (the heel is 5.5 cm behind the
                         # ankle: no torque left to bring the COM forward)
  shift_time: 2.5        # s per COM shift
  swing_time: 1.2        # s per swing
  com_stiffness: 1500    # N*m/m, ankle strategy
  com_damping: 800       # N*m*s/m: a slow shift, no overshoot
