# Prone-to-crouch (§4.2.6 of The Virtual Stuntman; Fig. 1, frames 5-9): the skeleton lies face
# down, arms a little out; once still, the autonomous prone_to_crouch controller
# (assets/controllers/skeleton/prone_to_crouch.yaml) pushes up on all fours, rises into a
# downward dog and sinks back into a crouch; crouch-to-stand and balance take it from there.
#   stuntman run assets/scenes/skeleton_prone_to_crouch.yaml      (or `stuntman view` the same file)
world: {timestep: 0.0005, control_step: 0.005, duration: 22, seed: 1}
systems:
  - name: skeleton
    type: articulated
    model: ../models/skeleton.yaml
    position: [0, 0.12, 0]
    rotation: [0, 0, -1.5708]    # face down, head towards +x
    pose: {shoulder_l.abd: 0.3, shoulder_r.abd: 0.3, elbow_l.flex: 0.1, elbow_r.flex: 0.1}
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
      - {type: skeleton_prone_to_crouch, name: prone_to_crouch, conditions: ../controllers/skeleton/prone_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/skeleton/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/skeleton/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/skeleton/default.yaml, params: {}}
