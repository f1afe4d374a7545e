# A ledge above a floor: a point pushed down-right lands on the ledge, slides to its convex
# corner (0.2, 0.6) and loses the contact there (the release predicate), then drops onto the
# floor below the corner.
version: 1
name: ledge
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: floor, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
    - {name: ledge, polygon: [[-0.6, 0.4], [0.2, 0.4], [0.2, 0.6], [-0.6, 0.6]]}
robot:
  point: [0.0, 0.0]
uncertainty:
  start: {center: [-0.4, 1.0], radius: 0.05}
  control_cone_deg: 5
  position_sensing: 0.0
  force_normal_deg: 0
  friction: 0.0
goal:
  edge: {from: [0.1, 0.0], to: [0.3, 0.0]}
planner:
  sensing: [force, position]
