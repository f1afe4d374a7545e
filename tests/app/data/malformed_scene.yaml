# Deliberately malformed for `viscon render` tests: the table's polygon has a point with
# one coordinate.
version: 1
name: malformed
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: table, polygon: [[-1.0, -0.2], [1.0], [1.0, 0.0], [-1.0, 0.0]]}
uncertainty:
  start: {center: [0.0, 1.0], radius: 0.05}
goal:
  edge: {from: [-0.05, 0.0], to: [0.05, 0.0]}
