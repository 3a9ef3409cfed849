// Pixel statistics of one image and the metrics between an image and its golden. Values are on
// the [0, 1] scale (RGBA8 is divided by 255) for channels R, G, B, A.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "toyrun/flip.hpp"
#include "toyrun/image.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

inline constexpr int kHistogramBins = 256;

struct ChannelStats {
  double mean = 0, stddev = 0, min = 0, max = 0;
  std::array<uint32_t, kHistogramBins> histogram{};  // values clamped to [0,1], 256 bins
};

struct NonFinite {
  uint64_t nan_count = 0, inf_count = 0;
  int first_x = -1, first_y = -1;  // first non-finite pixel, y = 0 the top row; -1: none
};

struct ImageStats {
  int width = 0, height = 0;
  std::array<ChannelStats, 4> channels;
  NonFinite non_finite;  // only float images can have any
};

// One pass over the pixels. Non-finite values are counted and left out of the other figures.
ImageStats compute_stats(const Image& image);

// The difference of two channel values, as every metric counts it: |a - b| between numbers; 0
// between two non-finite values of one class (NaN and NaN, +Inf and +Inf, -Inf and -Inf), which
// match; +Inf where the classes differ (NaN or an Inf against a number, NaN against an Inf, +Inf
// against -Inf): the largest difference, over every threshold.
inline double value_difference(double a, double b) {
  if (std::isfinite(a) && std::isfinite(b)) return std::fabs(a - b);
  const bool same_class = std::isnan(a) ? std::isnan(b) : a == b;
  return same_class ? 0.0 : HUGE_VAL;
}

struct CompareOptions {
  double threshold = 1.0 / 255.0;  // a pixel "differs" when any RGB channel differs by more
  bool include_alpha = false;      // alpha is 1 in Image passes; off by default
  // Also the mean LDR-FLIP error (flip.hpp): off by default, it costs 4-8x the other metrics.
  bool flip = false;
  double flip_pixels_per_degree = kFlipDefaultPixelsPerDegree;
};

struct Comparison {
  double max_abs = 0;                   // over RGB (and A if included)
  double rmse = 0;                      // over all compared channel values
  double psnr = 0;                      // dB, peak 1.0; +inf when identical
  double ssim = 1;                      // mean SSIM of the luma, 11x11 Gaussian, sigma 1.5
  double fraction_over = 0;             // fraction of pixels with any channel diff > threshold
  std::array<double, 4> mean_diff{};    // actual.mean - golden.mean per channel
  std::array<double, 4> stddev_diff{};  // actual.stddev - golden.stddev per channel
  int worst_x = -1, worst_y = -1;       // pixel of max_abs
  std::optional<double> flip;           // mean FLIP, only with CompareOptions::flip
};

// Images must have the same size (ErrorKind::kInput otherwise, naming both sizes).
Result<Comparison> compare_images(const Image& actual, const Image& golden,
                                  const CompareOptions& options = {});

// A heatmap of |actual - golden| (max over channels), black = equal, scaled so that `scale`
// maps to full red-yellow-white.
Image difference_heatmap(const Image& actual, const Image& golden, double scale = 0.1);

}  // namespace toyrun
