#!/usr/bin/env bash
# Builds the measurement aids of docs/compile-time.md into build/ (needs build/ configured and
# toyrun_glsl built: cmake --build build --target toyrun_glsl).
set -eu
cd "$(dirname "$0")/.."
cc -shared -fPIC -O2 -o build/llvm_opts_preload.so scripts/llvm_opts_preload.c -ldl
c++ -std=c++17 -O2 -Irunner/base/include -Irunner/glsl/include scripts/compile-estimate.cpp \
  build/runner/glsl/libtoyrun_glsl.a build/runner/base/libtoyrun_base.a \
  $(pkg-config --libs spng) -lglslang -lglslang-default-resource-limits -lMachineIndependent \
  -lGenericCodeGen -lOSDependent -lOGLCompiler -lSPIRV -lpthread -ldl -o build/compile-estimate
echo "built build/llvm_opts_preload.so build/compile-estimate"
