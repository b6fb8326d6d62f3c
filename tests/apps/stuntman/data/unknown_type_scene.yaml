world: {timestep: 0.0005, duration: 1}
systems:
  - {name: robot, type: articulated, model: ../../../../assets/models/robot.yaml}
simulators:
  - {name: sim, type: featherstoen, systems: [robot]}
