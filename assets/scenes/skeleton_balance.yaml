# The skeleton balancing (§4.2.1): the ankle strategy, and the hip strategy past the heels or toes
# (assets/controllers/skeleton/balance.yaml), with Perlin gaze; pushed at the pelvis from the front
# by 22.5 N*s (the hip strategy bends the trunk forward: without it the COM leaves over the heels),
# from behind by 20 N*s and from each side by 15 N*s, 3 s apart, it keeps its balance each time.
#   stuntman run assets/scenes/skeleton_balance.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 13, seed: 1}
systems:
  - {name: skeleton, type: articulated, model: ../models/skeleton.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [skeleton], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [skeleton], friction: 0.6, damping: 1000}
  - {name: push, type: push, systems: [skeleton]}
  - name: supervisor
    type: supervisor
    systems: [skeleton]
    default: default
    controllers:
      - {type: skeleton_fall, conditions: ../controllers/skeleton/fall.yaml, params: {}}
      - {type: balance, conditions: ../controllers/skeleton/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/skeleton/default.yaml, params: {}}
timeline:
  - {at: 1.0, do: "push pelvis -4500 0 0 0.005"}   # from the front: backward, 22.5 N*s
  - {at: 4.0, do: "push pelvis 4000 0 0 0.005"}    # from behind, 20 N*s
  - {at: 7.0, do: "push pelvis 0 0 3000 0.005"}    # from the left, 15 N*s
  - {at: 10.0, do: "push pelvis 0 0 -3000 0.005"}  # from the right
