# compare: image metrics (max_abs, RMSE, SSIM, PSNR, fractions) and FLIP.
toyrun_library(compare
  SOURCES src/flip.cpp src/metrics.cpp
  PUBLIC toyrun_image
  TESTS src/flip_test.cpp src/metrics_test.cpp)
