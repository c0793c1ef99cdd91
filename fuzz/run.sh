#!/usr/bin/env bash
# Runs the fuzz targets: `fuzz/run.sh SECONDS [TARGET ...]` (default: all four), one after the
# other, each for SECONDS, from the corpus in fuzz/corpus/TARGET (not committed) and the
# committed seeds in fuzz/seeds/TARGET. Exits non-zero as soon as a target finds a crash, a
# timeout or an out-of-memory input; libFuzzer leaves it in fuzz/artifacts/TARGET/.
# Add a crash to tests/fuzz_regressions/TARGET/ once it is fixed: `cargo test` replays them.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: fuzz/run.sh SECONDS [TARGET ...]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(clip_draw scene_raster obj_render image_texture)
# No sanitizer: the tutor has no unsafe code, and without ASan a target runs some 3 times
# faster. Debug assertions on, so that an integer overflow is a crash too.
flags=(-s none --debug-assertions)
cargo +nightly fuzz build "${flags[@]}"
mkdir -p fuzz/logs
for t in "${targets[@]}"; do
  mkdir -p "fuzz/corpus/$t"
  echo "== fuzz $t for ${seconds} s"
  status=0
  cargo +nightly fuzz run "${flags[@]}" "$t" "fuzz/corpus/$t" "fuzz/seeds/$t" -- \
    -max_total_time="$seconds" -max_len=8192 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
    >"fuzz/logs/$t.log" 2>&1 || status=$?
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^Done|panicked|SUMMARY|Test unit written" "fuzz/logs/$t.log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 30 "fuzz/logs/$t.log"
    echo "fuzz $t FAILED (exit $status): the input is in fuzz/artifacts/$t/"
    exit 1
  fi
  echo "fuzz $t: corpus $(find "fuzz/corpus/$t" -type f | wc -l) inputs"
done
