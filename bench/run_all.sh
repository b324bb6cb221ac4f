#!/usr/bin/env bash
# Every benchmark of gyrophase, as one table: name, value, unit, target, met. Whole-process
# timings are medians of 3 runs (startup: of 11); the Google Benchmark suites run in process.
# Scaling laws print the fitted exponent of cost ~ size^p (least squares in log-log).
# Benchmarks, not tests: a slow shared machine changes the numbers, never the suite's verdict.
#   bash bench/run_all.sh [build/release]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build/release}
g=$build/src/cli/gyrophase
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
rows=()
row() { rows+=("$(printf '%-44s %12s %-8s %-10s %s' "$1" "$2" "$3" "$4" "$5")"); }
met() { python3 -c "import sys; v,op,t=float(sys.argv[1]),sys.argv[2],float(sys.argv[3]); print('yes' if (v<=t if op=='<=' else v>=t) else 'no')" "$@"; }
# median of N runs: wall seconds and peak RSS (KiB) of a command
measure() {
  local n=$1; shift
  for _ in $(seq "$n"); do /usr/bin/time -f "%e %M %U %S" "$@" 2>&1 >/dev/null | tail -1; done |
    sort -n | sed -n "$(( (n + 1) / 2 ))p"
}
ms_median() {  # median wall ms of 11 runs (python's clock around fork + exec + wait)
  python3 -c "
import subprocess,sys,time
t=[]
for _ in range(11):
  s=time.perf_counter(); subprocess.run(sys.argv[1:],stdout=subprocess.DEVNULL,stderr=subprocess.DEVNULL); t.append(time.perf_counter()-s)
print('%.1f' % (1000*sorted(t)[5]))" "$@"
}
fit() {  # exponent p of y ~ x^p from "x y" lines on stdin
  python3 -c "
import math,sys
p=[tuple(map(float,l.split())) for l in sys.stdin if l.strip()]
x=[math.log(a) for a,b in p]; y=[math.log(b) for a,b in p]
mx=sum(x)/len(x); my=sum(y)/len(y)
print('%.2f' % (sum((a-mx)*(b-my) for a,b in zip(x,y))/sum((a-mx)**2 for a in x)))"
}

# Portrait 2048² -> PNG (the README's main job at print-plus resolution).
read -r wall rss _ _ <<<"$(measure 3 "$g" portrait --width 2048 --height 2048 -o "$out/p.png")"
row "portrait 2048x2048 -> PNG, wall" "$wall" s "<= 0.25" "$(met "$wall" '<=' 0.25)"
mib=$(awk "BEGIN{printf \"%.0f\", $rss/1024}")
row "portrait 2048x2048 -> PNG, peak memory" "$mib" MiB "<= 150" "$(met "$mib" '<=' 150)"

# Animation: 10 s, 30 fps, 1280x720 nutation MP4 (300 frames).
read -r wall _ user sys <<<"$(measure 3 "$g" animate --view nutation --fps 30 --duration 10 \
  --width 1280 --height 720 -o "$out/a.mp4")"
fps=$(awk "BEGIN{printf \"%.0f\", 300/$wall}")
cpu=$(awk "BEGIN{printf \"%.1f\", 1000*($user+$sys)/300}")
row "animation 720p, frames per second" "$fps" "frames/s" ">= 90" "$(met "$fps" '>=' 90)"
row "animation 720p, CPU per frame" "$cpu" ms "<= 15" "$(met "$cpu" '<=' 15)"
# The same with the other core busy (a spinning process beside it).
yes >/dev/null &
busy=$!
read -r wall _ _ _ <<<"$(measure 3 "$g" animate --view nutation --fps 30 --duration 10 \
  --width 1280 --height 720 -o "$out/b.mp4")"
kill "$busy"
fps=$(awk "BEGIN{printf \"%.0f\", 300/$wall}")
row "animation 720p, one core busy" "$fps" "frames/s" ">= 60" "$(met "$fps" '>=' 60)"

