# The crouch-to-stand controller of The Virtual Stuntman, §4.2.10, for the 16-DOF robot
# (assets/models/robot.yaml): from a balanced crouch to an upright stance by continuous control
# (code: actuators/controllers/crouch_to_stand/). It takes over after sit-to-crouch,
# kneel-to-crouch, double-stance-to-crouch and a forward protective step (§5.1).
description: rise from a balanced crouch to an upright stance (§4.2.10)
priority: 6              # autonomous; above balance (5), which cannot bid in a crouch anyway
autonomous: true
goals: [{word: rise, help: "stand up from a crouch"}]
on_success: end          # the balance controller takes over (§5.1)

# P (§4.2.10). The paper's "Facing vector: v_y^u > −0.6" is read as v^f_y > −0.6. Posture "not
# too straightened": (1/n) Σ |q_i| > 0.3 rad over waist, thighs, knees (n = 5 DOFs).
preconditions:
  - facing.y > -0.6
  - up.y > 0.7
  - com.speed < 1.0
  - not contact.hip
  - not contact.hands
  - contact.feet
  - posture(waist, thigh, knee) > 0.3
  - com.in_support

# E (§4.2.10): contacts, uprightness and balance hold; not straightened past 0.03 rad; and
# (ours) the rise ends within 8 s.
expected:
  - not contact.hip
  - not contact.hands
  - contact.feet
  - up.y > 0.7
  - com.in_support
  - posture(waist, thigh, knee) > 0.03
  - time < 8

# O (§4.2.10): still, balanced, on the feet, straightened (≤ 0.3 rad); ours: the rise is over
# (phase settle), so that the balance controller's upright P (< 0.1 rad) holds at the hand-over.
postconditions:
  - phase == settle
  - com.speed < 0.1
  - com.in_support
  - not contact.hip
  - not contact.hands
  - contact.feet
  - posture(waist, thigh, knee) <= 0.3

params:
  rise_rate: 0.9         # rad/s of the largest joint angle
  min_duration: 1.2      # s
  com_offset: 0.07       # m ahead of the ankles: the middle of the feet
  cop_margin: 0.015      # m: the ankle strategy's torque stays what each foot holds flat, its centre of
                         # pressure 1.5 cm inside heel and toe (planar_biped.hpp: past it the toes or a
                         # heel rose and S shrank to the other end). 100 runs at μ 0.4/0.6/1.0:
                         # unclamped 98/98/97 %, 0.01-0.02 100/100/99 %, 0.03 98/98/97 %
  com_stiffness: 500     # N*m/m (≈ 0.6 m g: total ankle stiffness ≈ 1.6 m g h, biomechanics-and-control.md §4c)
  com_damping: 250       # N*m*s/m
  hip_gain: 2.0          # rad/m
  hip_damping: 0.5       # rad*s/m
  # Ours (beyond the paper): over the first handover_time every joint's torque blends from the
  # previous controller's last command (frozen) to this controller's laws. Switching at once
  # (the ankles to kp = 0 and a COM law, the hips from a torso law to PD, every other target to
  # rest) steps the joint torques; the light feet pitch and S can shrink under c in one control
  # step. 0 switches at once.
  handover_time: 0.3     # s
