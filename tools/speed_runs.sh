#!/bin/bash
# Runs the criterion benches N times (default 3) and appends each run's medians, in
# milliseconds, to docs/speed/runs.tsv: run number, benchmark name, median ms.
# Usage: TUTOR_GAMES101_DIR=... tools/speed_runs.sh [N] [criterion filter]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-3}
filter=${2:-}
out=docs/speed/runs.tsv
mkdir -p docs/speed
# RASTER_BENCH names a bench binary already built; else the newest one, built now.
if [ -n "${RASTER_BENCH:-}" ]; then
  exe=$RASTER_BENCH
else
  cargo bench --bench raster --no-run 2>/dev/null
  exe=$(ls -t target/release/deps/raster-* | grep -v '\.d$' | head -1)
fi
first=$(( $( (cut -f1 "$out" 2>/dev/null || true) | sort -n | tail -1 | grep . || echo 0) + 1 ))
for i in $(seq "$first" $((first + n - 1))); do
  echo "run $i of $((first + n - 1)), load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  $exe --bench --noplot $filter 2>/dev/null | awk -v r="$i" '
    /^[a-zA-Z_0-9]+\// {name=$1}
    /time:/ {
      gsub(/\[|\]/, ""); v=$(NF-3); u=$(NF-2)
      f = (u=="ns") ? 1e-6 : (u=="µs" || u=="us") ? 1e-3 : (u=="ms") ? 1 : (u=="s") ? 1000 : 0
      # Only the line with the estimate in a unit of time (not the change from the last run).
      if (f > 0) printf "%s\t%s\t%.4f\n", r, name, v*f
    }' >> "$out"
done
