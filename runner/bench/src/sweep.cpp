#include "toyrun/harness/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace toyrun {
namespace {

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  double pos = q * static_cast<double>(sorted.size() - 1);
  size_t lo = static_cast<size_t>(std::floor(pos));
  size_t hi = std::min(lo + 1, sorted.size() - 1);
  double f = pos - static_cast<double>(lo);
  return sorted[lo] * (1 - f) + sorted[hi] * f;
}

}  // namespace

Result<SweepAxis> parse_sweep(const std::string& flag) {
  auto eq = flag.find('=');
  auto name = parse_define(flag.substr(0, eq));
  if (!name || eq == std::string::npos) {
    return make_error(ErrorKind::kUsage, "BenchOptions.sweeps " + flag +
                                             ": expected NAME=V1,V2,... (e.g. MAX_STEPS=16,32,64)");
  }
  SweepAxis axis{name->name, split_top_level(flag.substr(eq + 1))};
  for (const std::string& v : axis.values) {
    if (v.empty())
      return make_error(ErrorKind::kUsage, "BenchOptions.sweeps " + flag + ": an empty value");
  }
  if (Status s = check_sweep(axis); !s) return std::move(s).error();
  return axis;
}

Status check_sweep(const SweepAxis& axis) {
  for (size_t i = 0; i < axis.values.size(); ++i) {
    const std::string what = "BenchOptions.sweeps " + axis.name + " value " + std::to_string(i + 1);
    if (Status s = check_define({axis.name, axis.values[i]}, what); !s) return s;
  }
  return Status::success();
}

std::string BenchConfig::value_of(const std::string& name) const {
  for (const Define& d : defines) {
    if (d.name == name) return d.value;
  }
  return "";
}

std::string BenchConfig::label(const std::vector<std::string>& axes, bool show_size,
                               bool show_ss) const {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : " ") + part; };
  for (const std::string& a : axes) add(a + "=" + value_of(a));
  if (show_size) add(std::to_string(width) + "x" + std::to_string(height));
  if (show_ss) add("ss" + std::to_string(supersample));
  return s.empty() ? "default" : s;
}

namespace {

std::string plural(uint64_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "10 (A), 10 (B)".
std::string value_counts(const std::vector<SweepAxis>& axes) {
  std::string s;
  for (const SweepAxis& a : axes) {
    s += (s.empty() ? "" : ", ") + std::to_string(a.values.size()) + " (" + a.name + ")";
  }
  return s;
}

}  // namespace

Result<uint64_t> count_configs(const std::vector<SweepAxis>& axes, size_t sizes,
                               size_t supersample) {
  // Saturating: 30 sweeps of 10 values overflow 64 bits.
  uint64_t n = uint64_t{sizes} * supersample;
  bool overflow = false;
  for (const SweepAxis& a : axes) {
    const uint64_t k = a.values.size();
    if (k != 0 && n > std::numeric_limits<uint64_t>::max() / k) {
      overflow = true;
      n = std::numeric_limits<uint64_t>::max();
    } else {
      n *= k;
    }
  }
  if (n <= kMaxSweepConfigs) return n;
  std::string what = plural(sizes, "size", "sizes") + " x " +
                     plural(supersample, "supersampling factor", "supersampling factors");
  if (!axes.empty()) what += " x sweeps of " + value_counts(axes) + " values";
  return make_error(ErrorKind::kUsage, "bench: " + what + " make " +
                                           (overflow ? "more than " : "") + std::to_string(n) +
                                           " configurations; at most " +
                                           std::to_string(kMaxSweepConfigs) + " are run");
}

Status check_stress_sweeps(const std::vector<SweepAxis>& axes) {
  uint64_t n = 0;
  for (const SweepAxis& a : axes) n += a.values.size();
  if (n <= kMaxSweepConfigs) return Status::success();
  return make_error(ErrorKind::kUsage, "stress: sweeps of " + value_counts(axes) + " values make " +
                                           std::to_string(n) + " renders; at most " +
                                           std::to_string(kMaxSweepConfigs) + " are run");
}

Result<std::vector<BenchConfig>> expand_configs(const std::vector<Define>& base,
                                                const std::vector<SweepAxis>& axes,
                                                const std::vector<std::pair<int, int>>& sizes,
                                                const std::vector<int>& supersample) {
  auto count = count_configs(axes, sizes.size(), supersample.size());
  if (!count) return std::move(count).error();
  std::vector<BenchConfig> out;
  out.reserve(static_cast<size_t>(*count));
  for (const auto& [w, h] : sizes) {
    for (int ss : supersample) {
      std::vector<size_t> index(axes.size(), 0);
      while (true) {
        BenchConfig c;
        c.defines = base;
        c.width = w;
        c.height = h;
        c.supersample = ss;
        for (size_t a = 0; a < axes.size(); ++a) {
          set_define(c.defines, {axes[a].name, axes[a].values[index[a]]});
        }
        out.push_back(std::move(c));
        // Odometer, last axis fastest.
        bool done = true;
        for (size_t a = axes.size(); a > 0 && done; --a) {
          if (++index[a - 1] < axes[a - 1].values.size()) {
            done = false;
          } else {
            index[a - 1] = 0;
          }
        }
        if (done) break;
      }
    }
  }
  return out;
}

TimingStats summarize_times(std::vector<double> samples) {
  TimingStats t;
  t.repeats = static_cast<int>(samples.size());
  if (samples.empty()) return t;
  std::sort(samples.begin(), samples.end());
  t.median = percentile(samples, 0.5);
  t.p10 = percentile(samples, 0.1);
  t.p90 = percentile(samples, 0.9);
  t.min = samples.front();
  t.max = samples.back();
  double sum = 0;
  for (double s : samples) sum += s;
  t.mean = sum / static_cast<double>(samples.size());
  std::vector<double> dev;
  dev.reserve(samples.size());
  for (double s : samples) dev.push_back(std::fabs(s - t.median));
  std::sort(dev.begin(), dev.end());
  t.mad = percentile(dev, 0.5);
  return t;
}

std::vector<bool> pareto_front(const std::vector<std::pair<double, double>>& points) {
  std::vector<bool> front(points.size(), true);
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = 0; j < points.size() && front[i]; ++j) {
      if (i == j) continue;
      const auto& [ti, ei] = points[i];
      const auto& [tj, ej] = points[j];
      bool dominates = tj <= ti && ej <= ei && (tj < ti || ej < ei);
      if (dominates) front[i] = false;
    }
  }
  return front;
}

Image box_downsample(const Image& image, int factor) {
  if (factor <= 1) return image;
  int w = image.width / factor, h = image.height / factor;
  Image out = Image::make(w, h, PixelFormat::kRGBA32F);
  float* dst = out.floats();
  const double inv = 1.0 / (static_cast<double>(factor) * factor);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) {
        double sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          for (int dx = 0; dx < factor; ++dx) sum += image.at(x * factor + dx, y * factor + dy, c);
        }
        dst[(static_cast<size_t>(y) * w + x) * 4 + c] = static_cast<float>(sum * inv);
      }
    }
  }
  return image.format == PixelFormat::kRGBA8 ? out.to_rgba8() : out;
}

}  // namespace toyrun
