// bench's plot: error against median frame time, both on log axes, the Pareto front drawn as a
// red line through its points (each labelled); every other configuration grey. A dashed line
// marks 1/255 for the metrics on the value scale. Pure SVG, no script.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "toyrun/harness/bench.hpp"
#include "xml.hpp"

namespace toyrun {
namespace {

constexpr double kWidth = 820, kHeight = 520;
constexpr double kLeft = 80, kRight = 30, kTop = 50, kBottom = 60;

std::string fmt(double v, const char* f = "%.4g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A log axis over [lo, hi] (values > 0).
struct LogAxis {
  double lo, hi;  // log10 bounds
  LogAxis(double min_v, double max_v) {
    lo = std::log10(min_v);
    hi = std::log10(max_v);
    double pad = std::max(0.08, (hi - lo) * 0.06);
    lo -= pad;
    hi += pad;
  }
  double frac(double v) const { return (std::log10(v) - lo) / (hi - lo); }
  std::vector<double> ticks() const {
    std::vector<double> t;
    bool fine = hi - lo < 2.5;
    for (int d = static_cast<int>(std::floor(lo)); d <= static_cast<int>(std::ceil(hi)); ++d) {
      for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        double v = m * std::pow(10.0, d);
        double l = std::log10(v);
        if (l >= lo && l <= hi) t.push_back(v);
      }
    }
    return t;
  }
};

}  // namespace

std::string bench_svg(const BenchResult& r) {
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  std::vector<double> times, errors;
  double min_nonzero = 1;
  bool any_nonzero = false;
  for (const BenchPoint& p : r.points) {
    times.push_back(std::max(p.frame_ms.median, 1e-3));
    double e = error_value(p.error, r.metric);
    errors.push_back(e);
    if (e > 0) {
      min_nonzero = any_nonzero ? std::min(min_nonzero, e) : e;
      any_nonzero = true;
    }
  }
  // A log axis cannot show 0: identical images sit on a floor below the smallest error.
  double floor_v = any_nonzero ? min_nonzero / 4 : 1e-6;
  for (double& e : errors) e = std::max(e, floor_v);
  bool value_scale = r.metric == ErrorMetric::kRmse || r.metric == ErrorMetric::kMaxAbs;
  double e_hi = errors.empty() ? 1 : *std::max_element(errors.begin(), errors.end());
  double e_lo = floor_v;
  if (value_scale) {
    e_hi = std::max(e_hi, r.threshold * 1.5);
    e_lo = std::min(e_lo, r.threshold / 1.5);
  }
  double t_lo = times.empty() ? 1 : *std::min_element(times.begin(), times.end());
  double t_hi = times.empty() ? 10 : *std::max_element(times.begin(), times.end());
  for (const BenchPoint& p : r.points) {
    t_lo = std::min(t_lo, std::max(p.frame_ms.p10, 1e-3));
    t_hi = std::max(t_hi, p.frame_ms.p90);
  }
  if (t_hi <= t_lo) t_hi = t_lo * 2;
  if (e_hi <= e_lo) e_hi = e_lo * 10;
  LogAxis xa(t_lo, t_hi), ya(e_lo, e_hi);
  auto X = [&](double v) { return kLeft + xa.frac(v) * pw; };
  auto Y = [&](double v) { return kTop + (1 - ya.frac(v)) * ph; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string title = std::filesystem::path(r.shader).filename().string() + "  " +
                      std::to_string(r.size.first) + "x" + std::to_string(r.size.second) +
                      "  error (" + to_string(r.metric) + ") vs " + r.reference_label;
  s << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"15\">" << xml_escape(title) << "</text>\n";
  s << "<text x=\"" << kLeft << "\" y=\"40\" fill=\"#666\">" << xml_escape(r.device.renderer)
    << "; red: Pareto front (no other configuration both faster and more accurate)</text>\n";
  // Grid and ticks.
  for (double t : xa.ticks()) {
    double x = X(t);
    s << "<line x1=\"" << fmt(x) << "\" y1=\"" << kTop << "\" x2=\"" << fmt(x) << "\" y2=\""
      << kTop + ph << "\" stroke=\"#e4e4e4\"/>\n"
      << "<text x=\"" << fmt(x) << "\" y=\"" << kTop + ph + 16 << "\" text-anchor=\"middle\">"
      << fmt(t, "%g") << "</text>\n";
  }
  for (double e : ya.ticks()) {
    double y = Y(e);
    s << "<line x1=\"" << kLeft << "\" y1=\"" << fmt(y) << "\" x2=\"" << kLeft + pw << "\" y2=\""
      << fmt(y) << "\" stroke=\"#e4e4e4\"/>\n"
      << "<text x=\"" << kLeft - 6 << "\" y=\"" << fmt(y + 4) << "\" text-anchor=\"end\">"
      << fmt(e, "%g") << "</text>\n";
  }
  s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#444\"/>\n";
  s << "<text x=\"" << kLeft + pw / 2 << "\" y=\"" << kHeight - 18
    << "\" text-anchor=\"middle\">median frame time (ms, log)</text>\n";
  s << "<text transform=\"translate(18," << kTop + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << to_string(r.metric)
    << " against the reference (log)</text>\n";
  if (value_scale) {
    double y = Y(r.threshold);
    s << "<line x1=\"" << kLeft << "\" y1=\"" << fmt(y) << "\" x2=\"" << kLeft + pw << "\" y2=\""
      << fmt(y) << "\" stroke=\"#3a7\" stroke-dasharray=\"6,4\"/>\n"
      << "<text x=\"" << kLeft + pw - 4 << "\" y=\"" << fmt(y - 4)
      << "\" text-anchor=\"end\" fill=\"#3a7\">1/255</text>\n";
  }
  if (any_nonzero && std::any_of(r.points.begin(), r.points.end(), [&](const BenchPoint& p) {
        return error_value(p.error, r.metric) == 0;
      })) {
    s << "<text x=\"" << kLeft + 4 << "\" y=\"" << fmt(Y(floor_v) - 8)
      << "\" fill=\"#666\">identical to the reference (0)</text>\n";
  }
  // Time spread (p10..p90) and points; the front on top.
  std::vector<size_t> front;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const BenchPoint& p = r.points[i];
    double y = Y(errors[i]);
    s << "<line x1=\"" << fmt(X(std::max(p.frame_ms.p10, 1e-3))) << "\" y1=\"" << fmt(y)
      << "\" x2=\"" << fmt(X(std::max(p.frame_ms.p90, 1e-3))) << "\" y2=\"" << fmt(y)
      << "\" stroke=\"#bbb\"/>\n";
    if (p.pareto) {
      front.push_back(i);
      continue;
    }
    s << "<circle cx=\"" << fmt(X(times[i])) << "\" cy=\"" << fmt(y)
      << "\" r=\"4\" fill=\"#999\"><title>" << xml_escape(p.label) << ": " << fmt(p.frame_ms.median)
      << " ms, " << to_string(r.metric) << " " << fmt(error_value(p.error, r.metric))
      << "</title></circle>\n";
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) { return times[a] < times[b]; });
  if (front.size() > 1) {
    s << "<polyline fill=\"none\" stroke=\"#d33\" stroke-width=\"1.5\" points=\"";
    for (size_t i : front) s << fmt(X(times[i])) << "," << fmt(Y(errors[i])) << " ";
    s << "\"/>\n";
  }
  for (size_t i : front) {
    const BenchPoint& p = r.points[i];
    double x = X(times[i]), y = Y(errors[i]);
    s << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\"5\" fill=\"#d33\"><title>"
      << xml_escape(p.label) << ": " << fmt(p.frame_ms.median) << " ms, " << to_string(r.metric)
      << " " << fmt(error_value(p.error, r.metric)) << "</title></circle>\n"
      << "<text x=\"" << fmt(x + 7) << "\" y=\"" << fmt(y - 6)
      << "\" font-size=\"10\" fill=\"#a22\">" << xml_escape(p.label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace toyrun
