# The robot standing under PD hold, with the push actuator: the scene of the viewer's documentation
# picture (docs/viewer.md) and of manual mouse-push tries.
world: {timestep: 0.0005, control_step: 0.005, duration: 5, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../../../assets/models/robot.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.6}
  - {name: hold, type: pd_hold, systems: [robot]}
  - {name: push, type: push, systems: [robot]}
