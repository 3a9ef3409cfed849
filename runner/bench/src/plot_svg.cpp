// bench's plot: error against median frame time, both on log axes, the Pareto front drawn as a
// red line through its points (each labelled); every other configuration grey. A dashed line
// marks 1/255 for the metrics on the value scale. Pure SVG, no script.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <sstream>

#include "toyrun/harness/bench.hpp"
#include "toyrun/harness/xml.hpp"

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

// One point of a plot: its time spread, error, label, series and whether it is on the front.
struct PlotPoint {
  double p10 = 0, median = 0, p90 = 0, error = 0;
  std::string label;
  size_t series = 0;
  bool front = false;
};

struct PlotText {
  std::string title, subtitle;
  ErrorMetric metric = ErrorMetric::kRmse;
  double threshold = 1.0 / 255.0;
  // Series names and colours; with one series, the others are grey and the front red.
  std::vector<std::string> series;
};

const char* const kSeriesColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                      "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};

std::string plot_svg(const std::vector<PlotPoint>& points, const PlotText& text) {
  const bool multi = text.series.size() > 1;
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  std::vector<double> times, errors;
  double min_nonzero = 1;
  bool any_nonzero = false;
  for (const PlotPoint& p : points) {
    times.push_back(std::max(p.median, 1e-3));
    errors.push_back(p.error);
    if (p.error > 0) {
      min_nonzero = any_nonzero ? std::min(min_nonzero, p.error) : p.error;
      any_nonzero = true;
    }
  }
  // A log axis cannot show 0: identical images sit on a floor below the smallest error.
  double floor_v = any_nonzero ? min_nonzero / 4 : 1e-6;
  for (double& e : errors) e = std::max(e, floor_v);
  bool value_scale = text.metric == ErrorMetric::kRmse || text.metric == ErrorMetric::kMaxAbs;
  double e_hi = errors.empty() ? 1 : *std::max_element(errors.begin(), errors.end());
  double e_lo = floor_v;
  if (value_scale) {
    e_hi = std::max(e_hi, text.threshold * 1.5);
    e_lo = std::min(e_lo, text.threshold / 1.5);
  }
  double t_lo = times.empty() ? 1 : *std::min_element(times.begin(), times.end());
  double t_hi = times.empty() ? 10 : *std::max_element(times.begin(), times.end());
  for (const PlotPoint& p : points) {
    t_lo = std::min(t_lo, std::max(p.p10, 1e-3));
    t_hi = std::max(t_hi, p.p90);
  }
  if (t_hi <= t_lo) t_hi = t_lo * 2;
  if (e_hi <= e_lo) e_hi = e_lo * 10;
  LogAxis xa(t_lo, t_hi), ya(e_lo, e_hi);
  auto X = [&](double v) { return kLeft + xa.frac(v) * pw; };
  auto Y = [&](double v) { return kTop + (1 - ya.frac(v)) * ph; };
  auto colour = [&](const PlotPoint& p) -> std::string {
    if (!multi) return p.front ? "#d33" : "#999";
    return kSeriesColours[p.series % std::size(kSeriesColours)];
  };
  auto tooltip = [&](const PlotPoint& p) {
    return xml_escape(p.label) + ": " + fmt(p.median) + " ms, " + to_string(text.metric) + " " +
           fmt(p.error);
  };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"15\">" << xml_escape(text.title)
    << "</text>\n";
  s << "<text x=\"" << kLeft << "\" y=\"40\" fill=\"#666\">" << xml_escape(text.subtitle)
    << "</text>\n";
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
    << ") rotate(-90)\" text-anchor=\"middle\">" << to_string(text.metric)
    << " against the reference (log)</text>\n";
  if (value_scale) {
    double y = Y(text.threshold);
    s << "<line x1=\"" << kLeft << "\" y1=\"" << fmt(y) << "\" x2=\"" << kLeft + pw << "\" y2=\""
      << fmt(y) << "\" stroke=\"#3a7\" stroke-dasharray=\"6,4\"/>\n"
      << "<text x=\"" << kLeft + pw - 4 << "\" y=\"" << fmt(y - 4)
      << "\" text-anchor=\"end\" fill=\"#3a7\">1/255</text>\n";
  }
  if (any_nonzero &&
      std::any_of(points.begin(), points.end(), [](const PlotPoint& p) { return p.error == 0; })) {
    s << "<text x=\"" << kLeft + 4 << "\" y=\"" << fmt(Y(floor_v) - 8)
      << "\" fill=\"#666\">identical to the reference (0)</text>\n";
  }
  if (multi) {  // the legend, top right inside the frame
    for (size_t k = 0; k < text.series.size(); ++k) {
      const double y = kTop + 16 + 16 * static_cast<double>(k);
      s << "<circle cx=\"" << fmt(kLeft + pw - 150) << "\" cy=\"" << fmt(y - 4)
        << "\" r=\"5\" fill=\"" << kSeriesColours[k % std::size(kSeriesColours)] << "\"/>\n"
        << "<text x=\"" << fmt(kLeft + pw - 140) << "\" y=\"" << fmt(y) << "\">"
        << xml_escape(text.series[k]) << "</text>\n";
    }
  }
  // Time spread (p10..p90) and points; the front on top.
  std::vector<size_t> front;
  for (size_t i = 0; i < points.size(); ++i) {
    const PlotPoint& p = points[i];
    double y = Y(errors[i]);
    s << "<line x1=\"" << fmt(X(std::max(p.p10, 1e-3))) << "\" y1=\"" << fmt(y) << "\" x2=\""
      << fmt(X(std::max(p.p90, 1e-3))) << "\" y2=\"" << fmt(y) << "\" stroke=\"#bbb\"/>\n";
    if (p.front) {
      front.push_back(i);
      continue;
    }
    s << "<circle cx=\"" << fmt(X(times[i])) << "\" cy=\"" << fmt(y) << "\" r=\"4\" fill=\""
      << colour(p) << "\"" << (multi ? " fill-opacity=\"0.45\"" : "") << "><title>" << tooltip(p)
      << "</title></circle>\n";
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) { return times[a] < times[b]; });
  if (front.size() > 1) {
    s << "<polyline fill=\"none\" stroke=\"" << (multi ? "#222" : "#d33")
      << "\" stroke-width=\"1.5\" points=\"";
    for (size_t i : front) s << fmt(X(times[i])) << "," << fmt(Y(errors[i])) << " ";
    s << "\"/>\n";
  }
  for (size_t i : front) {
    const PlotPoint& p = points[i];
    double x = X(times[i]), y = Y(errors[i]);
    s << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\"5\" fill=\"" << colour(p)
      << "\"" << (multi ? " stroke=\"#222\"" : "") << "><title>" << tooltip(p)
      << "</title></circle>\n"
      << "<text x=\"" << fmt(x + 7) << "\" y=\"" << fmt(y - 6) << "\" font-size=\"10\" fill=\""
      << (multi ? "#222" : "#a22") << "\">" << xml_escape(p.label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

// "FILE X=1 Y=2 ss2": what a result measured its error against.
std::string reference_key(const BenchResult& r) {
  std::string key = std::filesystem::path(r.reference_file).lexically_normal().string();
  for (const Define& d : r.reference_defines) key += " " + d.name + "=" + d.value;
  if (r.reference_supersample > 1) key += " ss" + std::to_string(r.reference_supersample);
  return key + " at " + std::to_string(r.size.first) + "x" + std::to_string(r.size.second);
}

}  // namespace

std::string bench_svg(const BenchResult& r) {
  std::vector<PlotPoint> points;
  for (const BenchPoint& p : r.points) {
    points.push_back({p.frame_ms.p10, p.frame_ms.median, p.frame_ms.p90,
                      error_value(p.error, r.metric), p.label, 0, p.pareto});
  }
  PlotText text;
  text.title = std::filesystem::path(r.shader).filename().string() + "  " +
               std::to_string(r.size.first) + "x" + std::to_string(r.size.second) + "  error (" +
               to_string(r.metric) + ") vs " + r.reference_label;
  text.subtitle = r.device.renderer +
                  "; red: Pareto front (no other configuration both faster and more accurate)";
  text.metric = r.metric;
  text.threshold = r.threshold;
  text.series = {r.shader};
  return plot_svg(points, text);
}

Result<std::string> combined_bench_svg(const std::vector<BenchResult>& results,
                                       const std::vector<std::string>& names) {
  if (results.empty() || results.size() != names.size()) {
    return make_error(ErrorKind::kUsage, "combined_bench_svg: one name per result, at least one");
  }
  const BenchResult& first = results.front();
  for (size_t k = 1; k < results.size(); ++k) {
    const BenchResult& r = results[k];
    if (reference_key(r) != reference_key(first)) {
      return make_error(ErrorKind::kInput, names[k] + " measured its error against " +
                                               reference_key(r) + ", " + names[0] + " against " +
                                               reference_key(first) +
                                               ": their errors cannot share one axis");
    }
    if (r.metric != first.metric) {
      return make_error(ErrorKind::kInput, names[k] + "'s metric is " + to_string(r.metric) + ", " +
                                               names[0] + "'s " + to_string(first.metric));
    }
  }
  std::vector<PlotPoint> points;
  std::vector<std::pair<double, double>> front_input;
  for (size_t k = 0; k < results.size(); ++k) {
    for (const BenchPoint& p : results[k].points) {
      const double e = error_value(p.error, first.metric);
      points.push_back({p.frame_ms.p10, p.frame_ms.median, p.frame_ms.p90, e,
                        names[k] + " " + p.label, k, false});
      front_input.push_back({p.frame_ms.median, e});
    }
  }
  const std::vector<bool> front = pareto_front(front_input);
  for (size_t i = 0; i < points.size(); ++i) points[i].front = front[i];
  PlotText text;
  text.title = std::to_string(first.size.first) + "x" + std::to_string(first.size.second) +
               "  error (" + to_string(first.metric) + ") vs " + reference_key(first);
  text.subtitle = first.device.renderer +
                  "; black line: Pareto front over all techniques (none both faster and more "
                  "accurate)";
  text.metric = first.metric;
  text.threshold = first.threshold;
  text.series = names;
  return plot_svg(points, text);
}

}  // namespace toyrun
