# Kneel-to-crouch (§4.2.7 of The Virtual Stuntman): the robot starts kneeling on its knees and
# tucked toes, pelvis tipped 0.4 rad forward (thighs -1.0, knees 2.6: 0.37 rad from the
# paper's kneeling q0) and rises to a crouch on its feet by itself (an autonomous controller);
# crouch_to_stand then stands it up and balance holds it.
#   stuntman run assets/scenes/robot_kneel_to_crouch.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 14, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [0, 0.399, 0]
    rotation: [0, 0, -0.4]
    pose: {waist.flex: -0.2, hip_l.flex: -1.0, hip_r.flex: -1.0, knee_l.flex: 2.6, knee_r.flex: 2.6,
           ankle_l.flex: 0.4, ankle_r.flex: 0.4, shoulder_l.flex: 0.2, shoulder_r.flex: 0.2}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000): with the default 300
  # the contact points chatter on touchdown.
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      # Leaning 0.4 rad counts as lying for the default controller here: it stays relaxed for the
      # few milliseconds before the first contacts exist and kneel_to_crouch can bid.
      - {type: default, conditions: ../controllers/default.yaml, params: {lying_slant: 0.35}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
      - {type: kneel_to_crouch, conditions: ../controllers/robot/kneel_to_crouch.yaml, params: {}}
