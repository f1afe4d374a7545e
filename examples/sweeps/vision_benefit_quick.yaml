# The study of vision_benefit.yaml on fewer cases (docs/STUDY.md records a run of it): the
# paper's two scenes and 8 generated ones, three values of visual_px and two of epsilon.
#   720 cases: python3 -m viscon.sweep_dask examples/sweeps/vision_benefit_quick.yaml \
#     --out out/study --shards 8 --exe build/apps/viscon/viscon
version: 1
name: vision_benefit_quick
seed: 1
scenes:
  - ../fig3.yaml
  - ../fig4.yaml
generate: {count: 8, seed: 1, edges: 12, camera: true}
grid:
  uncertainty.control_cone_deg: [2, 5, 10, 15, 20, 25]
  uncertainty.visual_px: [0.5, 2, 8]
  uncertainty.position_sensing_goal_fraction: [0, 0.2]
sensing:
  - [force, position, vision]
  - [force, position]
trials: 200
inflate: [1, 2]
planner: {timeout: 10}
