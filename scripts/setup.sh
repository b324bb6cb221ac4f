#!/usr/bin/env bash
# Installs every Debian 12 package that gyrophase's build, tests and benchmarks need.
# Idempotent and quick when everything is present (dpkg is asked first, apt only if needed).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev
  libsundials-dev
  libosmesa6-dev libegl-dev libgl1-mesa-dri libgl-dev libpng-dev libfreetype-dev fonts-dejavu-core
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libavfilter-dev
  libssl-dev chromium libxml2-utils clang-format clang parallel
  libcairo2-dev poppler-utils librsvg2-bin ghostscript texlive-latex-base
  python3-dev pybind11-dev python3-numpy python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
