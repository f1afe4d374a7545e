# What vision buys as uncertainty grows (docs/STUDY.md): the paper's two scenes and 50
# generated scenes with a camera, planned with vision + force and with force only, over the
# control cone theta (2 to 25 degrees), the camera's localisation visual_px (0.5 to 8 px)
# and the position sensing epsilon (0 to 0.2 of the goal's length: fig3's hole width).
# Every found plan runs 200 model-world trials at x1 and x2 the error bounds.
#   9,360 cases: run them in shards (viscon sweep --shard i/N, scripts/slurm/sweep.sbatch,
#   python3 -m viscon.sweep_dask), then `viscon sweep merge`.
version: 1
name: vision_benefit
seed: 1
scenes:
  - ../fig3.yaml
  - ../fig4.yaml
generate: {count: 50, seed: 1, edges: 12, camera: true}
grid:
  uncertainty.control_cone_deg: [2, 5, 10, 15, 20, 25]
  uncertainty.visual_px: [0.5, 1, 2, 4, 8]
  uncertainty.position_sensing_goal_fraction: [0, 0.1, 0.2]
sensing:
  - [force, position, vision]
  - [force, position]
trials: 200
inflate: [1, 2]
planner: {timeout: 10}
