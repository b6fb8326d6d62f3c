# A loose box prop: 0.4 x 0.3 x 0.3 m, 8 kg (a carton of books), on a free root. Format:
# docs/model_format.md. Solid-box inertia I_xx = m (y^2 + z^2) / 12 etc. about the centre.
# No contact points: ground_contact uses the box's eight corners (shapes: auto).
name: box
bodies:
  - name: box
    mass: 8.0
    inertia: [0.12, 0.166667, 0.166667]
    collision:
      - {type: box, size: [0.4, 0.3, 0.3]}
    visual:
      - {type: box, size: [0.4, 0.3, 0.3]}
joints:
  - {name: root, type: free, child: box}
