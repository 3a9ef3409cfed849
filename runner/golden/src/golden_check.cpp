#include "toyrun/harness/golden_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>

#include "toyrun/strict_number.hpp"

namespace toyrun {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct MetricName {
  Metric metric;
  const char* name;
};
constexpr std::array<MetricName, 9> kMetricNames = {{{Metric::kMaxAbs, "max_abs"},
                                                     {Metric::kRmse, "rmse"},
                                                     {Metric::kPsnr, "psnr"},
                                                     {Metric::kSsim, "ssim"},
                                                     {Metric::kFractionOver, "fraction_over"},
                                                     {Metric::kMeanDiff, "mean_diff"},
                                                     {Metric::kStddevDiff, "stddev_diff"},
                                                     {Metric::kFlip, "flip"},
                                                     {Metric::kFlipPercentile, "flip_p"}}};
constexpr const char* kMetricList =
    "max_abs, rmse, psnr, ssim, fraction_over, mean_diff, stddev_diff, flip or flip_pNN "
    "(NN = 0-100)";

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

int channel_index(CheckChannel c) { return static_cast<int>(c) - 1; }  // kR = 0

// One channel of an image copied into R, G and B (alpha 1), so that compare_images' RGB metrics
// and its luma SSIM measure that channel alone.
Image single_channel(const Image& image, int c) {
  Image out = Image::make(image.width, image.height, PixelFormat::kRGBA32F);
  float* dst = out.floats();
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x, dst += 4) {
      const float v = image.at(x, y, c);
      dst[0] = dst[1] = dst[2] = v;
      dst[3] = 1.0f;
    }
  }
  return out;
}

double pick(const Comparison& cmp, const Check& check) {
  switch (check.metric) {
    case Metric::kMaxAbs:
      return cmp.max_abs;
    case Metric::kRmse:
      return cmp.rmse;
    case Metric::kPsnr:
      return cmp.psnr;
    case Metric::kSsim:
      return cmp.ssim;
    case Metric::kFractionOver:
      return cmp.fraction_over;
    case Metric::kFlip:
    case Metric::kFlipPercentile:
      return 0;  // evaluate_checks measures these from the FLIP map
    case Metric::kMeanDiff:
    case Metric::kStddevDiff: {
      const auto& d = check.metric == Metric::kMeanDiff ? cmp.mean_diff : cmp.stddev_diff;
      if (check.channel != CheckChannel::kAll) return std::abs(d[channel_index(check.channel)]);
      return std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
    }
  }
  return 0;
}

}  // namespace

const char* to_string(Metric metric) {
  for (const auto& m : kMetricNames) {
    if (m.metric == metric) return m.name;
  }
  return "?";
}

Result<Metric> parse_metric(const std::string& name) {
  for (const auto& m : kMetricNames) {
    if (name == m.name && m.metric != Metric::kFlipPercentile) return m.metric;
  }
  return make_error(ErrorKind::kUsage,
                    "unknown metric '" + name + "' (expected " + kMetricList + ")");
}

bool is_flip(Metric metric) { return metric == Metric::kFlip || metric == Metric::kFlipPercentile; }

std::string metric_name(const Check& check) {
  if (check.metric != Metric::kFlipPercentile) return to_string(check.metric);
  return "flip_p" + std::to_string(static_cast<int>(check.threshold));
}

Status parse_check_metric(const std::string& name, Check& check) {
  const std::string prefix = "flip_p";
  if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0) {
    const std::string digits = name.substr(prefix.size());
    const bool all_digits =
        digits.size() <= 3 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (all_digits && std::stoi(digits) <= 100) {
      check.metric = Metric::kFlipPercentile;
      check.threshold = std::stoi(digits);
      return Status::success();
    }
    return make_error(ErrorKind::kUsage, "unknown metric '" + name +
                                             "': a FLIP percentile is flip_pNN with NN an "
                                             "integer 0-100, e.g. flip_p95");
  }
  auto metric = parse_metric(name);
  if (!metric) return std::move(metric).error();
  check.metric = *metric;
  return Status::success();
}

