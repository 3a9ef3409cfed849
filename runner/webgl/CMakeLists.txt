# webgl: what WebGL2 (ANGLE) does that the driver does not, on the wrapped GLSL text, no GL:
# WebGL's own limits (refused before glslang or the driver see the text) and the rewrites that
# give WebGL2's defined behaviour (zero-initialisation, index clamps, implicit returns, precision).
toyrun_library(webgl
  SOURCES src/webgl_limits.cpp src/webgl_limits_sizes.cpp src/webgl_limits_tree.cpp
          src/webgl_ast.cpp src/webgl_rewrite_text.cpp src/webgl_rewriter.cpp src/webgl_semantics.cpp
          src/webgl_structure.cpp
  PUBLIC toyrun_glsl
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits
  TESTS src/webgl_limits_test.cpp src/webgl_semantics_test.cpp)
