#!/usr/bin/env bash
# Peak memory, wall time and exit status of gyrophase on the hostile inputs of issue 11 (PNG
# bombs, absurd work requests, a stiff scene, devices and FIFOs as inputs). Each case must end
# with exit 2 (a documented limit or a user error; `hash --compare` 1, a mismatch) in bounded
# memory; a table goes to stdout.
# Usage: bench/scripts/hostile_inputs.sh [path/to/gyrophase] (default build/release/src/cli/gyrophase)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
G=$(realpath "${1:-build/release/src/cli/gyrophase}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# PNGs: one declaring W×H RGBA pixels with no data; a real W×H grey image of zeros.
python3 - <<'PY'
import struct, zlib
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
def png(w, h, colour, body):
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour, 0, 0, 0)) \
        + chunk(b"IDAT", body) + chunk(b"IEND", b"")
open("declares_20000.png", "wb").write(png(20000, 20000, 6, zlib.compress(b"")))
open("declares_100000.png", "wb").write(png(100000, 100000, 6, zlib.compress(b"")))
z = zlib.compressobj(9); row = bytes(30001); body = b"".join(z.compress(row) for _ in range(30000)) + z.flush()
open("zeros_30000.png", "wb").write(png(30000, 30000, 0, body))
open("wide.png", "wb").write(png(100000, 1, 0, zlib.compress(bytes(100001))))
open("tall.png", "wb").write(png(1, 100000, 0, zlib.compress(bytes(2 * 100000))))
PY
cat > stiff.toml <<'T'
[rotor]
unbalance = 1e12
[suspension]
gain = 1e-12
[spin]
n = [0.6, 0.3, 0.74]
T
mkfifo fifo.toml
mkdir dir.toml

printf "%-52s %6s %9s %11s\n" case exit "wall s" "peak MiB"
run() {
  local name=$1
  shift
  /usr/bin/time -f "%e %M" -o time.txt timeout 60 "$@" >/dev/null 2>err.txt
  local status=$?
  read -r wall kib < <(tail -n 1 time.txt)
  printf "%-52s %6s %9s %11.1f\n" "$name" "$status" "$wall" "$(awk "BEGIN { print $kib / 1024 }")"
}
run "hash: 90-byte PNG declaring 20000x20000" "$G" hash declares_20000.png
run "hash: PNG header declaring 100000x100000" "$G" hash declares_100000.png
run "hash: $(($(stat -c %s zeros_30000.png) / 1024)) KiB PNG of 30000x30000 pixels" "$G" hash zeros_30000.png
run "hash --compare 100000x1 / 1x100000 (1: mismatch)" "$G" hash wide.png --compare tall.png
run "portrait --orbits 1000000" "$G" portrait --orbits 1000000 -o p.png
run "portrait --levels (10000 levels)" "$G" portrait --levels "$(seq -s, 1 10000)" -o p.png
run "simulate --t-end 1e4 --dt 1e-4 --json (1e8 rows)" "$G" simulate --t-end 1e4 --dt 1e-4 --json s.json
run "animate --periods 1e6" "$G" animate --periods 1e6 -o a.mp4
run "animate --view spinup --t-end 1e10" "$G" animate --view spinup --t-end 1e10 -o a.mp4
run "simulate: unbalance 1e12, gain 1e-12 (stiff)" "$G" simulate stiff.toml --t-end 0.5
run "simulate --t-end 1e308" "$G" simulate --t-end 1e308
run "portrait /dev/zero" "$G" portrait /dev/zero --json p.json
run "portrait FIFO (no writer)" "$G" portrait fifo.toml --json p.json
run "portrait DIRECTORY" "$G" portrait dir.toml --json p.json
run "portrait --dpi 1e9" "$G" portrait --dpi 1e9 -o p.png
run "animate --duration 1e308" "$G" animate --duration 1e308 -o a.mp4
