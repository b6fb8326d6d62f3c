# The balance controller of The Virtual Stuntman, §4.2.1, for the 16-DOF robot (assets/models/
# robot.yaml): quiet upright stance by the ankle strategy (an inverted pendulum on the ankles,
# 0.06 rad equilibrium lean), Perlin-noise gaze on the neck. Grammar: docs/controllers.md.
description: quiet upright stance by the ankle strategy, with Perlin gaze (§4.2.1)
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
  equilibrium: 0.06      # rad, §4.2.1
  stiffness: 1.4         # total ankle stiffness / (m g h); 1.2–1.6 (biomechanics-and-control.md §4c)
  damping_ratio: 0.7
  gaze_amplitude: 0.15   # rad, neck pitch (§4f)
  gaze_frequency: 0.3    # Hz
