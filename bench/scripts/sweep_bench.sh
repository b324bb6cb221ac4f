#!/usr/bin/env bash
# Times gyrophase sweep (issue targets on the 2-core machine: 10^4 spin-up analyses <= 2 s,
# 10^4 topologies <= 10 s), whole process, median of 3 runs.
#   bash bench/scripts/sweep_bench.sh [path/to/gyrophase]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
g=${1:-./build/release/src/cli/gyrophase}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() {  # command... -> median wall seconds of 3 runs
  local t=()
  for _ in 1 2 3; do
    local s e
    s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N)
    t+=("$(echo "$e - $s" | bc)")
  done
  printf '%s\n' "${t[@]}" | sort -n | sed -n 2p
}
grid=(--vary suspension.filter.T4=0.01:0.03:100 --vary suspension.filter.n0=1:3:100)
printf '%-36s %8s %s\n' "benchmark" "wall s" "target"
printf '%-36s %8.2f %s\n' "sweep speeds, 10^4 points" \
  "$(median "$g" sweep "${grid[@]}" --compute speeds -o "$out/s.csv")" "<= 2"
printf '%-36s %8.2f %s\n' "sweep topology, 10^4 points" \
  "$(median "$g" sweep "${grid[@]}" --set 'spin.omega="stationary"' --compute topology \
      -o "$out/t.csv")" "<= 10"
