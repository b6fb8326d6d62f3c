# The skeleton's Fig. 1 sequence (§5.2 of The Virtual Stuntman), all autonomous: the skeleton
# balances; the user pushes it backwards (100 N*s at the pelvis); fall (the arms take the impact),
# default (to rest on the back), roll-over (onto the front), prone-to-crouch, crouch-to-stand and
# balance again. Then (§1: "a subsequent disturbance will elicit similar though by no means
# identical autonomous behavior") a push from its right side at 23 s — it falls sideways onto its
# front and rises from there, without the roll — and one from behind at 48 s: it falls forward onto
# its hands and rises again.
#   stuntman run assets/scenes/skeleton_sequence.yaml        (or `stuntman view` the same file)
world: {timestep: 0.0005, control_step: 0.005, duration: 72, seed: 1}
systems:
  - {name: skeleton, type: articulated, model: ../models/skeleton.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [skeleton], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [skeleton], friction: 0.6, damping: 1000}
  - {name: push, type: push, systems: [skeleton]}
  - name: supervisor
    type: supervisor
    systems: [skeleton]
    default: default
    controllers:
      - {type: skeleton_fall, conditions: ../controllers/skeleton/fall.yaml, params: {}}
      - {type: pose, name: roll_over, conditions: ../controllers/skeleton/roll_over.yaml}
      - {type: pose, name: lie_flat, conditions: ../controllers/skeleton/lie_flat.yaml}
      - {type: skeleton_prone_to_crouch, name: prone_to_crouch, conditions: ../controllers/skeleton/prone_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/skeleton/crouch_to_stand.yaml, params: {}}
      - {type: balance, conditions: ../controllers/skeleton/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/skeleton/default.yaml, params: {}}
timeline:
  - {at: 1.0, do: "push pelvis -20000 0 0 0.005"}  # backwards, 100 N*s in one control step
  - {at: 23.0, do: "push pelvis 0 0 -20000 0.005"}  # from its right side, 100 N*s
  - {at: 48.0, do: "push pelvis 20000 0 0 0.005"}   # from behind, 100 N*s
