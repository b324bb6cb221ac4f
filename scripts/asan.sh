#!/usr/bin/env bash
# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset: a debug
# build, leaks that Mesa and LLVM keep until exit suppressed by cmake/lsan.supp). Run by CI
# after the README's test command, which has installed the packages.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake --preset asan -DGYROPHASE_WERROR=$werror >/dev/null
cmake --build --preset asan
ctest --preset asan "$@"
