# The golden-image test's character: a small planar biped built from every shape type (box, capsule,
# sphere, and a glTF mesh copied from assets/meshes/human/head.glb), so the reference render does
# not change when the real characters are tuned. Format: docs/model_format.md; y up, facing +x.
name: reference
standing_root_height: 0.9

bodies:
  - name: pelvis
    mass: 10
    com: [0, 0.05, 0]
    inertia: [0.1, 0.1, 0.1]
    collision:
      - {type: box, size: [0.2, 0.18, 0.3], position: [0, 0.03, 0]}
  - name: torso
    mass: 25
    com: [0, 0.25, 0]
    inertia: [0.4, 0.3, 0.4]
    collision:
      - {type: capsule, radius: 0.13, length: 0.3, position: [0, 0.28, 0]}
  - name: head
    mass: 5
    com: [0, 0.15, 0]
    inertia: [0.03, 0.02, 0.03]
    collision:
      - {type: sphere, radius: 0.11, position: [0.01, 0.187, 0]}
    visual:
      - {type: mesh, mesh: head.glb}
  - name: arm
    mass: 3
    com: [0, -0.25, 0]
    inertia: [0.03, 0.005, 0.03]
    collision:
      - {type: capsule, radius: 0.045, length: 0.45, position: [0, -0.27, 0]}
  - name: thigh_l
    mass: 8
    com: [0, -0.2, 0]
    inertia: [0.15, 0.03, 0.15]
    collision:
      - {type: capsule, radius: 0.07, length: 0.3, position: [0, -0.22, 0]}
  - name: shank_l
    mass: 4
    com: [0, -0.2, 0]
    inertia: [0.07, 0.01, 0.07]
    collision:
      - {type: capsule, radius: 0.05, length: 0.32, position: [0, -0.21, 0]}
  - name: foot_l
    mass: 1.3
    com: [0.06, -0.03, 0]
    inertia: [0.0015, 0.006, 0.006]
    collision:
      - {type: box, size: [0.26, 0.06, 0.1], position: [0.07, -0.03, 0]}
    contact_points:
      heel: [-0.06, -0.06, -0.04]
      toe: [0.2, -0.06, -0.04]
      heel_in: [-0.06, -0.06, 0.04]
      toe_in: [0.2, -0.06, 0.04]
  - name: thigh_r
    mass: 8
    com: [0, -0.2, 0]
    inertia: [0.15, 0.03, 0.15]
    collision:
      - {type: capsule, radius: 0.07, length: 0.3, position: [0, -0.22, 0]}
  - name: shank_r
    mass: 4
    com: [0, -0.2, 0]
    inertia: [0.07, 0.01, 0.07]
    collision:
      - {type: capsule, radius: 0.05, length: 0.32, position: [0, -0.21, 0]}
  - name: foot_r
    mass: 1.3
    com: [0.06, -0.03, 0]
    inertia: [0.0015, 0.006, 0.006]
    collision:
      - {type: box, size: [0.26, 0.06, 0.1], position: [0.07, -0.03, 0]}
    contact_points:
      heel: [-0.06, -0.06, -0.04]
      toe: [0.2, -0.06, -0.04]
      heel_in: [-0.06, -0.06, 0.04]
      toe_in: [0.2, -0.06, 0.04]

joints:
  - name: root
    type: planar
    child: pelvis
    dofs:
      - {name: root.x}
      - {name: root.y}
      - {name: root.pitch}
  - name: waist
    type: revolute
    parent: pelvis
    child: torso
    position: [0, 0.12, 0]
    axis: [0, 0, -1]
    dofs:
      - {name: waist.flex, lower: -0.5, upper: 1.2}
  - name: neck
    type: revolute
    parent: torso
    child: head
    position: [0, 0.55, 0]
    axis: [0, 0, -1]
    dofs:
      - {name: neck.flex, lower: -1, upper: 1}
  - name: shoulder
    type: revolute
    parent: torso
    child: arm
    position: [0, 0.47, 0.2]
    axis: [0, 0, -1]
    dofs:
      - {name: shoulder.flex, lower: -3.14, upper: 0.87}
  - name: hip_l
    type: revolute
    parent: pelvis
    child: thigh_l
    position: [0, 0, -0.1]
    axis: [0, 0, -1]
    dofs:
      - {name: hip_l.flex, lower: -2.09, upper: 0.35}
  - name: knee_l
    type: revolute
    parent: thigh_l
    child: shank_l
    position: [0, -0.44, 0]
    axis: [0, 0, -1]
    dofs:
      - {name: knee_l.flex, lower: -0.05, upper: 3}
  - name: ankle_l
    type: revolute
    parent: shank_l
    child: foot_l
    position: [0, -0.4, 0]
    axis: [0, 0, 1]
    dofs:
      - {name: ankle_l.flex, lower: -0.87, upper: 0.4}
  - name: hip_r
    type: revolute
    parent: pelvis
    child: thigh_r
    position: [0, 0, 0.1]
    axis: [0, 0, -1]
    dofs:
      - {name: hip_r.flex, lower: -2.09, upper: 0.35}
  - name: knee_r
    type: revolute
    parent: thigh_r
    child: shank_r
    position: [0, -0.44, 0]
    axis: [0, 0, -1]
    dofs:
      - {name: knee_r.flex, lower: -0.05, upper: 3}
  - name: ankle_r
    type: revolute
    parent: shank_r
    child: foot_r
    position: [0, -0.4, 0]
    axis: [0, 0, 1]
    dofs:
      - {name: ankle_r.flex, lower: -0.87, upper: 0.4}

groups:
  feet: [foot_l, foot_r]
