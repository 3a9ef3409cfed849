# The harness: golden manifests, the suite runner, checks, reports, bench, sweeps, stress and
# plots. It renders through a caller-owned toyrun::Session (or SessionPool) and never creates a
# context itself.
add_library(toyrun_harness STATIC
  src/batch.cpp
  src/diagnostics_json.cpp
  src/bench.cpp
  src/bench_report.cpp
  src/ci_shard.cpp
  src/golden_baselines.cpp
  src/golden_chaos.cpp
  src/golden_check.cpp
  src/golden_manifest.cpp
  src/golden_report.cpp
  src/golden_isolated.cpp
  src/golden_runner.cpp
  src/plot_svg.cpp
  src/report_merge.cpp
  src/review_page.cpp
  src/stress.cpp
  src/stress_chaos.cpp
  src/stress_report.cpp
  src/stress_sweeps.cpp
  src/sweep.cpp
  src/worker.cpp
  src/xml.cpp)
target_include_directories(toyrun_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The review page's HTML, CSS and JS are files in review/, built in as string literals.
set(review_assets page.html review.css review.js)
set(review_inputs "kPageHtml=${CMAKE_CURRENT_SOURCE_DIR}/review/page.html"
                  "kReviewCss=${CMAKE_CURRENT_SOURCE_DIR}/review/review.css"
                  "kReviewJs=${CMAKE_CURRENT_SOURCE_DIR}/review/review.js")
list(TRANSFORM review_assets PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/review/)
set(review_header ${CMAKE_CURRENT_BINARY_DIR}/generated/review_assets.hpp)
string(REPLACE ";" "|" review_inputs_arg "${review_inputs}")  # embed_text.cmake splits at |
add_custom_command(OUTPUT ${review_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${review_header} -DNAMESPACE=toyrun::review_assets
          "-DINPUTS=${review_inputs_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${review_assets} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the review page's HTML, CSS and JS"
  VERBATIM)
target_sources(toyrun_harness PRIVATE ${review_header})
target_include_directories(toyrun_harness PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(toyrun_harness PRIVATE TOYRUN_VERSION="${PROJECT_VERSION}")
target_link_libraries(toyrun_harness PUBLIC toyrun_core PRIVATE nlohmann_json::nlohmann_json)

if(TOYRUN_BUILD_TESTS)
  add_executable(harness_tests
    src/batch_test.cpp
    src/bench_report_test.cpp
    src/ci_shard_test.cpp
    src/golden_baselines_test.cpp
    src/golden_check_test.cpp
    src/golden_manifest_test.cpp
    src/golden_report_test.cpp
    src/report_merge_test.cpp
    src/review_page_test.cpp
    src/stress_test.cpp
    src/sweep_test.cpp
    src/worker_test.cpp
    src/xml_test.cpp)
  target_include_directories(harness_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(harness_tests PRIVATE toyrun_harness GTest::gtest GTest::gtest_main
                                              nlohmann_json::nlohmann_json)
  target_compile_definitions(harness_tests PRIVATE
    TOYRUN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  toyrun_discover_tests(harness_tests LABELS unit TIMEOUT 60)
endif()
