# The robustness sweep of issue 8 (docs/robustness.md): for each controller of the 16-DOF robot,
# seeded random starts inside its pre-condition region P with random pushes, at three ground
# frictions.   stuntman sweep assets/sweeps/robot.yaml --markdown robustness_table.md
#
# Per row: `scene` (relative to this file), `controller` (must succeed), `success` (succeeded |
# holds | rest | order; see apps/stuntman/sweep_command.cpp), `duration` (s, else the scene's),
# `joint_noise` (rad, uniform ± on every joint), `velocity_noise` (m/s, ± on the root's x and y),
# `angular_noise` (rad/s), `drop` (timeline verbs removed from the scene), `replace` (scene
# commands -> templates, at their scene time), `events` (added; in templates {a..b} is a uniform
# number, {x|y} a choice), `runs` (caps the sweep's runs for expensive rows).
runs: 100
seed: 1
frictions: [0.4, 0.6, 1.0]
speed_scene: ../scenes/robot_sequence.yaml   # the real-time factor: this scene, unperturbed
rows:
  # --- autonomous controllers ---
  # Balance (§4.2.1): a push within the ankle strategy (|impulse| <= 12 N*s, balance_demo.yaml) at
  # 1-2 s; the controller must keep the stance to the end, never failing its E (= P).
  - name: balance
    scene: ../scenes/balance_demo.yaml
    controller: balance
    success: holds
    duration: 4
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push, stand, goal]
    events:
      - {at: "{1.0..2.0}", do: "push thorax {-60..60} 0 0 0.2"}
  # Protective step (§4.2.9): the push range of tests/actuators/controllers/robot/protective_step/
  # (30-90 N*s forward, 30-90 N*s backward, on the thorax over 0.2 s).
  - name: protective_step_forward
    scene: ../scenes/robot_protective_step.yaml
    controller: protective_step
    duration: 9            # the forward step closes the stance: O comes up to ~6.5 s into the run
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: "{0.9..1.1}", do: "push thorax {150..450} 0 0 0.2"}
  - name: protective_step_backward
    scene: ../scenes/robot_protective_step.yaml
    controller: protective_step
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: "{0.9..1.1}", do: "push thorax {-450..-150} 0 0 0.2"}
  # Fall (§4.2.2): 100-140 N*s in one control step, forward or backward (robot_fall.yaml: 120).
  - name: fall
    scene: ../scenes/robot_fall.yaml
    controller: fall
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [push]
    events:
      - {at: 1.0, do: "push pelvis {+|-}{20000..28000} 0 0 0.005"}   # at a control step: one bid after the whole impulse
  # Crouch to stand (§4.2.10) from the crouch of its scene, with a push during the rise.
  - name: crouch_to_stand
    scene: ../scenes/robot_crouch_to_stand.yaml
    controller: crouch_to_stand
    joint_noise: 0.03
    velocity_noise: 0.03
    events:
      - {at: "{0.3..1.5}", do: "push thorax {-25..25} 0 0 0.2"}
  # Double stance to crouch (§4.2.11) from the split stance of its scene, with a push.
  - name: double_stance_to_crouch
    scene: ../scenes/robot_double_stance_to_crouch.yaml
    controller: double_stance_to_crouch
    joint_noise: 0.02
    velocity_noise: 0.03
    events:
      - {at: "{0.3..1.5}", do: "push thorax {-25..25} 0 0 0.2"}
  # Kneel to crouch (§4.2.7) from the kneel of its scene, with a push.
  - name: kneel_to_crouch
    scene: ../scenes/robot_kneel_to_crouch.yaml
    controller: kneel_to_crouch
    joint_noise: 0.03
    velocity_noise: 0.03
    events:
      - {at: "{0.3..1.5}", do: "push thorax {-25..25} 0 0 0.2"}
  # The default controller (§4.1): dropped on its back with random joints and velocity, the
  # robot must lie relaxed and at rest (every |v_i| < 0.1) after 4 s.
  - name: default
    scene: robot_default.yaml
    controller: default
    success: rest
    rest_speed: 0.1
    joint_noise: 0.1
    velocity_noise: 0.3
    angular_noise: 0.3
  # Supine and prone to kneel (§4.2.4-6), lying on the back / the face with random joints.
  - name: supine_to_kneel
    scene: ../scenes/robot_supine_to_kneel.yaml
    controller: supine_to_kneel
    joint_noise: 0.05
    velocity_noise: 0.05
  - name: prone_to_kneel
    scene: ../scenes/robot_prone_to_kneel.yaml
    controller: prone_to_kneel
    joint_noise: 0.05
    velocity_noise: 0.05
  # --- voluntary controllers (their command is in the scene's timeline) ---
  - name: stand_to_sit
    scene: ../scenes/robot_stand_to_sit.yaml
    controller: stand_to_sit
    runs: 50
    joint_noise: 0.02
    velocity_noise: 0.03
    events:
      - {at: "{1.2..2.5}", do: "push thorax {-20..20} 0 0 0.2"}
  - name: sit_to_crouch
    scene: ../scenes/robot_sit_to_crouch.yaml
    controller: sit_to_crouch
    runs: 50
    joint_noise: 0.02
    velocity_noise: 0.03
    events:
      - {at: "{4.2..5.0}", do: "push thorax {-20..20} 0 0 0.2"}
  - name: walk
    scene: ../scenes/robot_walk.yaml
    controller: walk
    duration: 20
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [walk]
    events:
      - {at: 1.0, do: "walk 3"}
      - {at: "{2.0..8.0}", do: "push thorax {-20..20} 0 0 0.2"}
  - name: plunge
    scene: ../scenes/robot_plunge.yaml
    controller: plunge
    runs: 50
    joint_noise: 0.02
    velocity_noise: 0.03
    drop: [dive]
    events:
      - {at: 1.0, do: "dive {30..50}"}
  # --- the whole sequence (§5.1, Fig. 15): the three balls' speeds randomized (2 kg; the first two
  # within the protective step's range, the last beyond it); success = the transitions of
  # tests/actuators/controllers/robot/sequence/sequence_test.cpp, in order, up to the final fall.
  - name: sequence
    scene: ../scenes/robot_sequence.yaml
    controller: fall
    success: order
    runs: 20
    joint_noise: 0.02
    velocity_noise: 0.03
    replace:   # at the scene's own times
      "throw head 14 from front": "throw head {10..18} from front"   # the protective step's band (docs/controllers.md)
      "throw head 14 from back": "throw head {11..18} from back"
      "throw head 40 from front": "throw head {40..50} from front"   # beyond its P (c̈ > 40 m/s²)
    order: [balance, stand_to_sit, sit_to_crouch, crouch_to_stand, balance, walk, double_stance_to_crouch,
            crouch_to_stand, balance, plunge, default, supine_to_kneel, kneel_to_crouch, crouch_to_stand, balance,
            protective_step, double_stance_to_crouch, crouch_to_stand, balance, protective_step, crouch_to_stand,
            balance, fall]
