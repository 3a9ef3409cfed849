# libFuzzer targets (TOYRUN_FUZZ=ON, clang): each feeds its input to one of the project's parsers
# through its public entry point. Seeds: corpus/<target>/ (scripts/ci/fuzz-corpus.sh rebuilds them
# from the project's own files); inputs that once crashed: regressions/<target>/.
# Time-boxed runs: scripts/ci/fuzz-smoke.sh. CTest (label fuzz) runs every target once over its
# seeds and regressions, so a fixed crash stays fixed in the sanitizer build.
set(toyrun_fuzz_targets
  fuzz_source:toyrun_glsl
  fuzz_manifest:toyrun_harness
  fuzz_scene_json:toyrun_scene
  fuzz_check:toyrun_harness
  fuzz_png:toyrun_image
  fuzz_report_merge:toyrun_harness
  fuzz_sweep:toyrun_bench
  fuzz_include:toyrun_glsl
  fuzz_cube_faces:toyrun_glsl
  fuzz_volume:toyrun_image)

foreach(entry IN LISTS toyrun_fuzz_targets)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 target)
  list(GET parts 1 library)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  add_test(NAME fuzz/${target} COMMAND ${target} -runs=0 ${inputs})
  set_tests_properties(fuzz/${target} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