bool is_lower_bound(Metric metric) { return metric == Metric::kPsnr || metric == Metric::kSsim; }

const char* to_string(CheckChannel channel) {
  switch (channel) {
    case CheckChannel::kAll:
      return "all";
    case CheckChannel::kR:
      return "r";
    case CheckChannel::kG:
      return "g";
    case CheckChannel::kB:
      return "b";
    case CheckChannel::kA:
      return "a";
  }
  return "?";
}

Result<CheckChannel> parse_check_channel(const std::string& name) {
  for (CheckChannel c : {CheckChannel::kAll, CheckChannel::kR, CheckChannel::kG, CheckChannel::kB,
                         CheckChannel::kA}) {
    if (name == to_string(c)) return c;
  }
  return make_error(ErrorKind::kUsage,
                    "unknown channel '" + name + "' (expected all, r, g, b or a)");
}

std::string Check::describe() const {
  std::string s = metric_name(*this);
  if (metric == Metric::kFractionOver) s += "(>" + number(threshold) + ")";
  if (channel != CheckChannel::kAll) s += std::string("[") + to_string(channel) + "]";
  s += is_lower_bound(metric) ? " >= " : " <= ";
  return s + number(bound);
}

Status check_bound(const Check& c) {
  const std::string name = metric_name(c);
  const auto bad = [](const std::string& why) {
    return Status(make_error(ErrorKind::kUsage, why));
  };
  if (!std::isfinite(c.bound)) return bad(exact_number(c.bound) + ": expected a finite number");
  if (!std::isfinite(c.threshold) || c.threshold < 0) {
    return bad("threshold " + exact_number(c.threshold) + ": expected a finite number >= 0");
  }
  if (!is_lower_bound(c.metric) && c.bound < 0) {
    return bad(exact_number(c.bound) + " can never be met: " + name + " is never below 0");
  }
  if (c.metric == Metric::kSsim && c.bound > 1) {
    return bad(exact_number(c.bound) + " can never be met: ssim is at most 1");
  }
  return Status::success();
}

Result<Check> parse_check_spec(const std::string& text) {
  const bool lower = text.find(">=") != std::string::npos;
  const size_t op = lower ? text.find(">=") : text.find("<=");
  auto bad = [&](const std::string& why) {
    return make_error(ErrorKind::kUsage, text + ": " + why +
                                             " (expected METRIC[.CHANNEL][@THRESHOLD]<=VALUE or "
                                             ">=VALUE, e.g. ssim>=0.99)");
  };
  if (op == std::string::npos) return bad("no <= or >=");
  std::string left = text.substr(0, op);
  const std::string right = text.substr(op + 2);
  Check check;
  constexpr double kHuge = std::numeric_limits<double>::max();
  auto bound = parse_real(right, -kHuge, kHuge);
  if (!bound) return bad("bad value '" + right + "': expected a finite number");
  check.bound = *bound;
  if (size_t at = left.find('@'); at != std::string::npos) {
    const std::string t = left.substr(at + 1);
    auto threshold = parse_real(t, 0, kHuge);
    if (!threshold) return bad("bad threshold '" + t + "': expected a finite number >= 0");
    check.threshold = *threshold;
    left.resize(at);
  }
  if (size_t dot = left.find('.'); dot != std::string::npos) {
    auto channel = parse_check_channel(left.substr(dot + 1));
    if (!channel) return bad(channel.error().message);
    check.channel = *channel;
    left.resize(dot);
  }
  const bool has_threshold = text.find('@') < op;
  if (Status s = parse_check_metric(left, check); !s) return bad(s.error().message);
  if (is_flip(check.metric) && has_threshold) {
    return bad(metric_name(check) + " takes no @THRESHOLD (only fraction_over does)");
  }
  if (is_flip(check.metric) && check.channel != CheckChannel::kAll) {
    return bad(metric_name(check) + " takes no channel: FLIP compares colours");
  }
  if (lower != is_lower_bound(check.metric)) {
    return bad(std::string(to_string(check.metric)) + " takes " +
               (is_lower_bound(check.metric) ? ">=" : "<="));
  }
  if (Status s = check_bound(check); !s) return bad(s.error().message);
  return check;
}

