# The double-stance-to-crouch controller of The Virtual Stuntman, §4.2.11, for the 16-DOF robot:
# COM above the front foot, then the back leg brought to a symmetric position (code:
# actuators/controllers/robot/double_stance_to_crouch/: phases shift, gather, settle).
description: from a double stance to a symmetric crouch (§4.2.11)
priority: 7              # above crouch_to_stand (6): legs apart are gathered first
autonomous: true
on_success: end
preconditions:
  - facing.y > -0.7
  - up.y > 0.7
  - com.speed < 1.0
  - not contact.hip
  - not contact.hands
  - contact.feet
  - legs.asymmetry > 0.2
  - com.in_support
  - contact.both_feet    # ours: a double stance (one foot down at a touchdown's bounce: E's S flickered
                         # out 15-40 ms in, 3-4 % of the sweep's starts)
expected:
  - not contact.hip
  - not contact.hands
  - contact.feet
  - up.y > 0.7
  - com.in_support
  - "phase == shift: legs.asymmetry > 0.1"   # ours: the gather ends the asymmetry on purpose
  - time < 6
postconditions:
  - com.speed < 0.1
  - com.in_support
  - not contact.hip
  - not contact.hands
  - contact.both_feet
  - legs.asymmetry <= 0.1
  - up.y > 0.7
  - phase == settle      # ours: the back foot is down and the legs under the pelvis ...
  - phase.time > 0.5     # ... for a while (the landing settles)
  - com.in_shrunk_support  # ours: well inside S, for crouch-to-stand to take over

params:
  over: -0.1             # m: the pelvis behind the front ankle; the trunk leans forward over it
  settle_over: -0.03     # m: settled, the pelvis just behind the mean ankle
  settle_time: 0.4       # s: the landed back leg and the pelvis blend to the symmetric crouch
                         # (a jump of the stiff targets as the foot lands kicks the body off S)
  heel_raise: 0.4        # rad: in the shift the back heel rises (the foot pivots on its toe) when
                         # the back leg cannot reach flat: stances up to ~0.85 m are gathered
  raise_below: 0.6       # m: ... but only in stances where, flat, it would hold the pelvis lower
                         # than this above the back ankle (~0.65 m apart; a narrower stance is
                         # gathered flat: a raised heel unloads the back foot too early)
  lean_pitch: 0.15       # rad: pelvis pitched forward ...
  lean_waist: 0.3        # rad: ... and the waist bent: the COM over the front foot with the back
                         # leg less stretched (the pelvis higher), and a crouch that does not
                         # rock back onto the heels (stances of 0.6-0.7 m after a protective step)
  com_offset: 0.03       # m: the COM target ahead of the ankle(s)
  shift_time: 2.5        # s
  swing_time: 0.8        # s
  leg_stiffness: 2.0     # × the model's hip and knee gains
  com_stiffness: 1500    # N*m/m
  com_damping: 400       # N*m*s/m
