# The double-stance-to-crouch controller (§4.2.11) on the 16-DOF robot: the robot starts in a
# split stance (left foot 0.22 m ahead, right foot 0.22 m behind: legs.asymmetry = 0.5 rad); the
# controller shifts the COM over the front foot, brings the back foot beside it and ends in a
# symmetric crouch; crouch-to-stand and balance follow (§5.1).
#   stuntman run assets/scenes/robot_double_stance_to_crouch.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 9, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [0, 0.9255, 0]     # the soles on y = 0
    pose: {hip_l.flex: -0.3, knee_l.flex: 0.1, ankle_l.flex: -0.2,
           hip_r.flex: 0.2, knee_r.flex: 0.1, ankle_r.flex: 0.3}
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
      - {type: double_stance_to_crouch, conditions: ../controllers/robot/double_stance_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      # Loose at t = 0, before contacts exist and any controller can bid.
      - {type: default, conditions: ../controllers/default.yaml, params: {upright_stiffness: 0.05, arm_stiffness: 0.05}}
