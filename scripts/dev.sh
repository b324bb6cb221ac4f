#!/usr/bin/env bash
# The README's two commands:
#   scripts/dev.sh run    set up, build (release preset), run the main job on the default scene
#   scripts/dev.sh test   set up, build (release preset), run the whole test suite with ctest
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

mode=${1:-run}
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release

case "$mode" in
  run)  ./build/release/src/cli/gyrophase "${@:2:-spinup}" ;;
  test) ctest --preset release "${@:2}" ;;
  *)    echo "usage: scripts/dev.sh run|test [args...]" >&2; exit 2 ;;
esac
