# A small sweep for the tests of `viscon sweep` (tests/app/check_sweep.sh): the two paper
# examples, two control cones and two camera distances, vision + force against force only.
version: 1
name: small
seed: 7
scenes:
  - ../../../examples/fig3.yaml
  - ../../../examples/fig4.yaml
grid:
  uncertainty.control_cone_deg: [3, 5]
  camera.distance: [0.8, 1.2]
sensing:
  - [force, position, vision]
  - [force, position]
trials: 100
inflate: [1, 2]
planner: {timeout: 20}
