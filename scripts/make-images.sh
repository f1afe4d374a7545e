#!/usr/bin/env bash
# Regenerates the pictures under docs/images/ from a real run: `viscon demo` writes the
# figures and the report, headless Chromium screenshots the report, and the run's summary
# table is kept beside them (docs/images/demo-summary.txt) for the README's numbers.
# Usage: scripts/make-images.sh [BUILD_DIR]   (default: build)
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
exe="$build/apps/viscon/viscon"
[ -x "$exe" ] || { echo "make-images: no $exe; build first (make build)" >&2; exit 1; }
run="$root/out/images-run"
images="$root/docs/images"
rm -rf "$run"
mkdir -p "$images" "$root/out"
start=$(date +%s.%N)
"$exe" demo --out "$run" --examples "$root/examples" -q | tee "$run.summary.txt"
end=$(date +%s.%N)
for f in fig1 fig2 fig3 fig3_force fig3_trials fig4_without fig4_with fig4_plan; do
  cp "$run/$f.png" "$images/$f.png"
done
{
  echo "viscon demo --out out/images-run (scripts/make-images.sh), $(date -u +%Y-%m-%d)"
  echo "machine: $(nproc) core(s), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(uname -sr)"
  awk -v a="$start" -v b="$end" 'BEGIN { printf "wall time of the demo: %.1f s\n", b - a }'
  cat "$run.summary.txt"
} > "$images/demo-summary.txt"
rm -f "$run.summary.txt"
chromium_bin=$(command -v chromium || command -v chromium-browser || true)
if [ -n "$chromium_bin" ]; then
  "$chromium_bin" --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars \
    --user-data-dir="$run/chromium-profile" --window-size=1280,2400 \
    --screenshot="$images/report.png" "file://$run/report.html" 2>/dev/null
  echo "make-images: wrote $images/report.png"
else
  echo "make-images: chromium not found: docs/images/report.png not regenerated" >&2
fi
echo "make-images: wrote the figures and demo-summary.txt to $images"
