# The robot sequence of The Virtual Stuntman (Faloutsos et al. 2001, §5.1, Fig. 15): thirteen
# controllers composed by one supervisor. The robot balances on a platform in front of a 40 cm
# seat; it sits (`sit`), leans into a crouch (`lean`) from which crouch-to-stand and balance take
# over, walks five steps to the top of the stairs (`walk 5`), gathers its feet (double stance to
# crouch, crouch to stand, balance), dives down the stairs (`dive`), rolls and comes to rest under
# the default controller, rises to a kneel (supine to kneel), to a crouch and to its feet, then
# takes a ball at the head from the front (a backward protective step), one from behind (a forward
# protective step), and one thrown with excessive force from the front (a fall).
#   stuntman run assets/scenes/robot_sequence.yaml
# The expected order of the supervisor's transitions is checked by
# tests/actuators/controllers/robot/sequence/sequence_test.cpp.
world: {timestep: 0.0005, control_step: 0.005, duration: 96, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml, position: [0, 0.954, 0]}
  - {name: ball, type: articulated, model: ../models/ball.yaml, position: [-20, 0.5, -3]}
geometries:
  # The floor, 0.85 m below the platform, and the flight of four steps from the floor up to it:
  # the flight runs count × run = 1.0 m from its foot at x = 2.8 up to the platform edge at x = 1.8
  # (no gap between them: a 0.4 m slot there caught a short dive head first), its top tread level
  # with the platform.
  - {name: floor, type: plane, point: [0, -0.85, 0]}
  - {name: platform, type: box, center: [-0.5, -0.425, 0], size: [4.6, 0.85, 1.2]}
  - {name: stairs, type: stairs, position: [2.8, -0.85, 0], direction: [-1, 0, 0], rise: 0.2125, run: 0.25, count: 4, width: 1.2}
  # The seat: 40 cm, its front edge just behind the robot's calves.
  - {name: seat, type: box, center: [-0.32, 0.2, 0], size: [0.4, 0.4, 0.6]}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
  - {name: ball_sim, type: featherstone, systems: [ball], sleep_time: 0.5}   # layered (§5.3); parked, it sleeps (docs/contact.md)
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000).
  - {name: contact, type: ground_contact, friction: 0.8, damping: 1000, friction_damping: 1000}
  # A planar robot's limbs move in parallel planes (their depth offsets), so they do not collide
  # with each other; the collision actuator is here for the balls and the robot.
  - {name: collision, type: collision, self_collision: false}
  - {name: launcher, type: ball_launcher, ball: ball, park_after: 4}   # 4 s after a throw the ball is put back where it was (it has no rolling resistance: it would roll on to the end)
  - name: supervisor
    type: supervisor
    systems: [robot]
    not_ground: [seat]
    default: default
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {tumble_rate: 1.5, tumble_stiffness: 1.0, tumble_pose: {thigh: -2.0, knee: 2.5, waist: 1.1, back: 0.5, neck: 1.0, shoulder: -2.5, elbow: 1.8}, open_angle: 3.5, open_stiffness: 0.5, open_pose: {thigh: -0.2, knee: 0.2, waist: 0.2, neck: 0.5, shoulder: -0.5, elbow: 0.3}}}   # the roll after `dive`: curl while turning fast, open out past head-down (open_angle, rad) to land on the back
      - {type: stand_to_sit, conditions: ../controllers/robot/stand_to_sit.yaml, params: {}}
      - {type: sit_to_crouch, conditions: ../controllers/robot/sit_to_crouch.yaml, params: {}}
      - {type: crouch_to_stand, conditions: ../controllers/robot/crouch_to_stand.yaml, params: {}}
      - {type: walk, conditions: ../controllers/robot/walk.yaml, params: {}}
      - {type: double_stance_to_crouch, conditions: ../controllers/robot/double_stance_to_crouch.yaml, params: {}}
      - {type: plunge, conditions: ../controllers/robot/plunge.yaml, params: {}}
      - {type: supine_to_kneel, conditions: ../controllers/robot/supine_to_kneel.yaml, params: {}}
      - {type: prone_to_kneel, conditions: ../controllers/robot/prone_to_kneel.yaml, params: {}}
      - {type: kneel_to_crouch, conditions: ../controllers/robot/kneel_to_crouch.yaml, params: {}}
      - {type: protective_step, conditions: ../controllers/robot/protective_step.yaml, params: {}}
      - {type: fall, conditions: ../controllers/robot/fall.yaml, params: {}}
timeline:
  - {at: 1.0, do: "sit"}
  - {at: 4.0, do: "lean"}
  - {at: 9.0, do: "walk 5"}
  - {at: 40.0, do: "dive 30"}   # 30° above the horizontal: at the default 40° the roll left the robot
                                 # 0.81-0.87 m from the stairs, where supine-to-kneel's hands land on the
                                 # first step (3 of 20 sweep runs at μ 0.6); 30° and 50°: none in 40
  - {at: 62.0, do: "throw head 14 from front"}   # a backward protective step (10-18 m/s work)
  - {at: 75.0, do: "throw head 14 from back"}    # a forward protective step (11-18 m/s work)
  - {at: 88.0, do: "throw head 40 from front"}   # excessive: c̈ beyond the protective step's P: a fall
