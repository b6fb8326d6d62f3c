# Roll-over (§4.2.5 of The Virtual Stuntman; the fourth frame of Fig. 1): the skeleton lies on its
# back; once still, the autonomous roll_over controller (a pose machine in
# assets/controllers/skeleton/roll_over.yaml) rolls it onto its front, extended, no limb crossed.
#   stuntman run assets/scenes/skeleton_roll_over.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 10, seed: 1}
systems:
  - name: skeleton
    type: articulated
    model: ../models/skeleton.yaml
    position: [0, 0.12, 0]
    rotation: [0, 0, 1.5708]    # face up, head towards -x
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
      - {type: pose, name: roll_over, conditions: ../controllers/skeleton/roll_over.yaml}
      - {type: default, conditions: ../controllers/skeleton/default.yaml, params: {}}
