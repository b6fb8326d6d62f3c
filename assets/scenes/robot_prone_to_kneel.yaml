# Prone-to-kneel (§4.2.6 of The Virtual Stuntman, Fig. 9): the robot lies face down; once still,
# the autonomous prone_to_kneel controller brings it onto its knees, from which kneel_to_crouch
# and crouch_to_stand take over.
#   stuntman run assets/scenes/robot_prone_to_kneel.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 16, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [0, 0.11, 0]
    rotation: [0, 0, -1.5708]   # face down, head towards +x
    pose: {ankle_l.flex: -0.5, ankle_r.flex: -0.5}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000).
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.6, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
      - {type: prone_to_kneel, conditions: ../controllers/robot/prone_to_kneel.yaml, params: {}}
      # The kneel it ends in is kneel_to_crouch's start (§5.1): it takes over.
      - {type: kneel_to_crouch, conditions: ../controllers/robot/kneel_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
