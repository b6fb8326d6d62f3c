# The skeleton's fall controller (§4.2.2): the balancing skeleton is pushed at 1 s by 100 N*s
# within one control step, backward (the paper's Fig. 1); the balance fails, the fall controller
# computes the direction and reaches the arms toward it, the hands take the impact before the
# head, and the skeleton comes to rest (O: |ċ| < 0.3 m/s or the head on the ground). Any other
# direction: `push pelvis FX 0 FZ 0.005` (the scenario test pushes from 8).
#   stuntman run assets/scenes/skeleton_fall.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 5, seed: 1}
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
  - {at: 1.0, do: "push pelvis -20000 0 0 0.005"}  # backward, 100 N*s in one control step
