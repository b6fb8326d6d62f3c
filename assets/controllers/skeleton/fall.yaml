# The fall controller of The Virtual Stuntman, §4.2.2, for the 37-DOF skeleton: it "computes the
# direction of the fall and responds accordingly" — the arms reach toward the ground ahead of the
# fall in any direction (Fig. 6) and absorb the impact; three poses, brace, absorb and rest, with
# time and sensor transitions (code: actuators/controllers/skeleton/fall/).
description: a protective fall in any direction, the arms toward it (§4.2.2)
priority: 3              # below a protective step: step first, then fall (§4.2.9)
autonomous: true
on_success: end
# P (§4.2.2): ċ_v < 0.3 m/s; projection(c) ∉ S; hip and hands not on the ground. Ours adds, as the
# robot's: moving faster than O's 0.3 m/s (a COM that merely rests outside S is no fall) and
# still upright.
preconditions:
  - com.vertical_velocity < 0.3
  - not com.in_support
  - not contact.hip
  - not contact.hands
  - com.speed > 0.3
  - up.y > 0.5
# E (§4.2.2): falling forward, face down v^f_y < 0.1; backward, face up v^f_y > −0.1 (the facing
# does not reverse); contact with the ground within 3 s. Ours adds: the head does not touch the
# ground before a hand ("its main action is to absorb the shock of the impact using mostly the
# hands").
expected:
  - not fall.head_first
  - "fall.forward: facing.y < 0.1"
  - "fall.backward: facing.y > -0.1"
  - time < 3 or fall.touched
# O (§4.2.2): |ċ| < 0.3 m/s, or the head on the ground.
postconditions:
  - com.speed < 0.3 or contact.head
