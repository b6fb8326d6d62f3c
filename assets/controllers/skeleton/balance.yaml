# The balance controller of The Virtual Stuntman, §4.2.1, for the 37-DOF skeleton: the same
# `balance` type as the robot's (assets/controllers/balance.yaml) — the ankle strategy about a
# 0.06 rad equilibrium lean, Perlin gaze — plus the hip strategy for larger sway ("bending at the
# waist", §4.2.1): pushed at the pelvis from the front, it holds 22.5 N*s with it and 17.5 N*s
# without (tests/actuators/controllers/skeleton/balance/). The frontal plane is held by the hip
# abduction and ankle inversion servos over the wide double stance (0.28 m across the feet).
description: quiet upright stance by the ankle and hip strategies, with Perlin gaze (§4.2.1)
priority: 5              # below 10: the balance bids under any goal-matching controller (§5.1)
autonomous: true
goals: [stand]           # `stand` raises its bid to 15
on_success: continue     # reaching O does not end the stance: it keeps balancing

# P (§4.2.1): |ċ| < 0.3 m/s; projection(c) ∈ S; upright posture (1/n) Σ |q_i − 0| < 0.1 rad over
# the thighs, knees and waist (n = 5 DOFs); feet on the ground ("both feet must maintain contact
# with the ground at all times").
preconditions:
  - com.speed < 0.3
  - com.in_support
  - posture(thigh, knee, waist) < 0.1
  - contact.both_feet

# E: "The expected performance E is identical to the pre-conditions."
expected: preconditions

# O: |ċ| < 0.05 m/s, otherwise as P.
postconditions:
  - com.speed < 0.05
  - com.in_support
  - posture(thigh, knee, waist) < 0.1
  - contact.both_feet

params:
  hip_gain: 6.0          # rad per m of capture point past the heel or toe margin (the hip strategy)
  equilibrium: 0.06      # rad, §4.2.1
  stiffness: 1.4         # total ankle stiffness / (m g h); 1.2–1.6 (biomechanics-and-control.md §4c)
  damping_ratio: 0.7
  gaze_amplitude: 0.15   # rad, neck pitch (§4f)
  gaze_frequency: 0.3    # Hz
