// The checks of a golden case: a metric of the comparison between a render and its golden,
// bounded above (max_abs, rmse, fraction_over, mean_diff, stddev_diff, flip, flip_pNN) or below
// (psnr, ssim).
// A case's checks are combined with AND.
#pragma once

#include <string>
#include <vector>

#include "toyrun/flip.hpp"
#include "toyrun/image.hpp"
#include "toyrun/metrics.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

// kFlip: the mean LDR-FLIP error (flip.hpp); kFlipPercentile ("flip_pNN"): its NN-th
// percentile, NN an integer 0-100 kept in Check::threshold. Both are computed only when a check
// asks for them (FLIP costs far more than the other metrics).
enum class Metric {
  kMaxAbs,
  kRmse,
  kPsnr,
  kSsim,
  kFractionOver,
  kMeanDiff,
  kStddevDiff,
  kFlip,
  kFlipPercentile
};
const char* to_string(Metric metric);  // "flip_p" for kFlipPercentile: see metric_name
Result<Metric> parse_metric(const std::string& name);  // ErrorKind::kUsage, listing the names
bool is_flip(Metric metric);
// psnr and ssim must stay at or above their bound; every other metric at or below.
bool is_lower_bound(Metric metric);

// Which values a metric looks at: all of R, G, B (as compare_images does) or one channel.
enum class CheckChannel { kAll, kR, kG, kB, kA };
const char* to_string(CheckChannel channel);
Result<CheckChannel> parse_check_channel(const std::string& name);  // all|r|g|b|a

inline constexpr double kDefaultDiffThreshold = 1.0 / 255.0;

struct Check {
  Metric metric = Metric::kMaxAbs;
  CheckChannel channel = CheckChannel::kAll;
  double bound = 0;                          // max, or min for psnr/ssim
  double threshold = kDefaultDiffThreshold;  // fraction_over: "differs by more than";
                                             // flip_pNN: the percentile NN

  // "ssim >= 0.99", "fraction_over(>0.0392) <= 0.001", "mean_diff[r] <= 0.01".
  std::string describe() const;
};

// The metric's name as checks spell it: "flip_p95" for a 95th-percentile FLIP check, else
// to_string(check.metric).
std::string metric_name(const Check& check);

// Sets check.metric (and, for flip_pNN, check.threshold) from a metric name: the names of
// parse_metric and flip_pNN with NN an integer 0-100. ErrorKind::kUsage listing the names.
Status parse_check_metric(const std::string& name, Check& check);

// A check's bound (and threshold) must be finite and satisfiable: no metric is below 0, ssim is
// at most 1 and fraction_over at most 1. The error (ErrorKind::kUsage) names the value and why:
// "-1 can never be met: rmse is never below 0".
Status check_bound(const Check& check);

// The compact form used by `toyrun compare --check`: METRIC[.CHANNEL][@THRESHOLD](<=|>=)VALUE,
// e.g. "ssim>=0.99", "max_abs<=0.02", "fraction_over@0.05<=0.001", "mean_diff.r<=0.01".
// The operator must match the metric's direction.
Result<Check> parse_check_spec(const std::string& text);

struct CheckOutcome {
  Check check;
  double value = 0;  // measured
  bool ok = false;
  // How much of the tolerance the value uses: 0 = identical, 1 = at the bound, > 1 failed.
  double budget_used() const;
  // "ssim 0.9512 < min 0.99" or "max_abs 0.0118 <= max 0.02".
  std::string message() const;
};

// Measures every check of `checks` between two images of the same size (kInput otherwise).
// `all` receives the full comparison over RGB (threshold 1/255) for reports. FLIP is computed
// (once, with `flip_options`) only when a check is a flip one; then `flip`, when given, receives
// its error map (it is left empty otherwise).
Result<std::vector<CheckOutcome>> evaluate_checks(const Image& actual, const Image& golden,
                                                  const std::vector<Check>& checks,
                                                  Comparison* all = nullptr,
                                                  const FlipOptions& flip_options = {},
                                                  FlipResult* flip = nullptr);

// The fraction of pixels where any of the selected channels differs by more than `threshold`.
double fraction_over(const Image& actual, const Image& golden, double threshold,
                     CheckChannel channel);

}  // namespace toyrun
