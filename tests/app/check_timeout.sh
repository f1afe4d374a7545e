#!/bin/sh
# Usage: check_timeout.sh VISCON OUT T SLACK
# Writes a scene of about 9,750 small square obstacles above fig3's table and block (its
# configuration space has ~39,000 edges, so one backprojection takes longer than T), runs
# `viscon plan SCENE --timeout T`, and fails unless it ends within T + SLACK seconds of wall
# clock (reading and building the configuration space included) with the timeout status
# (exit 3, "the planning time budget ran out").
viscon=$1 out=$2 budget=$3 slack=$4
mkdir -p "$out" || exit 1
scene=$out/many_obstacles.yaml
awk 'BEGIN {
  print "version: 1\nname: many_obstacles\nworld:\n  bounds: [-1.0, -0.2, 1.0, 1.5]\n  obstacles:";
  print "    - {name: table, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}";
  print "    - {name: block, polygon: [[-0.5, 0.0], [0.35, 0.0], [0.35, 0.4], [0.05, 0.4], [0.05, 0.2], [-0.05, 0.2], [-0.05, 0.4], [-0.5, 0.4]]}";
  n = 0; s = 0.004;
  for (i = 0; i < 125; i++) for (j = 0; j < 80; j++) {
    x = -0.98 + i * 1.96 / 125 + 0.002 * (j % 3); y = 0.45 + j * 0.6 / 80 + 0.001 * (i % 2);
    if (x > 0.55 && x < 0.85 && y > 0.95) continue;
    printf "    - {name: o%d, polygon: [[%.5f, %.5f], [%.5f, %.5f], [%.5f, %.5f], [%.5f, %.5f]]}\n", n++, x, y, x + s, y, x + s, y + s, x, y + s;
  }
  print "robot:\n  point: [0.0, 0.0]";
  print "camera: {center: [-0.85, 1.2], look: [0.6, -0.8], focal_length: 0.05, pixels: 1024, width: 0.04}";
  print "features:\n  - {name: A, point: [-0.05, 0.4]}";
  print "uncertainty:\n  start: {center: [0.7, 1.2], radius: 0.1}\n  control_cone_deg: 10\n  position_sensing: 0.1";
  print "  force_normal_deg: 5\n  friction: 0.0\n  visual_px: 1.0";
  print "goal:\n  edge: {from: [-0.05, 0.2], to: [0.05, 0.2]}";
}' > "$scene" || exit 1
t0=$(date +%s.%N)
"$viscon" plan "$scene" --timeout "$budget" -q > "$out/stdout" 2> "$out/stderr"
rc=$?
t1=$(date +%s.%N)
cat "$out/stdout" "$out/stderr"
elapsed=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
echo "plan --timeout $budget ended after $elapsed s with exit status $rc"
[ "$rc" -eq 3 ] || { echo "FAILED: exit status $rc, expected 3 (no plan: timeout)"; exit 1; }
grep -q "the planning time budget ran out" "$out/stdout" "$out/stderr" ||
  { echo "FAILED: the output does not say the budget ran out"; exit 1; }
awk -v e="$elapsed" -v t="$budget" -v s="$slack" 'BEGIN { exit !(e <= t + s) }' ||
  { echo "FAILED: $elapsed s is more than $budget + $slack s"; exit 1; }
echo "within the budget"
