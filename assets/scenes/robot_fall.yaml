# The fall controller (§4.2.2) on the 16-DOF robot: the balancing robot is pushed forward at 1 s
# by 120 N*s within one control step: at the bid |ċ| is beyond the protective step's P (< 1 m/s);
# the balance controller fails, the fall controller wins the bid, the arms reach forward and take
# the impact, the robot comes to rest (O: |ċ| < 0.3 m/s or the head on the ground). Backward: `push pelvis -24000 0 0 0.005`.
#   stuntman run assets/scenes/robot_fall.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 5, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - {name: push, type: push, systems: [robot]}
  - name: supervisor
    type: supervisor
    systems: [robot]
    default: default
    controllers:
      - {type: protective_step, conditions: ../controllers/robot/protective_step.yaml, params: {}}
      - {type: fall, conditions: ../controllers/robot/fall.yaml, params: {}}
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
timeline:
  - {at: 1.0, do: "push pelvis 24000 0 0 0.005"}  # forward, 120 N*s in one control step
