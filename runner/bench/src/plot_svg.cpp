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

// The plot's frame: the points' times and errors as drawn (0 on a floor below the smallest
// error) and the two log axes over them.
struct PlotFrame {
  double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  std::vector<double> times, errors;
  double floor_v = 1e-6;
  bool any_nonzero = false, value_scale = false, multi = false;
  LogAxis xa{1, 10}, ya{1, 10};
  double x_of(double v) const { return kLeft + xa.frac(v) * pw; }
  double y_of(double v) const { return kTop + (1 - ya.frac(v)) * ph; }
};

PlotFrame plot_frame(const std::vector<PlotPoint>& points, const PlotText& text) {
  PlotFrame f;
  f.multi = text.series.size() > 1;
  double min_nonzero = 1;
  for (const PlotPoint& p : points) {
    f.times.push_back(std::max(p.median, 1e-3));
    f.errors.push_back(p.error);
    if (p.error > 0) {
      min_nonzero = f.any_nonzero ? std::min(min_nonzero, p.error) : p.error;
      f.any_nonzero = true;
    }
  }
  // A log axis cannot show 0: identical images sit on a floor below the smallest error.
  f.floor_v = f.any_nonzero ? min_nonzero / 4 : 1e-6;
  for (double& e : f.errors) e = std::max(e, f.floor_v);
  f.value_scale = text.metric == ErrorMetric::kRmse || text.metric == ErrorMetric::kMaxAbs;
  double e_hi = f.errors.empty() ? 1 : *std::max_element(f.errors.begin(), f.errors.end());
  double e_lo = f.floor_v;
  if (f.value_scale) {
    e_hi = std::max(e_hi, text.threshold * 1.5);
    e_lo = std::min(e_lo, text.threshold / 1.5);
  }
  double t_lo = f.times.empty() ? 1 : *std::min_element(f.times.begin(), f.times.end());
  double t_hi = f.times.empty() ? 10 : *std::max_element(f.times.begin(), f.times.end());
  for (const PlotPoint& p : points) {
    t_lo = std::min(t_lo, std::max(p.p10, 1e-3));
    t_hi = std::max(t_hi, p.p90);
  }
  if (t_hi <= t_lo) t_hi = t_lo * 2;
  if (e_hi <= e_lo) e_hi = e_lo * 10;
  f.xa = LogAxis(t_lo, t_hi);
  f.ya = LogAxis(e_lo, e_hi);
  return f;
}

// The grid, ticks, axis titles, the 1/255 line, the note on identical images and the legend.
void write_axes(std::ostringstream& s, const PlotFrame& f, const std::vector<PlotPoint>& points,
                const PlotText& text) {
  for (double t : f.xa.ticks()) {
    double x = f.x_of(t);
    s << "<line x1=\"" << fmt(x) << "\" y1=\"" << kTop << "\" x2=\"" << fmt(x) << "\" y2=\""
      << kTop + f.ph << "\" stroke=\"#e4e4e4\"/>\n"
      << "<text x=\"" << fmt(x) << "\" y=\"" << kTop + f.ph + 16 << "\" text-anchor=\"middle\">"
      << fmt(t, "%g") << "</text>\n";
  }
  for (double e : f.ya.ticks()) {
    double y = f.y_of(e);
    s << "<line x1=\"" << kLeft << "\" y1=\"" << fmt(y) << "\" x2=\"" << kLeft + f.pw << "\" y2=\""
      << fmt(y) << "\" stroke=\"#e4e4e4\"/>\n"
      << "<text x=\"" << kLeft - 6 << "\" y=\"" << fmt(y + 4) << "\" text-anchor=\"end\">"
      << fmt(e, "%g") << "</text>\n";
  }
  s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << f.pw << "\" height=\"" << f.ph
    << "\" fill=\"none\" stroke=\"#444\"/>\n";
  s << "<text x=\"" << kLeft + f.pw / 2 << "\" y=\"" << kHeight - 18
    << "\" text-anchor=\"middle\">median frame time (ms, log)</text>\n";
  s << "<text transform=\"translate(18," << kTop + f.ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << to_string(text.metric)
    << " against the reference (log)</text>\n";
  if (f.value_scale) {
    double y = f.y_of(text.threshold);
    s << "<line x1=\"" << kLeft << "\" y1=\"" << fmt(y) << "\" x2=\"" << kLeft + f.pw << "\" y2=\""
      << fmt(y) << "\" stroke=\"#3a7\" stroke-dasharray=\"6,4\"/>\n"
      << "<text x=\"" << kLeft + f.pw - 4 << "\" y=\"" << fmt(y - 4)
      << "\" text-anchor=\"end\" fill=\"#3a7\">1/255</text>\n";
  }
  if (f.any_nonzero &&
      std::any_of(points.begin(), points.end(), [](const PlotPoint& p) { return p.error == 0; })) {
    s << "<text x=\"" << kLeft + 4 << "\" y=\"" << fmt(f.y_of(f.floor_v) - 8)
      << "\" fill=\"#666\">identical to the reference (0)</text>\n";
  }
  if (f.multi) {  // the legend, top right inside the frame
    for (size_t k = 0; k < text.series.size(); ++k) {
      const double y = kTop + 16 + 16 * static_cast<double>(k);
      s << "<circle cx=\"" << fmt(kLeft + f.pw - 150) << "\" cy=\"" << fmt(y - 4)
        << "\" r=\"5\" fill=\"" << kSeriesColours[k % std::size(kSeriesColours)] << "\"/>\n"
        << "<text x=\"" << fmt(kLeft + f.pw - 140) << "\" y=\"" << fmt(y) << "\">"
        << xml_escape(text.series[k]) << "</text>\n";
    }
  }
}

