# Stand-to-sit (§4.2.3 of The Virtual Stuntman): the robot balances in front of a 40 cm chair and
# sits down on it when told `sit`; the supervisor composes balance, default and stand_to_sit.
#   stuntman run assets/scenes/robot_stand_to_sit.yaml    (the log shows bids, transitions, phases)
world: {timestep: 0.0005, control_step: 0.005, duration: 6, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
  # The chair: a 40 cm box whose front edge is 12 cm behind the ankles (just behind the calves).
  - {name: seat, type: box, center: [-0.32, 0.2, 0], size: [0.4, 0.4, 0.6]}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000): with the default 300
  # the contact points chatter on touchdown.
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    not_ground: [seat]
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
      - {type: stand_to_sit, conditions: ../controllers/robot/stand_to_sit.yaml, params: {}}
timeline:
  - {at: 1.0, do: "sit"}
