# The crouch-to-stand controller (§4.2.10) on the 16-DOF robot: the robot starts in a balanced
# crouch (knees 1.2 rad, hips −1.45, pelvis pitched 0.6 rad forward, feet flat), the controller
# raises it to an upright stance and hands over to the balance controller.
#   stuntman run assets/scenes/robot_crouch_to_stand.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 6, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [-0.1795, 0.7782, 0]     # the soles on y = 0 (ankles at x = 0)
    rotation: [0, 0, -0.6]
    pose: {hip_l.flex: -1.45, hip_r.flex: -1.45, knee_l.flex: 1.2, knee_r.flex: 1.2,
           ankle_l.flex: 0.35, ankle_r.flex: 0.35, waist.flex: 0.45}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8}
  - name: supervisor
    type: supervisor
    systems: [robot]
    default: default
    controllers:
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      # Loose at t = 0, before contacts exist and any controller can bid: a stiff default would
      # kick the ankles to their rest angle and rock the feet.
      - {type: default, conditions: ../controllers/default.yaml, params: {upright_stiffness: 0.05, arm_stiffness: 0.05}}
