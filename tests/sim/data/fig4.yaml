# Paper Fig. 4: the goal G is a short piece of the floor of a wide, shallow pocket between
# two blocks on a table, with friction 0.3, so a compliant move straight down sticks
# wherever it lands: without vision only the narrow region above G is its preimage. A
# camera above the pocket sees most of its floor; with goal-driven vision + force (paper
# §5) every floor point in view converges on G. Lengths in metres (docs/EXAMPLES.md):
#   table top y = 0; blocks x in [-0.8, -0.3] and [0.3, 0.8], height 0.15;
#   G: x in [-0.03, 0.03] on the floor; camera at (-0.1, 0.8) looking straight down, whose
#   field of view reaches the floor at x in [-0.42, 0.22] (the right part is out of view).
version: 1
name: fig4
world:
  bounds: [-1.0, -0.2, 1.0, 1.0]
  obstacles:
    - {name: table, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
    - {name: left_block, polygon: [[-0.8, 0.0], [-0.3, 0.0], [-0.3, 0.15], [-0.8, 0.15]]}
    - {name: right_block, polygon: [[0.3, 0.0], [0.8, 0.0], [0.8, 0.15], [0.3, 0.15]]}
robot:
  point: [0.0, 0.0]
camera:
  center: [-0.1, 0.8]
  look: [0.0, -1.0]
  focal_length: 0.05
  pixels: 1024
  width: 0.04
features:
  - {name: L, point: [-0.3, 0.15]}
  - {name: R, point: [0.3, 0.15]}
uncertainty:
  start: {center: [0.0, 0.6], radius: 0.1}
  control_cone_deg: 10
  position_sensing: 0.1
  force_normal_deg: 5
  friction: 0.3
  visual_px: 1.0
goal:
  edge: {from: [-0.03, 0.0], to: [0.03, 0.0]}
planner:
  sensing: [force, position, vision]
  max_steps: 8
