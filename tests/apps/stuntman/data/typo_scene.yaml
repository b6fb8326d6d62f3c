# A scene with a typo on line 6: `modle` for `model`.
world: {timestep: 0.0005, duration: 1}
systems:
  - name: robot
    type: articulated
    modle: ../../../../assets/models/robot.yaml
