# bench tests (owned by the bench work): `toyrun info`, the skips, `toyrun bench` and
# `toyrun stress`, through the binary and the core. GL tests: they render.
add_executable(bench_tests bench_cli_bench_test.cpp info_skip_test.cpp)
target_link_libraries(bench_tests PRIVATE test_support GTest::gtest_main)
add_dependencies(bench_tests toyrun)
toyrun_discover_tests(bench_tests LABELS gl bench cli TIMEOUT 300)

add_executable(stress_tests stress_cli_stress_test.cpp)
target_link_libraries(stress_tests PRIVATE test_support GTest::gtest_main)
add_dependencies(stress_tests toyrun)
target_compile_definitions(stress_tests PRIVATE
  TOYRUN_BENCH_SHADERS="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
toyrun_discover_tests(stress_tests LABELS gl stress cli TIMEOUT 300)
