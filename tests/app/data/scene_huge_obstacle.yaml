# issue 15 test input: see tests/app/CMakeLists.txt.
# A small valid scene: a point robot above a block with a hole in its top (metres).
version: 1
name: peg_in_hole
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: table, polygon: [[-1.0, -0.2], [1e300, -0.2], [1e300, 0.0], [-1.0, 0.0]]}
    - name: block
      polygon: [[-0.5, 0.0], [0.5, 0.0], [0.5, 0.4], [0.05, 0.4], [0.05, 0.2],
                [-0.05, 0.2], [-0.05, 0.4], [-0.5, 0.4]]
robot:
  point: [0.0, 0.0]
camera:
  center: [0.9, 1.4]
  look: [-0.6, -1.0]
  focal_length: 0.05
  pixels: 1024
  width: 0.04
features:
  - {name: A, point: [-0.05, 0.4]}
  - {name: B, point: [0.05, 0.4]}
uncertainty:
  start: {center: [-0.6, 1.0], radius: 0.05}
  control_cone_deg: 10
  position_sensing: 0.1
  force_normal_deg: 5
  friction: 0.0
  visual_px: 1.0
goal:
  edge: {from: [-0.05, 0.2], to: [0.05, 0.2]}
planner:
  sensing: [force, position, vision]
  max_steps: 8
