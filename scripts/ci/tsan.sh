#!/usr/bin/env bash
# CI leg: ThreadSanitizer over the code that runs threads: the watchdog (its thread times frames
# and compiles), the renderer's parallel front end (glslang on another thread while the driver
# compiles), session start-up (context creation beside other work) and FLIP's two threads. A
# clang build with TOYRUN_TSAN in build-tsan/ of core_tests and gl_tests only; then the unit
# tests and the GL tests that render through sessions, watchdog armed. Mesa is not instrumented:
# TSan checks toyrun's own accesses, and what Mesa does behind its API is Mesa's.
#   scripts/ci/tsan.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
build=${1:-build-tsan}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Tsan \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DTOYRUN_TSAN=ON -DTOYRUN_WERROR=OFF -DTOYRUN_BUILD_BENCHMARKS=OFF -DTOYRUN_BUILD_VIEWER=OFF >/dev/null
cmake --build "$build" -j3 --target core_tests gl_tests
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp"
symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -1 || true)
[ -n "$symbolizer" ] && export TSAN_SYMBOLIZER_PATH=$symbolizer
"$build/bin/core_tests" --gtest_brief=1
"$build/bin/gl_tests" --gtest_brief=1 \
  --gtest_filter='*StatefulFrames*:*Multipass*:*CourseScenes*:*Channels*:EglContext.*'
echo "tsan: no data race reported"
