# The default scene (scripts/run.sh): the 16-DOF robot of The Virtual Stuntman with the controllers
# that work today, composed by its supervisor. Told to `sit`, it sits on the chair behind it
# (stand_to_sit); told to `lean`, it rises into a crouch (sit_to_crouch), stands (crouch_to_stand)
# and balances; told to `walk 3`, it takes three slow steps and gathers its feet
# (double_stance_to_crouch, crouch_to_stand); pushed from behind at 30 s, it takes a protective step
# forward. Gathering the feet after that 0.75 m step does not work yet: the gather fails, a second
# step fails, and the fall controller takes it down with its arms out. The full robot sequence of
# §5.1 (stairs, dive, getting up) is work in progress (issue 8).
#   stuntman run assets/scenes/default.yaml        (or: stuntman view assets/scenes/default.yaml)
world: {timestep: 0.0005, control_step: 0.005, duration: 36, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
  # The chair: a 40 cm box whose front edge is 12 cm behind the ankles.
  - {name: seat, type: box, center: [-0.32, 0.2, 0], size: [0.4, 0.4, 0.6]}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000): with the default 300
  # the feet chatter on touchdown.
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - {name: push, type: push}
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
      - {type: walk, conditions: ../controllers/robot/walk.yaml, params: {}}
      - {type: double_stance_to_crouch, conditions: ../controllers/robot/double_stance_to_crouch.yaml, params: {}}
      - {type: protective_step, conditions: ../controllers/robot/protective_step.yaml, params: {}}
      - {type: fall, conditions: ../controllers/robot/fall.yaml, params: {}}
timeline:
  - {at: 1.0, do: "sit"}
  - {at: 4.0, do: "lean"}
  - {at: 9.0, do: "walk 3"}
  - {at: 30.0, do: "push thorax 250 0 0 0.2"}
