// The stress checks that sweep: a knob's values (convergence) and output sizes (robustness).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "stress_internal.hpp"

namespace toyrun {
namespace stress_detail {
namespace {

bool name_has(const std::string& name, std::initializer_list<const char*> parts) {
  std::string up = name;
  for (char& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return std::any_of(parts.begin(), parts.end(),
                     [&](const char* p) { return up.find(p) != std::string::npos; });
}

std::string float_literal(double v) {
  std::string s = fmt("%.6g", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

namespace {

// A knob's renders, one value after the other: only the images the check shows are kept (the
// default's and the next value's, the last two), so memory does not grow with the values.
struct KnobRenders {
  std::vector<double> d;  // d[i]: how much the image still changes from value i to the next
  std::vector<uint64_t> non_finite;
  Image at_default, after_default, second_last, last;
};

Result<KnobRenders> render_knob(Ctx& ctx, const SweepAxis& axis, int def_index) {
  const StressOptions& o = ctx.options;
  KnobRenders r;
  for (size_t i = 0; i < axis.values.size(); ++i) {
    std::vector<Define> defines = o.spec.scene.defines;
    set_define(defines, {axis.name, axis.values[i]});
    if (Status s = load(ctx, defines); !s) return std::move(s).error();
    auto img = render(ctx, o.spec.target.width, o.spec.target.height, ctx.input);
    if (!img) return std::move(img).error();
    NonFinite nf = compute_stats(*img).non_finite;
    r.non_finite.push_back(nf.nan_count + nf.inf_count);
    Image image = img->to_rgba8();
    if (i > 0) {
      auto cmp = compare_images(r.last, image);
      if (!cmp) return std::move(cmp).error();
      r.d.push_back(cmp->fraction_over);
    }
    if (static_cast<int>(i) == def_index) r.at_default = image;
    if (static_cast<int>(i) == def_index + 1) r.after_default = image;
    r.second_last = std::move(r.last);
    r.last = std::move(image);
  }
  return r;
}

}  // namespace

Result<StressCheck> check_knob(Ctx& ctx, const SweepAxis& axis, const std::string& def) {
  const StressOptions& o = ctx.options;
  const StressThresholds& t = o.thresholds;
  StressCheck c;
  c.name = "knob:" + axis.name;
  int def_index = -1;
  for (size_t i = 0; i < axis.values.size(); ++i) {
    if (axis.values[i] == def) def_index = static_cast<int>(i);
  }
  auto renders = render_knob(ctx, axis, def_index);
  if (!renders) return std::move(renders).error();
  const std::vector<double>& d = renders->d;
  const std::vector<uint64_t>& non_finite = renders->non_finite;
  std::string converged_at, diverges_at;
  size_t best = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    if (converged_at.empty() && d[i] < t.converge) converged_at = axis.values[i];
    if (d[i] < d[best]) best = i;
  }
  for (size_t i = best + 1; i < d.size(); ++i) {
    if (d[i] > std::max(2 * d[best], t.converge) && diverges_at.empty()) {
      diverges_at = axis.values[i + 1];
    }
  }
  for (size_t i = 0; i < axis.values.size(); ++i) {
    StressRow row{axis.name + "=" + axis.values[i], {}, ""};
    if (i < d.size()) row.figures.push_back({"changed_to_next", d[i]});
    row.figures.push_back({"non_finite", static_cast<double>(non_finite[i])});
    if (static_cast<int>(i) == def_index) row.note = "default";
    c.rows.push_back(std::move(row));
  }
  std::vector<std::string> problems;
  if (def_index >= 0 && def_index < static_cast<int>(d.size()) && d[def_index] >= t.converge) {
    problems.push_back("not converged at the default " + def + " (" +
                       fmt("%.2f%%", d[def_index] * 100) + " of pixels change at " +
                       axis.values[def_index + 1] + ")");
    c.heatmap = difference_heatmap(renders->at_default, renders->after_default, 0.1);
  }
  if (!diverges_at.empty()) {
    problems.push_back("stops converging at " + diverges_at + " (the change to the next value " +
                       "grows again)");
  }
  for (size_t i = 0; i < non_finite.size(); ++i) {
    if (non_finite[i]) {
      problems.push_back("NaN/Inf at " + axis.values[i]);
      break;
    }
  }
  const int count = static_cast<int>(axis.values.size());
  if (c.heatmap.empty() && def_index >= 0 && def_index + 1 < count) {
    c.heatmap = difference_heatmap(renders->at_default, renders->after_default, 0.1);
  } else if (c.heatmap.empty() && count > 1) {
    c.heatmap = difference_heatmap(renders->second_last, renders->last, 0.1);
  }
  c.figures = {{"default_index", def_index}};
  if (def_index >= 0 && def_index < static_cast<int>(d.size())) {
    c.figures.push_back({"changed_after_default", d[def_index]});
  }
  c.verdict = problems.empty() ? Verdict::kPass : Verdict::kWarn;
  std::string s = axis.name + " " + axis.values.front() + ".." + axis.values.back() + ": ";
  s += converged_at.empty() ? "never within " + fmt("%g%%", t.converge * 100)
                            : "converged from " + converged_at;
  for (const std::string& p : problems) s += "; " + p;
  c.summary = s;
  return c;
}

Result<StressCheck> check_resolution(Ctx& ctx) {
  const StressOptions& o = ctx.options;
  const StressThresholds& t = o.thresholds;
  const DeviceInfo& dev = ctx.renderer.device();
  StressCheck c;
  c.name = "resolution";
  double base_mean = mean_rgb(compute_stats(ctx.base));
  int k = std::max(2, t.large_factor);
  while (k > 2 &&
         (int64_t{o.spec.target.width} * k * o.spec.target.height * k > t.max_pixels ||
          o.spec.target.width * k > dev.max_width || o.spec.target.height * k > dev.max_height)) {
    --k;
  }
  struct Size {
    int w, h;
    bool same_aspect;
    std::string what;
  };
  std::vector<Size> sizes = {
      {1, 1, false, "one pixel"},
      {3, 2, false, "tiny"},
      {std::min(4096, dev.max_width), 2, false, "very wide"},
      {2, std::min(4096, dev.max_height), false, "very tall"},
      {dev.max_width, 2, false, "the driver's largest width"},
      {2, dev.max_height, false, "the driver's largest height"},
      {std::max(1, o.spec.target.width / 2), std::max(1, o.spec.target.height / 2), true,
       "half size"},
      {o.spec.target.width * k, o.spec.target.height * k, true, "large, x" + std::to_string(k)},
  };
  int64_t max_area = int64_t{dev.max_width} * dev.max_height;
  std::string cap_note;
  if (max_area <= t.max_pixels) {
    sizes.push_back({dev.max_width, dev.max_height, false, "the driver's largest"});
  } else {
    cap_note = "; full " + std::to_string(dev.max_width) + "x" + std::to_string(dev.max_height) +
               " not tried (over StressThresholds.max_pixels " + std::to_string(t.max_pixels) + ")";
  }
  for (const Size& s : sizes) {
    StressRow row{std::to_string(s.w) + "x" + std::to_string(s.h), {}, s.what};
    auto img = render(ctx, s.w, s.h, ctx.input);
    if (!img) {
      row.note += ": " + img.error().message;
      worsen(c.verdict, Verdict::kFail);
      c.rows.push_back(std::move(row));
      continue;
    }
    ImageStats st = compute_stats(*img);
    uint64_t bad = st.non_finite.nan_count + st.non_finite.inf_count;
    double mean = mean_rgb(st);
    row.figures = {{"mean", mean}, {"non_finite", static_cast<double>(bad)}};
    if (bad > t.max_non_finite) worsen(c.verdict, Verdict::kFail);
    if (s.same_aspect) {
      double dm = std::fabs(mean - base_mean);
      row.figures.push_back({"mean_diff", dm});
      worsen(c.verdict, dm > t.mean_fail   ? Verdict::kFail
                        : dm > t.mean_warn ? Verdict::kWarn
                                           : Verdict::kPass);
      if (s.w == o.spec.target.width * k) {
        c.heatmap =
            difference_heatmap(box_downsample(img->to_rgba8(), k), ctx.base.to_rgba8(), 0.1);
      }
    }
    c.rows.push_back(std::move(row));
  }
  c.figures = {{"base_mean", base_mean}};
  int failed = 0;
  for (const StressRow& r : c.rows) failed += r.figures.empty();
  c.summary = std::to_string(c.rows.size()) + " sizes from 1x1 to " +
              std::to_string(dev.max_width) +
              " wide: " + (failed ? std::to_string(failed) + " failed to render" : "all rendered") +
              cap_note;
  return c;
}

}  // namespace stress_detail

std::vector<std::string> auto_sweep_values(const Knob& k) {
  if (!k.numeric) return {};
  double v = std::strtod(k.value.c_str(), nullptr);
  if (!(v > 0)) return {};
  if (stress_detail::name_has(k.name, {"EPS", "TOL", "PREC"}) && !k.integer) {
    std::vector<std::string> out;
    for (double f : {10.0, 1.0, 0.1, 0.01, 0.001})
      out.push_back(f == 1.0 ? k.value : stress_detail::float_literal(v * f));
    return out;
  }
  if (k.integer &&
      stress_detail::name_has(k.name, {"STEP", "ITER", "SAMPLE", "COUNT", "BOUNCE", "OCTAVE"})) {
    long n = std::strtol(k.value.c_str(), nullptr, 10);
    std::vector<std::string> out;
    for (long m : {n / 4, n / 2, n, n * 2, n * 4}) {
      std::string s = std::to_string(std::max(1L, m));
      if (out.empty() || out.back() != s) out.push_back(m == n ? k.value : s);
    }
    return out;
  }
  return {};
}

}  // namespace toyrun
