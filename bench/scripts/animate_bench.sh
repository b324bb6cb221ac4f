#!/usr/bin/env bash
# Times the issue's animation benchmark end to end: a 10 s, 30 fps, 1280×720 nutation
# animation of the default scene to MP4, three runs; gyrophase's own summary line gives the
# split into simulation, figure building, rendering, read-back and encoding (worker thread).
#   bench/scripts/animate_bench.sh [path/to/gyrophase]
set -euo pipefail
bin=${1:-build/release/src/cli/gyrophase}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for run in 1 2 3; do
  start=$(date +%s.%N)
  "$bin" animate --view nutation --fps 30 --duration 10 --width 1280 --height 720 \
    -o "$out/nutation.mp4" | head -1
  end=$(date +%s.%N)
  echo "run $run: wall $(awk "BEGIN{print $end - $start}") s for 10 s of video"
done
