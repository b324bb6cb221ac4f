#!/usr/bin/env bash
# The scene fuzzer (tests/fuzz/scene_fuzzer.cpp): builds the fuzz preset (clang's libFuzzer with
# AddressSanitizer + UBSan) and runs it from the seed corpus assets/scenes/*.toml with the scene
# dictionary, for RUNS inputs (default 4000; about a minute on 2 cores) from a fixed seed, so a
# run is reproducible. Any crash, sanitizer report, internal error (exit 1), undocumented null
# or an input over 20 s fails the script and leaves the input in build/fuzz/artifacts/.
# Usage: scripts/fuzz.sh [RUNS] [extra libFuzzer flags]; run by CI after the README's test
# command, which has installed the packages (clang among them).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs=${1:-4000}
shift || true
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake --preset fuzz -DGYROPHASE_WERROR=$werror >/dev/null
cmake --build --preset fuzz
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp assets/scenes/*.toml "$corpus"/
mkdir -p build/fuzz/artifacts
ASAN_OPTIONS=detect_leaks=0 build/fuzz/tests/fuzz/scene_fuzzer -seed=1 -runs="$runs" \
  -max_len=4096 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
  -dict=tests/fuzz/scene.dict -artifact_prefix=build/fuzz/artifacts/ "$@" "$corpus"
