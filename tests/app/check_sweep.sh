#!/bin/sh
# Usage: check_sweep.sh VISCON SPEC WORK
# `viscon sweep` on the small sweep SPEC: the union of 3 shards equals the unsharded run byte
# for byte apart from the timings, and so do their merged tables; a second run resumes (runs
# nothing, changes nothing); a run stopped by SIGINT keeps its finished cases and completes
# when run again; a record equals `viscon plan` + `viscon simulate` with its seed; bad
# options, another sweep's files and an incomplete folder are refused with exit 2.
exe=$1 spec=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAILED: $*"; exit 1; }
# A record or table row without its timings (the record's last key; the table's last column).
untimed() { sed -e 's/,"timing":{[^}]*}}$/}/' "$@" | sort; }
untimed_csv() { sed -e 's/,[^,]*$//' "$1"; }
run() { "$exe" "$@" >"$work/log.out" 2>"$work/log.err"; echo $?; }

[ "$(run sweep "$spec" --out "$work/all" -q)" = 0 ] || { cat "$work/log.err"; fail "unsharded run"; }
for i in 0 1 2; do
  [ "$(run sweep "$spec" --shard $i/3 --out "$work/sharded")" = 0 ] || { cat "$work/log.err"; fail "shard $i/3"; }
  grep -q "shard $i/3" "$work/log.err" || fail "no progress on stderr for shard $i/3"
done
n=$(wc -l <"$work/all/shard-0-of-1.jsonl")
[ "$n" -gt 0 ] || fail "no records"
untimed "$work/all/shard-0-of-1.jsonl" >"$work/a.txt"
untimed "$work/sharded"/shard-*-of-3.jsonl >"$work/b.txt"
cmp "$work/a.txt" "$work/b.txt" || fail "the shards' union differs from the unsharded run"
grep -q '"timing"' "$work/a.txt" && fail "timings not stripped"
for d in all sharded; do
  [ "$(run sweep merge "$work/$d")" = 0 ] || { cat "$work/log.err"; fail "merge $d"; }
done
[ "$(wc -l <"$work/all/table.csv")" -eq $((n + 1)) ] || fail "table.csv: expected $n rows"
untimed_csv "$work/all/table.csv" >"$work/a.csv"
untimed_csv "$work/sharded/table.csv" >"$work/b.csv"
cmp "$work/a.csv" "$work/b.csv" || fail "the merged tables differ"
grep -q '"format": "viscon-sweep-table/1"' "$work/all/table.json" || fail "table.json"

# Resume: nothing left to run, the file unchanged.
cp "$work/all/shard-0-of-1.jsonl" "$work/before.jsonl"
[ "$(run sweep "$spec" --out "$work/all")" = 0 ] || fail "resume"
grep -q "0 case(s) run, $n done before" "$work/log.out" || { cat "$work/log.out"; fail "resume ran cases again"; }
cmp "$work/before.jsonl" "$work/all/shard-0-of-1.jsonl" || fail "resume changed the file"

# SIGINT: exit 130, finished cases kept whole; a second run completes the same records.
# The signal goes as soon as the first case is in the shard file (polled every 10 ms).
"$exe" sweep "$spec" --out "$work/stopped" --threads 1 >"$work/stop.out" 2>"$work/stop.err" &
pid=$!
for _ in $(seq 1 2000); do
  [ -s "$work/stopped/shard-0-of-1.jsonl" ] && break
  sleep 0.01
done
kill -INT $pid || fail "the sweep ended before the signal"
wait $pid
rc=$?
[ "$rc" -eq 130 ] || { cat "$work/stop.err"; fail "SIGINT: exit $rc, expected 130"; }
grep -q "interrupted" "$work/stop.err" || fail "SIGINT: no message"
kept=0
[ -f "$work/stopped/shard-0-of-1.jsonl" ] && kept=$(wc -l <"$work/stopped/shard-0-of-1.jsonl")
[ "$kept" -lt "$n" ] || fail "SIGINT came after the end; nothing tested"
ls -A "$work/stopped" | grep -q tmp && fail "SIGINT left a temporary file"
[ "$(run sweep "$spec" --out "$work/stopped")" = 0 ] || fail "rerun after SIGINT"
grep -q "$((n - kept)) case(s) run, $kept done before" "$work/log.out" || { cat "$work/log.out"; fail "rerun after SIGINT"; }
untimed "$work/stopped/shard-0-of-1.jsonl" >"$work/c.txt"
cmp "$work/a.txt" "$work/c.txt" || fail "the resumed run differs"
echo "SIGINT after $kept of $n cases: resumed to the same records"

# One record against the command line: the case with no overrides of fig4 in a sweep of its own.
dir=$(dirname "$spec")
cat >"$work/one.yaml" <<YAML
version: 1
name: one
seed: 11
scenes: [$dir/../../../examples/fig4.yaml]
sensing: [[force, position, vision]]
trials: 300
inflate: [2.5]
YAML
[ "$(run sweep "$work/one.yaml" --out "$work/one" -q)" = 0 ] || { cat "$work/log.err"; fail "one"; }
rec=$(cat "$work/one/shard-0-of-1.jsonl")
seed=$(echo "$rec" | sed 's/.*"seed":\([0-9]*\).*/\1/')
got=$(echo "$rec" | sed 's/.*"successes":\([0-9]*\).*/\1/')
"$exe" plan "$dir/../../../examples/fig4.yaml" -q --json "$work/fig4.json" >/dev/null || fail "plan fig4"
"$exe" simulate "$dir/../../../examples/fig4.yaml" --plan "$work/fig4.json" --trials 300 \
  --seed "$seed" --inflate 2.5 -q --json "$work/fig4_results.json" >/dev/null