// Time spread (p10..p90) and points; the front on top, joined and labelled.
void write_points(std::ostringstream& s, const PlotFrame& f, const std::vector<PlotPoint>& points,
                  const PlotText& text) {
  auto colour = [&](const PlotPoint& p) -> std::string {
    if (!f.multi) return p.front ? "#d33" : "#999";
    return kSeriesColours[p.series % std::size(kSeriesColours)];
  };
  auto tooltip = [&](const PlotPoint& p) {
    return xml_escape(p.label) + ": " + fmt(p.median) + " ms, " + to_string(text.metric) + " " +
           fmt(p.error);
  };
  std::vector<size_t> front;
  for (size_t i = 0; i < points.size(); ++i) {
    const PlotPoint& p = points[i];
    double y = f.y_of(f.errors[i]);
    s << "<line x1=\"" << fmt(f.x_of(std::max(p.p10, 1e-3))) << "\" y1=\"" << fmt(y) << "\" x2=\""
      << fmt(f.x_of(std::max(p.p90, 1e-3))) << "\" y2=\"" << fmt(y) << "\" stroke=\"#bbb\"/>\n";
    if (p.front) {
      front.push_back(i);
      continue;
    }
    s << "<circle cx=\"" << fmt(f.x_of(f.times[i])) << "\" cy=\"" << fmt(y) << "\" r=\"4\" fill=\""
      << colour(p) << "\"" << (f.multi ? " fill-opacity=\"0.45\"" : "") << "><title>" << tooltip(p)
      << "</title></circle>\n";
  }
  std::sort(front.begin(), front.end(),
            [&](size_t a, size_t b) { return f.times[a] < f.times[b]; });
  if (front.size() > 1) {
    s << "<polyline fill=\"none\" stroke=\"" << (f.multi ? "#222" : "#d33")
      << "\" stroke-width=\"1.5\" points=\"";
    for (size_t i : front) s << fmt(f.x_of(f.times[i])) << "," << fmt(f.y_of(f.errors[i])) << " ";
    s << "\"/>\n";
  }
  for (size_t i : front) {
    const PlotPoint& p = points[i];
    double x = f.x_of(f.times[i]), y = f.y_of(f.errors[i]);
    s << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\"5\" fill=\"" << colour(p)
      << "\"" << (f.multi ? " stroke=\"#222\"" : "") << "><title>" << tooltip(p)
      << "</title></circle>\n"
      << "<text x=\"" << fmt(x + 7) << "\" y=\"" << fmt(y - 6) << "\" font-size=\"10\" fill=\""
      << (f.multi ? "#222" : "#a22") << "\">" << xml_escape(p.label) << "</text>\n";
  }
}

std::string plot_svg(const std::vector<PlotPoint>& points, const PlotText& text) {
  const PlotFrame f = plot_frame(points, text);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"15\">" << xml_escape(text.title)
    << "</text>\n";
  s << "<text x=\"" << kLeft << "\" y=\"40\" fill=\"#666\">" << xml_escape(text.subtitle)
    << "</text>\n";
  write_axes(s, f, points, text);
  write_points(s, f, points, text);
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
