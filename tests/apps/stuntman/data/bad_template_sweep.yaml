# A sweep file whose event template on line 9 is malformed ({1..}): refused with file and line.
runs: 3
rows:
  - name: balance
    scene: ../../../../assets/scenes/balance_demo.yaml
    controller: balance
    success: holds
    events:
      - {at: 1.0, do: "push thorax {1..} 0 0 0.2"}
