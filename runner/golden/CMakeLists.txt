# golden: `toyrun test`: manifests, checks, accepted baselines, the suite runner (in process or
# isolated in workers), chaos checks, reports (JSON, JUnit, the review page) and report merge.
toyrun_library(golden
  SOURCES src/golden_baselines.cpp src/golden_chaos.cpp src/golden_check.cpp
          src/golden_lock.cpp
          src/golden_isolated.cpp src/golden_manifest.cpp src/golden_manifest_entry.cpp
          src/golden_report.cpp
          src/golden_runner.cpp src/golden_suite.cpp src/report_fields.cpp src/report_merge.cpp
          src/review_page.cpp src/xml.cpp
  PUBLIC toyrun_workers
  PRIVATE nlohmann_json::nlohmann_json
  TESTS src/ci_shard_test.cpp src/golden_baselines_test.cpp src/golden_check_test.cpp
        src/golden_manifest_test.cpp src/golden_report_test.cpp src/report_merge_test.cpp
        src/review_page_test.cpp src/xml_test.cpp
  TEST_TARGET harness_tests)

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
target_sources(toyrun_golden PRIVATE ${review_header})
target_include_directories(toyrun_golden PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