# 10^4 nutation periods of the averaged equations: CVODE Adams at rtol 1e-10, and Verner 9(8)
# (ARKODE) at rtol 10^-10.9, where it is as accurate as Adams at 1e-10 (bench_dynamics
# BM_Simulate gives the errors).
long_run() {
  "$build/bench/dynamics/bench_dynamics" --benchmark_filter="BM_LongRun/$1/" \
    --benchmark_format=json >"$out/long.json" 2>/dev/null
  python3 -c "
import json; d=json.load(open('$out/long.json'))
print('%.2f' % [b['real_time'] for b in d['benchmarks'] if b.get('aggregate_name')=='median'][0])"
}
long=$(long_run 0/100)
row "10^4 nutation periods (Adams, rtol 1e-10)" "$long" s "<= 1" "$(met "$long" '<=' 1)"
long=$(long_run 2/109)
row "10^4 periods (Verner 9(8), Adams' accuracy)" "$long" s "<= 1" "$(met "$long" '<=' 1)"

# Start-up.
v=$(ms_median "$g" --version)
row "start-up: gyrophase --version" "$v" ms "<= 20" "$(met "$v" '<=' 20)"
v=$(ms_median "$g" spinup --json -)
row "start-up: gyrophase spinup --json -" "$v" ms "<= 20" "$(met "$v" '<=' 20)"

# Parameter studies (issue 15).
grid=(--vary suspension.filter.T4=0.01:0.03:100 --vary suspension.filter.n0=1:3:100)
read -r wall _ _ _ <<<"$(measure 3 "$g" sweep "${grid[@]}" --compute speeds -o "$out/s.csv")"
row "sweep: 10^4 spin-up analyses" "$wall" s "<= 2" "$(met "$wall" '<=' 2)"
read -r wall _ _ _ <<<"$(measure 3 "$g" sweep "${grid[@]}" --set 'spin.omega="stationary"' \
  --compute topology -o "$out/t.csv")"
row "sweep: 10^4 topologies" "$wall" s "<= 10" "$(met "$wall" '<=' 10)"

# Scaling laws.
"$build/bench/portrait/bench_portrait" --benchmark_filter='PortraitScaling' \
  --benchmark_format=json >"$out/scaling.json" 2>/dev/null
for law in Orbits:orbits Points:points; do
  p=$(python3 -c "
import json; d=json.load(open('$out/scaling.json'))
for b in d['benchmarks']:
  if b['name'].startswith('PortraitScaling${law%%:*}/'): print(b['${law##*:}'], b['real_time'])" | fit)
  row "scaling: portrait time ~ ${law##*:}^p" "$p" "p" "~ 1" "-"
done
for seconds in 4 8 16; do
  line=$("$g" animate --view nutation --fps 30 --duration "$seconds" --width 320 --height 180 \
    -o "$out/s$seconds.mp4" | head -1)
  frames=$((30 * seconds))
  # The per-frame phases of gyrophase's summary line: build + render + read-back.
  t=$(echo "$line" | python3 -c "
import re,sys; l=sys.stdin.read()
print(sum(float(re.search(k+r' ([0-9.e-]+) s',l).group(1)) for k in ('build','render','read-back')))")
  rss=$(/usr/bin/time -f %M "$g" animate --view nutation --fps 30 --duration "$seconds" \
    --width 320 --height 180 -o "$out/r$seconds.mp4" 2>&1 >/dev/null | tail -1)
  echo "$frames $t" >>"$out/anim_time"
  echo "$frames $rss" >>"$out/anim_rss"
done
row "scaling: animation time ~ frames^p" "$(fit <"$out/anim_time")" p "~ 1" "-"
row "scaling: animation memory ~ frames^p" "$(fit <"$out/anim_rss")" p "~ 0" "-"

echo "gyrophase benchmarks on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d)"
printf '%-44s %12s %-8s %-10s %s\n' benchmark value unit target met
for r in "${rows[@]}"; do echo "$r"; done
