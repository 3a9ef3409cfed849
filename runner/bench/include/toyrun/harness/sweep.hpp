// The pieces `toyrun bench` and `toyrun stress` share: -D sweeps over a shader's knobs
// (toyrun/knobs.hpp) and their cartesian product, timing summaries, the Pareto front and box
// downsampling of supersampled renders. All pure CPU code.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "toyrun/image.hpp"
#include "toyrun/knobs.hpp"
#include "toyrun/prelude.hpp"
#include "toyrun/result.hpp"
#include "toyrun/source.hpp"

namespace toyrun {

// One -D axis: "NAME=V1,V2,...".
struct SweepAxis {
  std::string name;
  std::vector<std::string> values;
};
// Every value checked as a -D value is (check_sweep).
Result<SweepAxis> parse_sweep(const std::string& flag);
// Each of the axis's values through check_define, the check every define passes (-D, manifests):
// a line break or a final backslash is a usage error "--sweep NAME value N: ...". bench and
// stress check their axes with it too, however they were made.
Status check_sweep(const SweepAxis& axis);

// One configuration of a bench: the defines (base defines with the sweep's values set), the
// output size and the supersampling factor (rendered at factor x size, box-downsampled).
struct BenchConfig {
  std::vector<Define> defines;
  int width = 0, height = 0;
  int supersample = 1;
  // "MAX_STEPS=16 SHADOW_STEPS=32 800x450 ss2": the swept values, then size and factor where
  // they vary (`axes` names the swept macros; size/ss are shown when `show_size`/`show_ss`).
  std::string label(const std::vector<std::string>& axes, bool show_size, bool show_ss) const;
  std::string value_of(const std::string& name) const;  // "" when not defined
};

// At most this many configurations in a bench (sizes x supersampling factors x each sweep's
// values) and renders in stress's knob sweeps (each sweep's values, one sweep at a time), as a
// golden manifest holds at most 10000 cases. Counted before any configuration is built: ten
// sweeps of ten values are 10^10 configurations, which no memory holds.
inline constexpr uint64_t kMaxSweepConfigs = 10000;

// How many configurations expand_configs builds; past kMaxSweepConfigs a usage error naming the
// counts: "bench: 1 size x 1 supersampling factor x sweeps of 10 (A), 10 (B), ... values make
// 10000000000 configurations; at most 10000 are run".
Result<uint64_t> count_configs(const std::vector<SweepAxis>& axes, size_t sizes,
                               size_t supersample);
// The same for stress: the values of all its sweeps together.
Status check_stress_sweeps(const std::vector<SweepAxis>& axes);

// The cartesian product: sizes outermost, then supersampling factors, then the axes in order
// with the last axis varying fastest; count_configs's error past the limit.
Result<std::vector<BenchConfig>> expand_configs(const std::vector<Define>& base,
                                                const std::vector<SweepAxis>& axes,
                                                const std::vector<std::pair<int, int>>& sizes,
                                                const std::vector<int>& supersample);

// Median and spread of repeated measurements (milliseconds).
struct TimingStats {
  int repeats = 0;
  double median = 0, p10 = 0, p90 = 0, mad = 0, min = 0, max = 0, mean = 0;
};
// Percentiles interpolate linearly between order statistics; MAD is the median of |x - median|.
TimingStats summarize_times(std::vector<double> samples);

// points[i] = (time, error). front[i] is true when no other point is at least as fast and at
// least as accurate and strictly better in one of the two.
std::vector<bool> pareto_front(const std::vector<std::pair<double, double>>& points);

// Averages factor x factor blocks (in float, then back to the input's format, RGBA8 rounded).
// The image's size must be a multiple of the factor.
Image box_downsample(const Image& image, int factor);

}  // namespace toyrun
