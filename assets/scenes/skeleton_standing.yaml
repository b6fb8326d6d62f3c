# The 37-DOF skeleton standing on the ground, its joints held by PD servos at the rest pose (no
# balance controller: it topples and must come to rest, not sink or jitter; its ankle gains are
# scaled to its light feet, see FOOT_SCALED_DOFS in assets/models/make_characters.py).
world: {timestep: 0.0005, control_step: 0.005, duration: 5, seed: 1}
systems:
  - {name: skeleton, type: articulated, model: ../models/skeleton.yaml}
geometries:
  - {name: ground, type: plane}
simulators:
  - {name: sim, type: featherstone, systems: [skeleton], integrator: rk4}
actuators:
  - {name: contact, type: ground_contact, systems: [skeleton], friction: 0.6, damping: 1000}
  - {name: hold, type: pd_hold, systems: [skeleton]}
