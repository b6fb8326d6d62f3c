# A test chain: four 1 kg links of 0.38 m (capsules of radius 0.04 between their joints) on a free
# root, joined by hinges about z. Rod inertia m L^2 / 12 = 0.012 kg m^2 across, ~m r^2 / 2 along.
name: chain
bodies:
  - {name: link0, mass: 1, com: [0, -0.19, 0], inertia: [0.012, 0.0008, 0.012],
     collision: [{type: capsule, radius: 0.04, length: 0.3, position: [0, -0.19, 0]}]}
  - {name: link1, mass: 1, com: [0, -0.19, 0], inertia: [0.012, 0.0008, 0.012],
     collision: [{type: capsule, radius: 0.04, length: 0.3, position: [0, -0.19, 0]}]}
  - {name: link2, mass: 1, com: [0, -0.19, 0], inertia: [0.012, 0.0008, 0.012],
     collision: [{type: capsule, radius: 0.04, length: 0.3, position: [0, -0.19, 0]}]}
  - {name: link3, mass: 1, com: [0, -0.19, 0], inertia: [0.012, 0.0008, 0.012],
     collision: [{type: capsule, radius: 0.04, length: 0.3, position: [0, -0.19, 0]}]}
joints:
  - {name: root, type: free, child: link0}
  - {name: j1, type: revolute, parent: link0, child: link1, position: [0, -0.38, 0], axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: link1, child: link2, position: [0, -0.38, 0], axis: [0, 0, 1]}
  - {name: j3, type: revolute, parent: link2, child: link3, position: [0, -0.38, 0], axis: [0, 0, 1]}
