# The protective-step controller (§4.2.9) on the 16-DOF robot: the balancing robot is pushed
# forward at 1 s (50 N*s; backward: `push thorax -250 0 0 0.2`); the push is beyond the ankle
# strategy, the balance controller fails and the protective step takes over, steps, stops and
# leans the trunk forward (O). Double-stance-to-crouch then bids (§5.1); from a stance as wide as
# this step's (~0.75 m) it cannot yet shift the COM over the front foot and fails (it gathers
# stances up to ~0.5 m: robot_double_stance_to_crouch.yaml).
#   stuntman run assets/scenes/robot_protective_step.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 6, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m: with the default 300 the feet chatter and S flickers.
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - {name: push, type: push, systems: [robot]}
  - name: supervisor
    type: supervisor
    systems: [robot]
    default: default
    controllers:
      - {type: protective_step, conditions: ../controllers/robot/protective_step.yaml, params: {}}
      - {type: fall, conditions: ../controllers/robot/fall.yaml, params: {}}
      - {type: double_stance_to_crouch, conditions: ../controllers/robot/double_stance_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
timeline:
  - {at: 1.0, do: "push thorax 250 0 0 0.2"}     # forward, 50 N*s
