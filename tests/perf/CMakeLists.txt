# Google Benchmark programs (not CTest tests: speed is measured, never asserted).
if(TOYRUN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(render_bench render_bench.cpp)
  target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/runner/core/src)
  target_link_libraries(render_bench PRIVATE toyrun_core benchmark::benchmark)
  target_compile_definitions(render_bench PRIVATE TOYRUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
