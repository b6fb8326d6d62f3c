# The walk controller (§4.2.12) on the 16-DOF robot: the robot balances, is told `walk 4` at 1 s
# and takes four slow, statically balanced steps, ending in double stance; the controllers that
# bid after it gather the feet and stand up (§5.1).
#   stuntman run assets/scenes/robot_walk.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 26, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    default: default
    controllers:
      - {type: walk, conditions: ../controllers/robot/walk.yaml, params: {}}
      - {type: double_stance_to_crouch, conditions: ../controllers/robot/double_stance_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
timeline:
  - {at: 1.0, do: "walk 4"}
