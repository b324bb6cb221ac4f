#!/usr/bin/env bash
# The README's two commands:
#   scripts/dev.sh run [ARGS]   set up, build (release preset), run gyrophase ARGS
#                               (default: the main job on the built-in default scene)
#   scripts/dev.sh test [ARGS]  set up, build (release preset), run the whole suite with ctest
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mode=${1:-run}
[ $# -gt 0 ] && shift
case "$mode" in run|test) ;; *) echo "usage: scripts/dev.sh run|test [args...]" >&2; exit 2 ;; esac

bash scripts/setup.sh
# CI (CI=true) builds with -Werror: a warning fails the run there.
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake --preset release -DGYROPHASE_WERROR=$werror >/dev/null
cmake --build --preset release

if [ "$mode" = run ]; then
  [ $# -gt 0 ] || set -- portrait
  exec ./build/release/src/cli/gyrophase "$@"
fi
exec ctest --preset release "$@"
