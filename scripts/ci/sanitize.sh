#!/usr/bin/env bash
# The sanitizer leg of CI: an ASan+UBSan build (clang, -O1, TOYRUN_SANITIZE and TOYRUN_FUZZ, in
# build-asan/) of only what its tests need, then the unit tests, the CLI tests (cli_tests and the
# exact-text error cases), a few golden cases and one pass of each fuzz target over its seeds.
# Mesa's own leaks are suppressed by tests/sanitizers/lsan.supp; leak checking stays on for
# toyrun's code. Usage: scripts/ci/sanitize.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
build=${1:-build-asan}
start=$(date +%s)

# -O1 keeps the build and the tests fast; line tables are enough for symbolized stacks. (-O0
# compiles a third faster, golden_runner.cpp 10.8 s against 17.3 s, but errors/lecture_typo then
# prints another second glslang error: not yet understood, so -O1 stays.)
# Warnings stay warnings here: clang's set differs from GCC's, which the normal build checks.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DTOYRUN_SANITIZE=ON -DTOYRUN_FUZZ=ON -DTOYRUN_WERROR=OFF \
  -DTOYRUN_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j3 --target toyrun core_tests harness_tests cli_tests \
  fuzz_source fuzz_manifest fuzz_scene_json fuzz_check fuzz_png fuzz_report_merge \
  fuzz_sweep fuzz_include fuzz_cube_faces fuzz_volume
built=$(date +%s)

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -1 || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH=$symbolizer

# unit: core_tests and harness_tests; cli: cli_tests and tests/errors; fuzz: every target over
# its seeds and regressions; golden: the 160x90 cases on EGL and one on OSMesa.
# CompileTimeout.HeavyShapes checks that heavy shaders compile within the default 10 s limit, a
# time the sanitizers' slowdown (in glslang and toyrun's own passes) can exceed on 2 cores.
ctest --test-dir "$build" -j2 --output-on-failure -L 'unit|cli|fuzz' \
  -E 'NOT_BUILT|CompileTimeout.HeavyShapesRenderWithinTheDefaultLimit'
ctest --test-dir "$build" -j2 --output-on-failure -L golden -R 'golden/.*/160x90/.*/egl$|golden/raymarch/160x90/t0/osmesa'
end=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((end - built)) s"
