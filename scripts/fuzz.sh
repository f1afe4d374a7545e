#!/usr/bin/env bash
# Fuzzes the three readers of untrusted files (scene, plan JSON, servo task) with libFuzzer,
# SECONDS (default 60) each, two at a time (the machine's two cores), each on a scratch copy
# of its corpus in fuzz/corpus/. The targets are those of the sanitizer build (`make asan`:
# clang, AddressSanitizer + UBSan, coverage on the readers) in FUZZ_BUILD (default
# build-asan), configured and built here when missing. New interesting inputs stay in the
# scratch folders; copy them into fuzz/corpus/ by hand when they are worth keeping. A crash
# leaves its input in FUZZ_BUILD/fuzz/ and makes the exit status non-zero. A single
# allocation over 512 MB (memory sized by an untrusted number) or 2 GB in all is a crash,
# and a fuzzer still running two minutes past its time (e.g. symbolizing a huge report) is
# stopped and fails.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${FUZZ_BUILD:-build-asan}
fuzzers=(scene_reader plan_reader servo_task_reader)

[ -f "$build/CMakeCache.txt" ] && grep -q '^VISCON_FUZZ:BOOL=ON' "$build/CMakeCache.txt" ||
  make -s asan-configure ASAN_BUILD="$build"
cmake --build "$build" -j2 --target fuzzers

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
run() {  # run NAME: fuzz one reader, its log in the scratch folder
  mkdir -p "$scratch/$1"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    timeout -k 10 $((seconds + 120)) "$build/fuzz/$1_fuzzer" -max_total_time="$seconds" -max_len=8192 \
    -malloc_limit_mb=512 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz/$1-" "$scratch/$1" "fuzz/corpus/$1" >"$scratch/$1.log" 2>&1
}
report() {  # report NAME STATUS
  if [ "$2" -eq 0 ]; then
    echo "fuzz: $1: no crash in ${seconds} s ($(grep -o 'stat::number_of_executed_units: [0-9]*' \
      "$scratch/$1.log" | grep -o '[0-9]*$') inputs)"
  else
    echo "fuzz: $1: FAILED (status $2); its log:"
    tail -n 60 "$scratch/$1.log"
  fi
}

failed=0
for ((i = 0; i < ${#fuzzers[@]}; i += 2)); do
  pids=()
  batch=("${fuzzers[@]:i:2}")
  for f in "${batch[@]}"; do
    echo "fuzz: ${f}_fuzzer for ${seconds} s"
    run "$f" &
    pids+=($!)
  done
  for k in "${!batch[@]}"; do
    status=0
    wait "${pids[$k]}" || status=$?
    report "${batch[$k]}" "$status"
    [ "$status" -eq 0 ] || failed=1
  done
done
exit "$failed"
