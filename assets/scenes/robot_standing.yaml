# The 16-DOF robot standing on the ground, its joints held by PD servos at the rest pose (no
# balance controller: a stiff puppet that must not sink or jitter).
world: {timestep: 0.0005, control_step: 0.005, duration: 5, seed: 1}
systems:
  - {name: robot, type: articulated, model: ../models/robot.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [robot], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [robot], friction: 0.6, damping: 1000}
  - {name: hold, type: pd_hold, systems: [robot]}
