#!/usr/bin/env bash
# Builds the measurement aids of docs/compile-time.md into build/ (needs build/ configured and
# toyrun_core built: cmake --build build --target toyrun_core).
set -eu
cd "$(dirname "$0")/.."
cc -shared -fPIC -O2 -o build/llvm_opts_preload.so scripts/llvm_opts_preload.c -ldl
c++ -std=c++17 -O2 -Irunner/core/include scripts/compile-estimate.cpp build/runner/core/libtoyrun_core.a \
  $(pkg-config --libs spng) -lglslang -lglslang-default-resource-limits -lMachineIndependent \
  -lGenericCodeGen -lOSDependent -lOGLCompiler -lSPIRV -lpthread -ldl -o build/compile-estimate
echo "built build/llvm_opts_preload.so build/compile-estimate"
