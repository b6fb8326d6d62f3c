# Issue 6's done-criterion: the 16-DOF robot on the ground, composed by the supervisor from the
# balance (§4.2.1) and default (§4.1) controllers of The Virtual Stuntman. The robot starts on its
# feet with no contacts yet (the default holds), the balance controller wins the first bid with
# contacts and keeps the robot upright for 10 s through two pushes and two goals.
#   stuntman run assets/scenes/balance_demo.yaml     (the log shows bids, transitions, phases)
world: {timestep: 0.0005, control_step: 0.005, duration: 10, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8}
  - {name: push, type: push, systems: [robot]}
  - name: supervisor
    type: supervisor
    systems: [robot]
    default: default
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml}
      - {type: default, conditions: ../controllers/default.yaml}
timeline:
  - {at: 2.0, do: "push thorax 60 0 0 0.2"}     # forward, 12 N*s: the ankles take it
  - {at: 4.0, do: "stand"}                      # the goal names balance: it bids 15, stays active
  - {at: 5.5, do: "push thorax -60 0 0 0.2"}    # backward
  - {at: 7.5, do: "goal none"}
