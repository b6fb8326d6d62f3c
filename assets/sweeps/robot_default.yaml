# The default controller (§4.1) alone, for `stuntman sweep`: the robot is dropped onto its back
# (the state the plunge leaves it in, frames 10-12 of Fig. 15) and the default controller must
# relax it into its lying pose and let it come to rest. The supervisor holds only the default
# controller, so nothing else bids. A copy of ../scenes/robot_supine_to_kneel.yaml.
#   stuntman run assets/sweeps/robot_default.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 4, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [0, 0.13, 0]
    rotation: [0, 0, 1.5708]    # face up, head towards -x
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.6, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    default: default
    controllers:
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
