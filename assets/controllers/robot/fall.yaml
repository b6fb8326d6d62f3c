# The fall controller of The Virtual Stuntman, §4.2.2, for the 16-DOF robot: direction-aware,
# the arms reach toward the ground and absorb the impact; three poses, brace, absorb and rest,
# with time and sensor transitions (code: actuators/controllers/robot/fall/).
description: a protective fall forward or backward, arms toward the fall (§4.2.2)
priority: 3              # below protective_step (8): step first, then fall (§4.2.9)
autonomous: true
on_success: end
# P (§4.2.2): ċ_v < 0.3 m/s; projection(c) ∉ S; hip and hands not on the ground. Ours: moving
# faster than O's 0.3 m/s (else O holds at once: a COM that merely rests outside S, as before the
# first contacts at t = 0, is no fall), still upright. Not "feet on the ground" (as the paper):
# a ball with excessive force (§5.1) lifts the feet within 5 ms of the balance failing, before
# the COM leaves S, and with that condition nobody bid until the robot lay on the floor (the
# sequence sweep: 2-5 of 20 runs).
preconditions:
  - com.vertical_velocity < 0.3
  - not com.in_support
  - not contact.hip
  - not contact.hands
  - com.speed > 0.3
  - up.y > 0.5
# E (§4.2.2): forward: face down v^f_y < 0.1; backward: v^f_y > −0.1; contact within 3 s.
expected:
  - "fall.forward: facing.y < 0.1"
  - "not fall.forward: facing.y > -0.1"
  - time < 3 or fall.touched
# O (§4.2.2): |ċ| < 0.3 m/s, or head on the ground.
postconditions:
  - com.speed < 0.3 or contact.head

params:
  reach_shoulder: 1.6    # rad, forward fall: arms forward
  back_shoulder: 0.8     # rad, backward fall: arms behind (the limit is 0.87)
  absorb_stiffness: 0.5  # × the model's arm gains at impact
