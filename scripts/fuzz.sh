#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS from the committed seed corpus (fuzz/corpus/NAME) plus
# what earlier runs found (BUILD/corpus/NAME), then replays every committed regression input
# (fuzz/regressions/NAME). Exits non-zero on a finding; the crashing input lands in
# BUILD/findings/NAME/. Usage: scripts/fuzz.sh BUILD_DIR SECONDS
set -euo pipefail
build=$1
seconds=$2
root=$(cd "$(dirname "$0")/.." && pwd)
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_odr_violation=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/ubsan.supp
for name in map model checkpoint; do
  bin="$build/bin/fuzz_$name"
  mkdir -p "$build/corpus/$name" "$build/findings/$name"
  if [ -d "$root/fuzz/regressions/$name" ] && [ -n "$(ls -A "$root/fuzz/regressions/$name")" ]; then
    "$bin" -runs=0 "$root/fuzz/regressions/$name"/* >"$build/findings/$name/regressions.log" 2>&1 \
      || { echo "fuzz: fuzz_$name fails a committed regression input (see $build/findings/$name/regressions.log)" >&2; exit 1; }
  fi
  echo "fuzz: fuzz_$name for ${seconds} s" >&2
  "$bin" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$name/" "$build/corpus/$name" "$root/fuzz/corpus/$name" \
    >"$build/findings/$name/fuzz.log" 2>&1 \
    || { tail -40 "$build/findings/$name/fuzz.log" >&2; echo "fuzz: fuzz_$name found a failure (input in $build/findings/$name/)" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$build/findings/$name/fuzz.log" | sed "s/^/fuzz: fuzz_$name /" >&2
done
