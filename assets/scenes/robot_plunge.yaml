# Plunge (§4.3.2 of The Virtual Stuntman): the robot balances at the top of a flight of stairs and
# is told `dive 40`: it lunges forward and upward at 40° above the horizontal and the controller
# succeeds when its hands touch the ground (Fig. 13, "Ouch!"); the default controller takes over.
#   stuntman run assets/scenes/robot_plunge.yaml
world: {timestep: 0.0005, control_step: 0.005, duration: 5, seed: 1}
systems:
  - name: robot
    type: articulated
    model: ../models/robot.yaml
    position: [0, 0.954, 0]     # standing on the platform's floor, y = 0
geometries:
  - {name: ground, type: plane, point: [0, -0.85, 0]}
  # Five steps down from the platform edge at x = 0.3 (the flight goes up towards -x).
  - {name: stairs, type: stairs, position: [1.7, -0.85, 0], direction: [-1, 0, 0], rise: 0.17, run: 0.28, count: 5, width: 1.2}
  - {name: platform, type: box, center: [-0.7, -0.425, 0], size: [2.0, 0.85, 1.2]}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  # Contact damping 1000 N*s/m (biomechanics-and-control.md §4d: 300-1000): with the default 300
  # the feet chatter on touchdown and the balance controller loses S at once.
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.8, damping: 1000, friction_damping: 1000}
  - name: supervisor
    type: supervisor
    systems: [robot]
    controllers:
      - {type: balance, conditions: ../controllers/balance.yaml, params: {}}
      - {type: default, conditions: ../controllers/default.yaml, params: {}}
      - {type: plunge, conditions: ../controllers/robot/plunge.yaml, params: {}}
timeline:
  - {at: 1.0, do: "dive 40"}
