#!/usr/bin/env bash
# Time-boxed libFuzzer runs of every target in tests/fuzz, built by scripts/ci/sanitize.sh (run it
# first). Each run starts from the committed seeds (tests/fuzz/corpus/<target>/, never written
# to) and keeps what it finds in BUILD/fuzz/<target>/; a crash, leak, UB report or timeout
# stops the script with the input saved as BUILD/fuzz/crash-<target>-* to reproduce with
# `BUILD/bin/<target> FILE`.
# Usage: scripts/ci/fuzz-smoke.sh [SECONDS_PER_TARGET (12)] [BUILD_DIR (build-asan)] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
seconds=${1:-12}
build=${2:-build-asan}
shift $(($# > 2 ? 2 : $#))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_source fuzz_manifest fuzz_scene_json fuzz_check fuzz_png fuzz_report_merge fuzz_sweep fuzz_include fuzz_cube_faces fuzz_volume)

export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -1 || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH=$symbolizer

mkdir -p "$build/fuzz"
status=0
for t in "${targets[@]}"; do
  corpus=$build/fuzz/$t
  mkdir -p "$corpus"
  seeds=("$root/tests/fuzz/corpus/$t")
  [ -d "$root/tests/fuzz/regressions/$t" ] && seeds+=("$root/tests/fuzz/regressions/$t")
  log=$build/fuzz/$t.log
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: ASan's shadow plus the largest
  # image the decoder accepts (64 Mpixels) fits in 3 GB.
  if "$build/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=3072 \
    -print_final_stats=1 -artifact_prefix="$build/fuzz/crash-$t-" "$corpus" "${seeds[@]}" \
    >"$log" 2>&1; then
    echo "fuzz-smoke: $t: $(grep -E '^#[0-9]+' "$log" | tail -1 | sed 's/  */ /g')"
    grep -E 'stat::number_of_executed_units' "$log" | sed "s/^/fuzz-smoke: $t: /" || true
  else
    echo "fuzz-smoke: $t FAILED (log: $log)"
    grep -E -A30 'ERROR:|runtime error|SUMMARY|Test unit written' "$log" | head -60
    status=1
  fi
done
exit $status
