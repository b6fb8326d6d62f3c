# The crouch-to-stand controller (§4.2.10, 3D) on the 37-DOF skeleton: the skeleton starts in a
# crouch (knees 1.2 rad, hips −1.45, pelvis pitched 0.6 rad forward, ankles 0.35, feet flat, the
# trunk bent 0.75 rad forward at the waist; at the robot's 0.45 the COM sat 5 cm from the heels and
# the sweep row held 94-95 %, at 0.75 99-100 %), the controller
# raises it to an upright stance and hands over to the balance controller.
#   stuntman run assets/scenes/skeleton_crouch_to_stand.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 6, seed: 1}
systems:
  - name: skeleton
    type: articulated
    model: ../models/skeleton.yaml
    position: [-0.1784, 0.7785, 0]     # the soles on y = 0 (ankles at x = 0)
    rotation: [0, 0, -0.6]
    pose: {hip_l.flex: -1.45, hip_r.flex: -1.45, knee_l.flex: 1.2, knee_r.flex: 1.2,
           ankle_l.flex: 0.35, ankle_r.flex: 0.35, waist.flex: 0.75}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [skeleton], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [skeleton], friction: 0.6, damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [skeleton]
    default: default
    controllers:
      - {type: crouch_to_stand, conditions: ../controllers/skeleton/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/skeleton/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/skeleton/default.yaml, params: {upright_stiffness: 0.05, arm_stiffness: 0.05}}
