# A sweep file with a typo on line 6 (`scen`): stuntman sweep must name the file, line and key.
runs: 3
frictions: [0.6]
rows:
  - name: balance
    scen: ../../../../assets/scenes/balance_demo.yaml
    controller: balance
