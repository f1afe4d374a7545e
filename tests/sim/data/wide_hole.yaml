# A 30 cm hole: wide enough for one compliant move from the start.
version: 1
name: wide_hole
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: table, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
    - name: block
      polygon: [[-0.5, 0], [0.35, 0], [0.35, 0.4], [0.15, 0.4], [0.15, 0.2], [-0.15, 0.2], [-0.15, 0.4], [-0.5, 0.4]]
robot:
  point: [0.0, 0.0]
camera:
  center: [-0.85, 1.2]
  look: [0.6, -0.8]
  focal_length: 0.05
  pixels: 1024
  width: 0.04
features:
  - {name: A, point: [-0.15, 0.4]}
  - {name: B, point: [0.15, 0.4]}
uncertainty:
  start: {center: [0.0, 1.0], radius: 0.05}
  control_cone_deg: 10
  position_sensing: 0.1
  force_normal_deg: 5
  friction: 0.0
  visual_px: 1.0
goal:
  edge: {from: [-0.15, 0.2], to: [0.15, 0.2]}
planner:
  sensing: [force, position, vision]
  max_steps: 8
