# Contact demo: terrain geometries, loose props and a thrown ball (docs/contact.md).
#   stuntman run assets/scenes/contact_demo.yaml
# The ground contact lists its contacts every step from t = 2.0 s for 5 ms (the timeline's `set`);
# `set contact.log_contacts true` does the same from the console at any time.
world: {timestep: 0.0005, control_step: 0.005, duration: 4}

systems:
  - {name: crate, type: articulated, model: ../models/box.yaml, position: [0, 0.9, 0], rotation: [0.3, 0.2, 0.1]}
  - {name: stair_box, type: articulated, model: ../models/box.yaml, position: [3.625, 0.76, 0]}   # over tread 3
  - {name: ramp_box, type: articulated, model: ../models/box.yaml, position: [-2.2, 0.6, 0], rotation: [0, 0, -0.35]}
  - {name: ball, type: articulated, model: ../models/ball.yaml, position: [0, 3, -3]}

geometries:
  - {name: floor, type: plane}
  - {name: chair, type: box, center: [0, 0.2, 0], size: [0.45, 0.4, 0.45]}     # a 40 cm seat
  - {name: stairs, type: stairs, position: [2.5, 0, 0], rise: 0.17, run: 0.45, count: 6, width: 1.2}
  - {name: ramp, type: slope, point: [-1, 0, 0], direction: [-1, 0, 0], angle: 0.35, length: 2, width: 1.5}

simulators:
  - {name: props_sim, type: featherstone, systems: [crate, stair_box, ramp_box]}
  - {name: ball_sim, type: featherstone, systems: [ball]}   # layered: its own simulator (§5.3)
actuators:
  - {name: collision, type: collision, log_contacts: false}
  - {name: launcher, type: ball_launcher, ball: ball}
  - {name: push, type: push}

timeline:
  - {at: 1.5, do: "throw crate.box 5 from front"}
  - {at: 2.0, do: "set contact.log_contacts true"}
  - {at: 2.005, do: "set contact.log_contacts false"}
  - {at: 3.0, do: "push stair_box.box 0 0 80 0.1"}