want=$(sed -n 's/.*"successes": \([0-9]*\).*/\1/p' "$work/fig4_results.json")
[ -n "$want" ] && [ "$got" = "$want" ] || fail "record successes $got, viscon simulate --seed $seed: $want"
steps=$(grep -c '"action"' "$work/fig4.json")
echo "$rec" | grep -q "\"steps\":$steps," || fail "record steps differ from viscon plan ($steps)"
echo "a record equals viscon plan + viscon simulate --seed $seed: $got/300"

# Generated scenes: --print-scene writes a scene file that `viscon validate` accepts, the same
# every time, with epsilon the given fraction of the goal's length; a sweep of them runs.
cat >"$work/gen.yaml" <<YAML
version: 1
name: gen
generate: {count: 2, seed: 5, edges: 9}
grid:
  uncertainty.position_sensing_goal_fraction: [0.25]
sensing: [[force, position, vision]]
trials: 20
planner: {timeout: 20}
YAML
"$exe" sweep "$work/gen.yaml" --print-scene 1 >"$work/g1.yaml" || fail "--print-scene"
"$exe" sweep "$work/gen.yaml" --print-scene 1 | cmp - "$work/g1.yaml" || fail "--print-scene differs between runs"
"$exe" validate "$work/g1.yaml" >/dev/null || fail "the generated scene is not valid"
eps=$(sed -n 's/^  position_sensing: //p' "$work/g1.yaml")
awk -v e="$eps" '/edge: \{from:/ { gsub(/[][{},]/, " "); n = split($0, f, " ");
  dx = f[3] - f[6]; dy = f[4] - f[7]; l = sqrt(dx * dx + dy * dy);
  exit !(e > 0 && (e - 0.25 * l) ^ 2 < 1e-20) }' "$work/g1.yaml" || fail "epsilon $eps is not 0.25 of the goal's length"
[ "$(run sweep "$work/gen.yaml" --out "$work/gen" -q)" = 0 ] || { cat "$work/log.err"; fail "generated sweep"; }
[ "$(wc -l <"$work/gen/shard-0-of-1.jsonl")" -eq 2 ] || fail "generated sweep: expected 2 records"
grep -q '"file":"generated:6"' "$work/gen/shard-0-of-1.jsonl" || fail "generated scene 1 is not seed 6"

# Bad input: exit 2 with a message naming the problem.
expect2() {
  msg=$1; shift
  rc=$(run "$@")
  [ "$rc" = 2 ] || { cat "$work/log.err"; fail "$*: exit $rc, expected 2"; }
  grep -q -- "$msg" "$work/log.err" || { cat "$work/log.err"; fail "$*: stderr lacks '$msg'"; }
}
expect2 "the sweep has 2 cases" sweep "$work/gen.yaml" --print-scene 2
expect2 "expected i < N" sweep "$spec" --shard 3/3 --out "$work/bad"
expect2 "expected an integer" sweep "$spec" --shard a/2 --out "$work/bad"
expect2 "expected an integer" sweep "$spec" --shard 0/0 --out "$work/bad"
expect2 "expected i/N" sweep "$spec" --shard 2 --out "$work/bad"
expect2 "expected SPEC and --out" sweep "$spec"
sed 's/^seed: 7/seed: 8/' "$spec" >"$work/edited.yaml"
sed -i "s|\.\./\.\./\.\./examples|$dir/../../../examples|" "$work/edited.yaml"
expect2 "a record of another sweep" sweep "$work/edited.yaml" --out "$work/all"
mkdir -p "$work/partial" && cp "$work/sharded/shard-0-of-3.jsonl" "$work/partial/"
expect2 "cases have no record" sweep merge "$work/partial"
expect2 "not a folder" sweep merge "$work/no_such_folder"
mkdir -p "$work/empty"
expect2 "no shard files" sweep merge "$work/empty"
sed 's/^trials: 100/trials: -1/' "$work/edited.yaml" >"$work/bad1.yaml"
expect2 "trials: expected an integer in" sweep "$work/bad1.yaml" --out "$work/bad"
sed 's/^  camera.distance:/  uncertainty.fricton:/' "$work/edited.yaml" >"$work/bad2.yaml"
expect2 "grid.uncertainty.fricton: not a key the scene reads" sweep "$work/bad2.yaml" --out "$work/bad"
sed 's/^  uncertainty.control_cone_deg: \[3, 5\]/  uncertainty.control_cone_deg: [3, 95]/' "$work/edited.yaml" >"$work/bad3.yaml"
expect2 "control_cone_deg" sweep "$work/bad3.yaml" --out "$work/bad"
sed 's/^trials:/trails:/' "$work/edited.yaml" >"$work/bad4.yaml"
expect2 "did you mean 'trials'" sweep "$work/bad4.yaml" --out "$work/bad"
echo "sweep checks passed ($n cases)"
