// LDR-FLIP (Andersson, Nilsson, Akenine-Moeller, Oskarsson, Astroem, Fairchild 2020, "FLIP: A
// Difference Evaluator for Alternating Images"): a per-pixel perceptual error in [0, 1] between a
// test image and a reference, for images viewed on a monitor at a given pixels-per-degree.
//
// Pipeline (flip.cpp has the details): sRGB -> linear RGB -> YCxCz; each channel filtered with
// its contrast sensitivity function (Gaussian sums sized from pixels per degree); back to linear
// RGB, clamped; CIELAB with the Hunt adjustment; HyAB distance ^ 0.7, remapped to [0, 1] with
// cmax (green-blue distance), pc = 0.4, pt = 0.95. Edges and points of the achromatic channel
// (first and second derivative of a Gaussian, w = 0.082 degrees) give a feature difference
// dF = (max(edge diff, point diff) / sqrt 2) ^ 0.5, and the error is colour ^ (1 - dF).
#pragma once

#include <cmath>
#include <vector>

#include "toyrun/image.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

// Pixels per degree of visual angle for a monitor `monitor_width_m` wide showing
// `resolution_x_px` pixels across, seen from `distance_m`.
inline double flip_pixels_per_degree(double distance_m, double resolution_x_px,
                                     double monitor_width_m) {
  return distance_m * (resolution_x_px / monitor_width_m) * (3.14159265358979323846 / 180.0);
}

// The paper's default: 0.7 m from a 0.7 m wide 3840 px monitor, about 67.02 px per degree.
inline const double kFlipDefaultPixelsPerDegree = flip_pixels_per_degree(0.7, 3840.0, 0.7);

struct FlipOptions {
  double pixels_per_degree = kFlipDefaultPixelsPerDegree;  // finite, > 0
  bool keep_terms = false;  // also return the colour and feature terms per pixel
};

struct FlipResult {
  int width = 0, height = 0;
  std::vector<float> error;  // width * height, row major, y = 0 the top row, each in [0, 1]
  double mean = 0;           // plain mean of `error` (0 for an empty image)
  // With FlipOptions::keep_terms (else empty): the remapped colour difference and the feature
  // difference dF per pixel, error = colour^(1 - dF) (1 at a pixel whose non-finite values do
  // not match, both terms 1).
  std::vector<float> colour, feature;
};

// The FLIP error of `test` against `reference` (same size: ErrorKind::kInput otherwise, naming
// both sizes; a bad pixels_per_degree: ErrorKind::kUsage naming it). RGB is read as sRGB-encoded
// values; float images are clamped to [0, 1] (LDR-FLIP). A non-finite R, G or B counts as 0 in
// the filters; where it matches the other image's (the same class: NaN and NaN, +Inf and +Inf,
// -Inf and -Inf; value_difference in metrics.hpp) the pixel is compared as usual, else its error
// is 1. Alpha is ignored.
Result<FlipResult> compute_flip(const Image& test, const Image& reference,
                                const FlipOptions& options = {});

// The p-th percentile (p in [0, 100]) of the per-pixel errors, unweighted: every pixel counts
// once, linear interpolation between the two nearest order statistics (p = 50 is the median,
// 100 the maximum). 0 for an empty result; p is clamped to [0, 100].
double flip_percentile(const FlipResult& flip, double p);

// The error map in a magma-like colour map (black/purple 0 -> orange -> pale yellow 1), RGBA8.
Image flip_heatmap(const FlipResult& flip);

}  // namespace toyrun
