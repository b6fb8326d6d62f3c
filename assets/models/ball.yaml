# A thrown ball: a rigid solid sphere on a free root (the prop of `throw`, actuators/ball).
# Format: docs/model_format.md. 2 kg, radius 0.1 m: a small medicine ball. Solid-sphere inertia
# I = 2/5 m r^2 = 0.008 kg m^2. No contact points: ground_contact uses the sphere itself
# (shapes: auto), the collision actuator the same sphere.
name: ball
bodies:
  - name: ball
    mass: 2.0
    inertia: [0.008, 0.008, 0.008]
    collision:
      - {type: sphere, radius: 0.1}
    visual:
      - {type: sphere, radius: 0.1}
joints:
  - {name: root, type: free, child: ball}
