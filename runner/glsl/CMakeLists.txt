# glsl: GLSL text tooling, no GL: sources, directives and includes, the token scanner, the
# site's prelude, diagnostics, glslang validation and macro expansion, knobs, the compile policy.
# WebGL's limits and rewrites are runner/webgl's.
toyrun_library(glsl
  SOURCES src/channel.cpp src/compile_policy.cpp src/diagnostics.cpp src/glsl_scan.cpp
          src/glsl_scan_eval.cpp src/knobs.cpp src/prelude.cpp src/preprocess.cpp src/source.cpp
          src/validate.cpp
  PUBLIC toyrun_base
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits
  TESTS src/channel_test.cpp src/compile_policy_test.cpp src/diagnostics_test.cpp
        src/glsl_scan_test.cpp src/knobs_test.cpp src/prelude_test.cpp src/source_test.cpp
        src/preprocess_test.cpp src/validate_test.cpp)
