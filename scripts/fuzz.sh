#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UBSan + fuzzer coverage) in
# build-fuzz/ and runs each for SECONDS (default 60) on a scratch copy of its corpus in
# fuzz/corpus/. New interesting inputs stay in the scratch folder; copy them into
# fuzz/corpus/ by hand when they are worth keeping. Exit status non-zero on any crash.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVISCON_FUZZ=ON \
  -DVISCON_SANITIZE=ON -DVISCON_BUILD_TESTS=OFF -DVISCON_BUILD_BENCH=OFF \
  -DVISCON_BUILD_APPS=OFF "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link" >/dev/null
cmake --build build-fuzz -j2 --target scene_reader_fuzzer
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
echo "fuzz: scene_reader_fuzzer for ${seconds} s"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  build-fuzz/fuzz/scene_reader_fuzzer -max_total_time="$seconds" -max_len=8192 \
  -print_final_stats=1 -artifact_prefix=build-fuzz/ "$scratch" fuzz/corpus/scene_reader
