# Sit-to-crouch (§4.2.3 of The Virtual Stuntman) in its sequence (§5.1): the robot balances in
# front of a 40 cm chair, sits down on it when told `sit` (stand_to_sit), and when told `lean`
# leans forward from the seat the stand_to_sit controller left it on, lifts its hips off the seat
# into a balanced crouch over its feet (sit_to_crouch), from which crouch_to_stand raises it and
# hands over to the balance controller. Unlike robot_sequence.yaml there is no `collision`
# actuator: with self-collision the abdomen meets the thighs during the lean, the centre of mass
# stops over the ankles and sit_to_crouch times out there (open).
#   stuntman run assets/scenes/robot_sit_to_crouch.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 9, seed: 1}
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
      - {type: sit_to_crouch, conditions: ../controllers/robot/sit_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
timeline:
  - {at: 1.0, do: "sit"}
  - {at: 4.0, do: "lean"}
