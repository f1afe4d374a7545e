# issue 15 test input: see tests/app/CMakeLists.txt.
# Paper Fig. 3: a block with a hole resting on a table; a camera above and to the left
# sees the hole's left rim corner A, the one feature (as in the paper). Frictionless. The start ball lies up and to the
# right, far from the hole and wider than it. Lengths in metres (docs/EXAMPLES.md).
#   table: y in [-0.2, 0]; block: x in [-0.5, 0.35], top y = 0.4;
#   hole: x in [-0.05, 0.05] (0.1 wide), bottom y = 0.2 (0.2 deep).
#   The projection ray through A descends at 45 degrees into the hole and meets its right
#   wall at (0.05, 0.3).
version: 1
name: fig3
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: table, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
    - name: block
      polygon: [[-0.5, 0.0], [0.35, 0.0], [0.35, 0.4], [0.05, 0.4], [0.05, 0.2],
                [-0.05, 0.2], [-0.05, 0.4], [-0.5, 0.4]]
robot:
  point: [0.0, 0.0]
camera:
  center: [-0.85, 1.2]
  look: [0.6, -0.8]
  focal_length: 0.05
  pixels: 16777216
  width: 0.04
features:
  - {name: A, point: [-0.05, 0.4]}
uncertainty:
  start: {center: [0.7, 1.2], radius: 0.1}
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
