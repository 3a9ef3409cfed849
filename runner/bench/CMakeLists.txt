# bench: `toyrun bench` (run time against error over -D sweeps), `toyrun stress` (numerical
# stability), their reports and SVG plots.
toyrun_library(bench
  SOURCES src/bench.cpp src/bench_report.cpp src/plot_svg.cpp src/stress.cpp
          src/stress_chaos.cpp src/stress_report.cpp src/stress_sweeps.cpp src/sweep.cpp
  PUBLIC toyrun_golden
  PRIVATE nlohmann_json::nlohmann_json
  TESTS src/bench_report_test.cpp src/stress_test.cpp src/sweep_test.cpp
  TEST_TARGET harness_tests)
