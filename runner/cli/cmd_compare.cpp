// toyrun compare: the golden metrics and per-image statistics for any two images.
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/flip.hpp"
#include "toyrun/harness/golden_check.hpp"
#include "toyrun/harness/json_number.hpp"
#include "toyrun/harness/review_page.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/metrics.hpp"

namespace toyrun::cli {
namespace {

struct CompareFlags {
  std::string actual, golden, heatmap, heatmap_metric = "diff", html;
  std::vector<std::string> checks;
  double threshold = kDefaultDiffThreshold;
  double heatmap_scale = 0;
  double ppd = kFlipDefaultPixelsPerDegree;
  bool json = false, alpha = false, flip = false;
};

nlohmann::json stats_json(const ImageStats& s) {
  nlohmann::json channels = nlohmann::json::array();
  for (const ChannelStats& c : s.channels) {
    channels.push_back({{"mean", c.mean},
                        {"stddev", c.stddev},
                        {"min", c.min},
                        {"max", c.max},
                        {"histogram", c.histogram}});
  }
  return {{"width", s.width},
          {"height", s.height},
          {"channels", channels},
          {"nan", s.non_finite.nan_count},
          {"inf", s.non_finite.inf_count},
          {"first_non_finite", {s.non_finite.first_x, s.non_finite.first_y}}};
}

void print_stats(const char* label, const std::string& path, const ImageStats& s) {
  std::printf("%s %s (%dx%d)\n", label, path.c_str(), s.width, s.height);
  const char* names = "RGBA";
  for (int c = 0; c < 4; ++c) {
    const ChannelStats& ch = s.channels[c];
    std::printf("  %c  mean %.5f  stddev %.5f  min %.5f  max %.5f\n", names[c], ch.mean, ch.stddev,
                ch.min, ch.max);
  }
  if (s.non_finite.nan_count + s.non_finite.inf_count > 0) {
    std::printf("  %llu NaN, %llu Inf; first at (%d, %d) from the top left\n",
                static_cast<unsigned long long>(s.non_finite.nan_count),
                static_cast<unsigned long long>(s.non_finite.inf_count), s.non_finite.first_x,
                s.non_finite.first_y);
  }
}

// The review page of the two images (--html): one case, its checks and metrics, the flip and
// the zoom; `heatmap` empty when the sizes differ.
int write_compare_page(const CompareFlags& f, bool ok, const std::vector<std::string>& lines,
                       const std::vector<CheckOutcome>& outcomes, std::optional<Image> heatmap) {
  ReviewPage page;
  page.title = "toyrun compare: review";
  ReviewCase c;
  c.name = f.actual + " vs " + f.golden;
  c.result = ok ? "pass" : "fail";
  c.messages = lines;
  for (const CheckOutcome& o : outcomes) {
    c.checks.push_back({o.message(), o.ok});
    if (!o.ok && c.headline.empty()) c.headline = o.message();
  }
  if (c.headline.empty() && !lines.empty()) c.headline = lines.front();
  c.actual.path = f.actual;
  c.golden.path = f.golden;
  if (heatmap) c.diff.pixels = std::move(heatmap);
  if (!ok) c.update_command = "cp " + shell_quote(f.actual) + " " + shell_quote(f.golden);
  page.summary = std::string(ok ? "pass" : "fail") + ": A " + f.actual + ", B " + f.golden;
  page.cases.push_back(std::move(c));
  return write_review(page, f.html);
}

// What run() found: the two images' statistics, the metrics, the checks and FLIP when asked.
struct CompareResult {
  ImageStats actual, golden;
  Comparison metrics;
  std::vector<CheckOutcome> outcomes;
  FlipResult flip;
  bool have_flip = false;
  bool ok = true;
};

// Images of different sizes differ: a failed comparison, not a broken input.
int report_mismatch(const CompareFlags& f, const Error& error) {
  if (f.json)
    std::cout << nlohmann::json({{"ok", false}, {"error", error.message}}).dump(2) << "\n";
  std::cerr << "toyrun: " << terminal_safe(error.message) << "\n";
  if (!f.html.empty()) {
    if (int code = write_compare_page(f, false, {error.message}, {}, {}); code != 0) return code;
  }
  return static_cast<int>(ExitCode::kTestFailed);
}

// The heatmap of the file and the review page: FLIP's when asked for and computed, else the
// absolute difference scaled to the largest one.
std::optional<Image> compare_heatmap(const CompareFlags& f, const Image& a, const Image& b,
                                     const CompareResult& r) {
  if (f.heatmap_metric == "flip" && r.have_flip) return flip_heatmap(r.flip);
  if (f.heatmap.empty() && f.html.empty()) return std::nullopt;
  const double scale =
      f.heatmap_scale > 0 ? f.heatmap_scale : std::max(1.0 / 255.0, r.metrics.max_abs);
  return difference_heatmap(a, b, std::isfinite(scale) ? scale : 1.0);
}

nlohmann::json four(const std::array<double, 4>& v) {
  return {json_number(v[0]), json_number(v[1]), json_number(v[2]), json_number(v[3])};
}

nlohmann::json compare_json(const CompareFlags& f, const CompareResult& r) {
  const Comparison& m = r.metrics;
  nlohmann::json checks_json = nlohmann::json::array();
  for (const CheckOutcome& o : r.outcomes) {
    checks_json.push_back(
        {{"check", o.check.describe()}, {"value", json_number(o.value)}, {"ok", o.ok}});
  }
  nlohmann::json j = {{"ok", r.ok},
                      {"metrics",
                       {{"max_abs", json_number(m.max_abs)},
                        {"rmse", json_number(m.rmse)},
                        {"psnr", json_number(m.psnr)},
                        {"ssim", json_number(m.ssim)},
                        {"fraction_over", json_number(m.fraction_over)},
                        {"threshold", f.threshold},
                        {"mean_diff", four(m.mean_diff)},
                        {"stddev_diff", four(m.stddev_diff)},
                        {"worst_pixel", {m.worst_x, m.worst_y}}}},
                      {"checks", checks_json},
                      {"actual", stats_json(r.actual)},
                      {"golden", stats_json(r.golden)}};
  if (r.have_flip) {
    j["metrics"]["flip"] = {{"mean", r.flip.mean},
                            {"p50", flip_percentile(r.flip, 50)},
                            {"p95", flip_percentile(r.flip, 95)},
                            {"p99", flip_percentile(r.flip, 99)},
                            {"pixels_per_degree", f.ppd}};
  }
  return j;
}

void print_compare(const CompareFlags& f, const CompareResult& r) {
  const Comparison& m = r.metrics;
  print_stats("actual", f.actual, r.actual);
  print_stats("golden", f.golden, r.golden);
  std::printf(
      "max_abs        %.6f at (%d, %d)\nrmse           %.6f\npsnr           %.3f dB\n"
      "ssim           %.6f\nfraction_over  %.6f (> %.5f)\n",
      m.max_abs, m.worst_x, m.worst_y, m.rmse, m.psnr, m.ssim, m.fraction_over, f.threshold);
  std::printf("mean_diff      %+.6f %+.6f %+.6f %+.6f\nstddev_diff    %+.6f %+.6f %+.6f %+.6f\n",
              m.mean_diff[0], m.mean_diff[1], m.mean_diff[2], m.mean_diff[3], m.stddev_diff[0],
              m.stddev_diff[1], m.stddev_diff[2], m.stddev_diff[3]);
  if (r.have_flip) {
    std::printf("flip           %.6f mean, %.6f p50, %.6f p95, %.6f p99 (%.2f px/degree)\n",
                r.flip.mean, flip_percentile(r.flip, 50), flip_percentile(r.flip, 95),
                flip_percentile(r.flip, 99), f.ppd);
  }
  for (const CheckOutcome& o : r.outcomes) {
    std::printf("%s  %s\n", o.ok ? "ok  " : "FAIL", o.message().c_str());
  }
}

// The checks, and FLIP when a check, --flip or a FLIP heatmap asks for it.
Status evaluate(const CompareFlags& f, const Image& a, const Image& b,
                const std::vector<Check>& checks, CompareResult& r) {
  FlipOptions flip_options;
  flip_options.pixels_per_degree = f.ppd;
  auto outcomes = evaluate_checks(a, b, checks, nullptr, flip_options, &r.flip);
  if (!outcomes) return std::move(outcomes).error();
  r.outcomes = std::move(outcomes).value();
  const bool want_flip =
      f.flip || ((!f.heatmap.empty() || !f.html.empty()) && f.heatmap_metric == "flip");
  if (want_flip && r.flip.error.empty() && !a.empty()) {
    auto computed = compute_flip(a, b, flip_options);
    if (!computed) return std::move(computed).error();
    r.flip = std::move(*computed);
  }
  r.have_flip = !r.flip.error.empty();
  for (const CheckOutcome& o : r.outcomes) r.ok = r.ok && o.ok;
  return {};
}

int run(const CompareFlags& f) {
  std::vector<Check> checks;
  for (const std::string& spec : f.checks) {
    auto c = from_flag(parse_check_spec(spec), "--check");
    if (!c) return report_error(c.error(), f.json);
    checks.push_back(*c);
  }
  auto a = read_image(f.actual);
  if (!a) return report_error(a.error(), f.json);
  auto b = read_image(f.golden);
  if (!b) return report_error(b.error(), f.json);
  CompareResult r;
  r.actual = compute_stats(*a);
  r.golden = compute_stats(*b);
  CompareOptions options;
  options.threshold = f.threshold;
  options.include_alpha = f.alpha;
  auto cmp = compare_images(*a, *b, options);
  if (!cmp) return report_mismatch(f, cmp.error());
  r.metrics = *cmp;
  if (Status s = evaluate(f, *a, *b, checks, r); !s) return report_error(s.error(), f.json);
  std::optional<Image> heatmap = compare_heatmap(f, *a, *b, r);
  if (!f.heatmap.empty()) {
    if (Status s = write_image(f.heatmap, *heatmap); !s) return report_error(s.error(), f.json);
  }
  if (!f.html.empty()) {
    const Comparison& m = r.metrics;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "max_abs %.6f at (%d, %d); rmse %.6f; psnr %.3f dB; ssim %.6f; "
                  "fraction_over %.6f (> %.5f)",
                  m.max_abs, m.worst_x, m.worst_y, m.rmse, m.psnr, m.ssim, m.fraction_over,
                  f.threshold);
    if (int code = write_compare_page(f, r.ok, {buf}, r.outcomes, std::move(heatmap)); code != 0) {
      return code;
    }
  }
  if (f.json) {
    std::cout << compare_json(f, r).dump(2) << "\n";
  } else {
    print_compare(f, r);
  }
  return r.ok ? 0 : static_cast<int>(ExitCode::kTestFailed);
}

}  // namespace

