# ledge.yaml with friction 0.3: the floor holds a point pushed nearly straight down, so a
# force-only plan can slide to the ledge's corner and lose the contact there, move to the
# ledge's side (in the model world the lift-off point is on it already) and stick on the
# floor below.
version: 1
name: ledge_friction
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
  friction: 0.3
goal:
  edge: {from: [0.1, 0.0], to: [0.3, 0.0]}
planner:
  sensing: [force, position]