double CheckOutcome::budget_used() const {
  const double v = value, b = check.bound;
  if (std::isnan(v)) return kInf;
  switch (check.metric) {
    case Metric::kSsim:
      return b >= 1.0 ? (v >= 1.0 ? 0.0 : kInf) : std::max(0.0, 1.0 - v) / (1.0 - b);
    case Metric::kPsnr:
      if (std::isinf(v) && v > 0) return 0.0;
      return v > 0 ? b / v : kInf;
    default:
      if (b <= 0) return v <= 0 ? 0.0 : kInf;
      return v / b;
  }
}

std::string CheckOutcome::message() const {
  std::string s = metric_name(check);
  if (check.metric == Metric::kFractionOver) s += "(>" + number(check.threshold) + ")";
  if (check.channel != CheckChannel::kAll) s += std::string("[") + to_string(check.channel) + "]";
  const bool lower = is_lower_bound(check.metric);
  const char* op = ok ? (lower ? " >= min " : " <= max ") : (lower ? " < min " : " > max ");
  return s + " " + number(value) + op + number(check.bound);
}

double fraction_over(const Image& actual, const Image& golden, double threshold,
                     CheckChannel channel) {
  if (actual.empty() || actual.width != golden.width || actual.height != golden.height) return 0;
  const int first = channel == CheckChannel::kAll ? 0 : channel_index(channel);
  const int last = channel == CheckChannel::kAll ? 2 : first;
  uint64_t over = 0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      for (int c = first; c <= last; ++c) {
        // Non-finite values of one class match; other classes differ by +Inf (metrics.hpp).
        if (value_difference(actual.at(x, y, c), golden.at(x, y, c)) > threshold) {
          ++over;
          break;
        }
      }
    }
  }
  return static_cast<double>(over) / (static_cast<double>(actual.width) * actual.height);
}

Result<std::vector<CheckOutcome>> evaluate_checks(const Image& actual, const Image& golden,
                                                  const std::vector<Check>& checks, Comparison* all,
                                                  const FlipOptions& flip_options,
                                                  FlipResult* flip) {
  auto overall = compare_images(actual, golden);
  if (!overall) return std::move(overall).error();
  std::array<std::optional<Comparison>, 4> per_channel;
  std::optional<FlipResult> flip_map;
  if (flip) *flip = FlipResult{};
  std::vector<CheckOutcome> out;
  for (const Check& check : checks) {
    CheckOutcome o;
    o.check = check;
    const bool channel_metric =
        check.metric == Metric::kMeanDiff || check.metric == Metric::kStddevDiff;
    if (is_flip(check.metric)) {
      if (!flip_map) {
        auto f = compute_flip(actual, golden, flip_options);
        if (!f) return std::move(f).error();
        flip_map = std::move(*f);
      }
      o.value = check.metric == Metric::kFlip ? flip_map->mean
                                              : flip_percentile(*flip_map, check.threshold);
    } else if (check.metric == Metric::kFractionOver) {
      o.value = fraction_over(actual, golden, check.threshold, check.channel);
    } else if (check.channel == CheckChannel::kAll || channel_metric) {
      o.value = pick(*overall, check);
    } else {
      const int c = channel_index(check.channel);
      if (!per_channel[c]) {
        auto cmp = compare_images(single_channel(actual, c), single_channel(golden, c));
        if (!cmp) return std::move(cmp).error();
        per_channel[c] = *cmp;
      }
      o.value = pick(*per_channel[c], check);
    }
    // NaN never passes: both comparisons are written so that NaN makes them false.
    o.ok = is_lower_bound(check.metric) ? o.value >= check.bound : o.value <= check.bound;
    out.push_back(o);
  }
  if (all) *all = *overall;
  if (flip && flip_map) *flip = std::move(*flip_map);
  return out;
}

}  // namespace toyrun
