# Supine-to-kneel (§4.2.4 of The Virtual Stuntman, 2D; frames 12-16 of Fig. 15): the robot lies on
# its back; once still, the autonomous supine_to_kneel controller rocks it up to a kneel, from which
# kneel_to_crouch and crouch_to_stand take over.
#   stuntman run assets/scenes/robot_supine_to_kneel.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 18, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [0, 0.11, 0]
    rotation: [0, 0, 1.5708]    # face up, head towards -x
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000); friction 0.6 (§4.2.4).
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.6, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
      - {type: supine_to_kneel, conditions: ../controllers/robot/supine_to_kneel.yaml, params: {}}
      # The kneel it ends in is kneel_to_crouch's start (§5.1): it takes over.
      - {type: kneel_to_crouch, conditions: ../controllers/robot/kneel_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
