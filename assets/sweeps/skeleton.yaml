# The robustness sweep of the skeleton's controllers (issue 16; docs/robustness.md): seeded random
# starts (joint noise on every DOF, root velocity noise) with pushes from a direction uniform over
# the circle ({ground A..B}: a horizontal force of uniform size and heading), at three frictions.
#   stuntman sweep assets/sweeps/skeleton.yaml --jobs 2 --markdown skeleton_table.md
# Row keys: assets/sweeps/robot.yaml.
runs: 100
seed: 1
frictions: [0.4, 0.6, 1.0]
speed_scene: ../scenes/skeleton_balance.yaml   # the real-time factor: this scene, unperturbed
rows:
  # Balance (§4.2.1): a push of 0-15 N*s at the pelvis from any side at 1-2 s; the controller must
  # keep the stance to the end, never failing its E (= P).
  - name: balance
    scene: ../scenes/skeleton_balance.yaml
    controller: balance
    system: skeleton
    success: holds
    duration: 4
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: "{1.0..2.0}", do: "push pelvis {ground 0..3000} 0.005"}
  # Fall (§4.2.2): 80-150 N*s in one control step from any side at 0.9-1.1 s (any time within the
  # control step); O (|ċ| < 0.3 m/s or the head down) within E's 3 s, no failure.
  - name: fall
    scene: ../scenes/skeleton_fall.yaml
    controller: skeleton_fall
    system: skeleton
    duration: 5
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: "{0.9..1.1}", do: "push pelvis {ground 16000..30000} 0.005"}
  # Roll-over (§4.2.5): lying on the back with every joint perturbed by ±0.2 rad and the root by
  # ±0.05 m/s; the controller bids once the COM is still and must reach O (face down, still) within
  # its E, no failure.
  - name: roll_over
    scene: ../scenes/skeleton_roll_over.yaml
    controller: roll_over
    system: skeleton
    duration: 10
    joint_noise: 0.2
    velocity_noise: 0.05
  # Prone-to-crouch (§4.2.6): lying face down, arms a little out, every joint perturbed by ±0.2 rad
  # and the root by ±0.05 m/s; the controller bids once the COM is still (P) and must reach O (a
  # crouch crouch-to-stand takes) within its E (15 s), no failure.
  - name: prone_to_crouch
    scene: ../scenes/skeleton_prone_to_crouch.yaml
    controller: prone_to_crouch
    system: skeleton
    duration: 22
    joint_noise: 0.2
    velocity_noise: 0.05
  # Crouch-to-stand (§4.2.10, 3D): from the crouch of its scene, every joint perturbed by ±0.05
  # rad and the root by ±0.03 m/s, pushed at the thorax from any side (0-25 N for 0.2 s, up to
  # 5 N*s) at 0.3-1.5 s; O within E, no failure.
  - name: crouch_to_stand
    scene: ../scenes/skeleton_crouch_to_stand.yaml
    controller: crouch_to_stand
    system: skeleton
    duration: 6
    joint_noise: 0.05
    velocity_noise: 0.03
    events:
      - {at: "{0.3..1.5}", do: "push thorax {ground 0..25} 0.2"}
  # lie_flat: the sequence scene pushed over from standing (as the sequence row); the body lands on
  # its side in a few runs in a hundred, so 500 runs, the others reported outside P.
  - name: lie_flat
    scene: ../scenes/skeleton_sequence.yaml
    controller: lie_flat
    system: skeleton
    duration: 8
    runs: 500
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: 1.0, do: "push pelvis {ground 16000..30000} 0.005"}
  # --- the Fig. 1 sequence (§5.2): balancing, one push of 80-150 N*s at the pelvis from a direction
  # uniform over the circle at 1 s (the scene's three pushes dropped); success = every stint in
  # order, each ending by its O: a fall that lands face down skips the roll-over (entries with ?
  # may be missing; default stints under 0.5 s are not counted).
  - name: sequence
    scene: ../scenes/skeleton_sequence.yaml
    controller: prone_to_crouch
    system: skeleton
    success: order
    duration: 30
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: 1.0, do: "push pelvis {ground 16000..30000} 0.005"}
    order: [balance, skeleton_fall, "default?", "lie_flat?", "default?", "roll_over?", "default?", "lie_flat?", "default?",
            prone_to_crouch, crouch_to_stand, balance]