void register_compare(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare two images with the golden metrics");
  cmd->add_option("actual", flags->actual, "Image (PNG, EXR, ...)")->required();
  cmd->add_option("golden", flags->golden, "Reference image of the same size")->required();
  cmd->add_option("--check", flags->checks,
                  "Require a bound: METRIC[.CHANNEL][@THRESHOLD]<=VALUE or >=VALUE, e.g. "
                  "ssim>=0.99, fraction_over@0.05<=0.001, flip<=0.05, flip_p95<=0.2 (repeatable; "
                  "exit 1 if one fails)");
  cmd->add_option("--threshold", flags->threshold,
                  "A pixel differs when a channel differs by more than this (fraction_over)")
      ->check(real_in(0, 1e30))
      ->capture_default_str();
  cmd->add_flag("--alpha", flags->alpha, "Include alpha in max_abs, rmse and fraction_over");
  cmd->add_option("--heatmap", flags->heatmap, "Write a difference heatmap (PNG) here");
  cmd->add_option("--heatmap-scale", flags->heatmap_scale,
                  "Difference shown as white (default: the largest difference)")
      ->check(real_in(0, 1e30));
  cmd->add_option("--heatmap-metric", flags->heatmap_metric,
                  "What --heatmap shows: diff (|actual - golden|, scaled) or flip (the FLIP error "
                  "map, 0-1 in a magma colour map)")
      ->check(CLI::IsMember({"diff", "flip"}))
      ->capture_default_str();
  cmd->add_flag("--flip", flags->flip,
                "Also compute and print FLIP (mean, p50, p95, p99); flip checks imply it");
  cmd->add_option("--ppd", flags->ppd,
                  "FLIP's pixels per degree of visual angle (default: 0.7 m from a 0.7 m wide "
                  "3840 px monitor)")
      ->check(real_in(0.01, 10000))
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "Print the result as JSON");
  add_max_file_flag(*cmd);
  cmd->add_option("--html", flags->html,
                  "Write a review page of the two images here (A/B flip, zoom, heatmap)")
      ->check(not_empty("a folder"));
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
