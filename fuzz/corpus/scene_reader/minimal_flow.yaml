version: 1
name: tiny
world: {bounds: [0, 0, 1, 1]}
uncertainty: {start: {center: [0.5, 0.5], radius: 0.1}, control_cone_deg: 5}
goal: {region: [[0.1, 0.1], [0.2, 0.1], [0.2, 0.2]]}
planner: {sensing: [force, position]}
