# bench tests (owned by the bench work): `toyrun info`, the skips, `toyrun bench` and
# `toyrun stress`, through the binary and the core. GL tests: they render.
file(GLOB bench_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench_test.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/info_*_test.cpp)
add_executable(bench_tests ${bench_tests})
target_link_libraries(bench_tests PRIVATE test_support GTest::gtest_main)
add_dependencies(bench_tests toyrun)
gtest_discover_tests(bench_tests TEST_LIST bench_test_names PROPERTIES TIMEOUT 300
                     DISCOVERY_TIMEOUT 30)

file(GLOB stress_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_stress_test.cpp)
if(stress_tests)
add_executable(stress_tests ${stress_tests})
target_link_libraries(stress_tests PRIVATE test_support GTest::gtest_main)
add_dependencies(stress_tests toyrun)
target_compile_definitions(stress_tests PRIVATE
  TOYRUN_BENCH_SHADERS="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
gtest_discover_tests(stress_tests TEST_LIST stress_test_names PROPERTIES TIMEOUT 300
                     DISCOVERY_TIMEOUT 30)
endif()

# Several labels per test: gtest_discover_tests flattens a list-valued LABELS property, so the
# labels are set by a script that runs after the discovered tests are included.
set(bench_labels_script ${CMAKE_CURRENT_BINARY_DIR}/bench_labels.cmake)
file(WRITE ${bench_labels_script}
  "if(bench_test_names)\n"
  "  set_tests_properties(\${bench_test_names} PROPERTIES LABELS \"gl;bench;cli\")\n"
  "endif()\n"
  "if(stress_test_names)\n"
  "  set_tests_properties(\${stress_test_names} PROPERTIES LABELS \"gl;stress;cli\")\n"
  "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${bench_labels_script})
