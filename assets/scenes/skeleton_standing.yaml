# The 37-DOF skeleton standing on the ground, its joints held by PD servos at the rest pose.
world: {timestep: 0.0002, control_step: 0.005, duration: 5, seed: 1}  # light feet: see docs/contact.md
systems:
  - {name: skeleton, type: articulated, model: ../models/skeleton.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [skeleton], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [skeleton], friction: 0.6, damping: 1000}
  - {name: hold, type: pd_hold, systems: [skeleton]}
