// The golden suite runner: one context and renderer per backend, created on first use; each case
// is loaded (the renderer reuses compiled programs and textures), drawn, checked and, on failure,
// leaves its actual image, the golden and a heatmap under the artifacts folder.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "toyrun/clock.hpp"
#include "toyrun/confine.hpp"
#include "toyrun/harness/golden.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/render_spec.hpp"
#include "toyrun/session.hpp"
#include "toyrun/strict_number.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;

std::string quote(const std::string& s) {
  return s.find_first_of(" '\"*?[]$") == std::string::npos ? s : "'" + s + "'";
}

}  // namespace

class SuiteRunner {
 public:
  SuiteRunner(SessionPool& sessions, const SuiteOptions& options)
      : sessions_(sessions), options_(options) {}

  CaseReport run(const GoldenCase& c, SuiteReport& suite, int attempt) {
    const auto t0 = Clock::now();
    CaseReport r;
    r.name = c.name;
    r.manifest = c.manifest;
    r.golden = c.error.empty() ? c.golden_path() : "";
    r.backend = to_string(c.spec.context.backend);
    if (c.error.empty() && !c.skip_reason.empty()) {
      r.result = CaseResult::kSkipped;
      r.messages.push_back("skipped: " + c.skip_reason);
      return r;
    }
    attempt_ = attempt;
    run_case(c, r, suite);
    r.time_ms = ms_since(t0);
    return r;
  }

 private:
  void error(CaseReport& r, const std::string& message) {
    r.result = CaseResult::kError;
    r.messages.push_back(message);
  }

  std::string artifact_dir(const GoldenCase& c) const {
    return (fs::path(options_.artifacts_dir) / c.name).string();
  }

  void write_artifact(const GoldenCase& c, CaseReport& r, const std::string& file,
                      const Image& image) {
    const fs::path dir = artifact_dir(c);
    std::error_code ec;
    fs::create_directories(dir, ec);
    const std::string path = (dir / file).string();
    if (Status s = write_image(path, image); !s) {
      r.messages.push_back("could not write artifact " + path + ": " + s.error().message);
    } else {
      r.artifacts.push_back(path);
    }
  }

  Status write_golden(const GoldenCase& c, const Image& image, const DeviceInfo& device) {
    // Case names have no ".." parts (the manifest refuses them); a symbolic link inside the
    // golden folder must not lead the write elsewhere either.
    if (!path_is_inside(c.golden_path(), c.golden_dir)) {
      return make_error(ErrorKind::kInput, "SuiteOptions.update: " + c.golden_path() +
                                               " is outside " + c.golden_dir +
                                               " (the manifest's golden folder)");
    }
    std::error_code ec;
    fs::create_directories(fs::path(c.golden_path()).parent_path(), ec);
    nlohmann::json record = {
        {"toyrun_version", options_.version.empty() ? TOYRUN_VERSION : options_.version},
        {"written_by", "toyrun test --update"},
        {"case", c.name},
        {"manifest", fs::path(c.manifest).filename().string()},
        {"shader", c.shader_text},
        {"backend", to_string(c.spec.context.backend)},
        {"gl_backend", device.backend},
        {"gl_vendor", device.vendor},
        {"gl_renderer", device.renderer},
        {"gl_version", device.version},
        {"cpu_vendor", cpu_vendor()},  // llvmpipe's low bits differ between CPU vendors
        {"accepted", utc_date_today()},
        {"size", c.size_tag()},
        {"fps", c.spec.fps},
        {"float", c.spec.target.float_target},
        {"defines", c.define_flags},
        {"channels", c.channel_flags},
        {"mouse", {c.spec.mouse.x, c.spec.mouse.y, c.spec.mouse.z, c.spec.mouse.w}}};
    if (c.spec.time) record["time"] = *c.spec.time;
    if (c.spec.frame) record["frame"] = *c.spec.frame;
    // Both or neither: a golden without its record would pass the next run unrecorded.
    return write_image_with_file(c.golden_path(), image, c.record_path(), record.dump(2) + "\n");
  }

  static bool same_pixels(const std::string& path, const Image& image) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return false;
    auto old =
        read_image(path, image.format == PixelFormat::kRGBA32F ? ReadAs::kRGBA32F : ReadAs::kRGBA8);
    return old.ok() && old->width == image.width && old->height == image.height &&
           old->bytes == image.bytes;
  }

  // The identity of a render: two cases with equal keys draw the same pixels.
  static std::string render_key(const GoldenCase& c, const ShaderUsage& usage) {
    std::string key = std::string(to_string(c.spec.context.backend)) + "|" + c.spec.shader + "|" +
                      c.size_tag() + (c.spec.target.float_target ? "|f" : "|8") + "|p" +
                      to_string(c.spec.scene.webgl.precision);
    for (const std::string& d : c.define_flags) key += "|D" + d;
    for (const std::string& ch : c.channel_flags) key += "|C" + ch;
    if (usage.animated()) {
      // Every value exactly (shortest round-trip text): %g once merged t1000000 and t1000001,
      // and a date keyed by year and seconds merged January and June.
      const auto n = [](double v) { return exact_number(v); };
      const Mouse& m = c.spec.mouse;
      key += "|" + c.time_tag() + "|fps" + n(c.spec.fps) + "|m" + n(m.x) + "," + n(m.y) + "," +
             n(m.z) + "," + n(m.w);
      if (c.spec.date) {
        const Date& d = *c.spec.date;
        key += "|d" + n(d.year) + "-" + n(d.month) + "-" + n(d.day) + "+" + n(d.seconds);
      } else {
        key += "|d-";
      }
    }
    return key;
  }

  std::optional<Image> render(const GoldenCase& c, CaseReport& r, SuiteReport& suite) {
    auto session = sessions_.get(c.spec.context.backend);
    if (!session) {
      error(r, "no " + std::string(to_string(c.spec.context.backend)) +
                   " context: " + session.error().format());
      return std::nullopt;
    }
    suite.devices[to_string(c.spec.context.backend)] = (*session)->device();
    Renderer& renderer = (*session)->renderer();
    r.renderer = renderer.device().renderer;
    if (!options_.require_renderer.empty() &&
        r.renderer.find(options_.require_renderer) == std::string::npos) {
      error(r, "GL_RENDERER is '" + r.renderer + "', not " + options_.require_renderer +
                   " (SuiteOptions.require_renderer)");
      return std::nullopt;
    }
    auto scene = load_spec_scene(c.spec);
    if (!scene) {
      error(r, scene.error().format());
      return std::nullopt;
    }
    // What the loader warned about (an unsupported input, a sampler value, a medium rendered
    // black) is the case's to report; a retry loads the scene again and says it once.
    for (const Diagnostic& d : scene->warnings) {
      const std::string w = d.format();
      if (std::find(r.warnings.begin(), r.warnings.end(), w) == r.warnings.end()) {
        r.warnings.push_back(w);
      }
    }
    auto report = renderer.load(*scene, c.spec.timeout_s);
    if (!report) {
      error(r, report.error().format());
      return std::nullopt;
    }
    r.compile_ms = report->compile_ms;
    const std::string key = render_key(c, report->usage);
    // A retry renders again: the render it would reuse may be the one that failed.
    if (auto it = images_.find(key); it != images_.end() && attempt_ == 0) {
      r.reused = true;
      return it->second;
    }
    const TargetOptions& t = renderer.target();
    if (t.width != c.spec.target.width || t.height != c.spec.target.height ||
        t.float_target != c.spec.target.float_target) {
      if (Status s = renderer.set_target(c.spec.target); !s) {
        error(r, s.error().format());
        return std::nullopt;
      }
    }
    // Frame N of a scene with feedback is what frames 0..N give, as on the site.
    const auto t_sim = Clock::now();
    auto simulated = simulate_frames_before(renderer, c.spec);
    if (!simulated) {
      error(r, simulated.error().format());
      return std::nullopt;
    }
    r.frames_simulated = *simulated;
    r.simulate_ms = ms_since(t_sim);
    const auto t_draw = Clock::now();
    apply_frame_keyboard(renderer, c.spec, first_frame(c.spec));  // a case's input timeline
    if (Status s = renderer.draw(frame_input(c.spec, std::nullopt), c.spec.timeout_s); !s) {
      error(r, s.error().format());
      return std::nullopt;
    }
    r.draw_ms = ms_since(t_draw);
    auto pixels = renderer.read_pixels(c.spec.target.float_target ? PixelFormat::kRGBA32F
                                                                  : PixelFormat::kRGBA8);
    if (!pixels) {
      error(r, pixels.error().format());
      return std::nullopt;
    }
    images_[key] = *pixels;
    return std::move(pixels).value();
  }

  void fail(CaseReport& r, const std::string& message) {
    if (r.result != CaseResult::kError) r.result = CaseResult::kFail;
    r.messages.push_back(message);
  }

  void probe_chaos(const GoldenCase& c, CaseReport& r, const Image& actual) {
    auto session = sessions_.get(c.spec.context.backend);
    if (!session) return;  // render() got it: it cannot fail here
    auto w = chaos_warning((*session)->renderer(), c, actual, options_.chaos_perturb);
    if (w) r.warnings.push_back(*w);
  }

  // --update: the render becomes the golden (or, with add_baseline, an accepted baseline),
  // unless it failed a check of its own (non-finite values).
  void update(const GoldenCase& c, CaseReport& r, const Image& actual, SuiteReport& suite,
              const std::string& ext) {
    const std::string golden = c.golden_path();
    if (r.result == CaseResult::kFail) {
      write_artifact(c, r, "actual" + ext, actual);
      r.messages.push_back("golden not written");
      return;
    }
    written_.insert(golden);
    r.result = CaseResult::kUpdated;
    const DeviceInfo& device = suite.devices[to_string(c.spec.context.backend)];
    std::error_code ec;
    if (options_.add_baseline && fs::exists(golden, ec)) {
      return add_baseline(c, r, actual, device);
    }
    // An identical golden is left alone: EXR files carry a date, and a rewrite would only
    // churn the repository.
    if (same_pixels(golden, actual)) {
      r.messages.push_back("unchanged " + golden);
      return;
    }
    if (Status s = write_golden(c, actual, device); !s) return error(r, s.error().format());
    r.messages.push_back("wrote " + golden);
    if (options_.add_baseline) {
      r.messages.push_back("(no golden yet: the first baseline is the primary golden)");
    } else {
      remove_accepted_baselines(c, r);
    }
  }

  void run_case(const GoldenCase& c, CaseReport& r, SuiteReport& suite) {
    if (!c.error.empty()) return error(r, c.error);
    std::error_code ec;
    fs::remove_all(artifact_dir(c), ec);  // a stale failure must not outlive a pass
    std::optional<Image> actual = render(c, r, suite);
    if (!actual) return;
    r.result = CaseResult::kPass;
    const std::string ext = c.spec.target.float_target ? ".exr" : ".png";
    if (c.spec.target.float_target && !c.allow_non_finite) {
      const NonFinite nf = compute_stats(*actual).non_finite;
      if (nf.nan_count + nf.inf_count > 0) {
        fail(r, "the render holds " + std::to_string(nf.nan_count) + " NaN and " +
                    std::to_string(nf.inf_count) + " Inf values; the first at pixel (" +
                    std::to_string(nf.first_x) + ", " + std::to_string(nf.first_y) +
                    ") counted from the top left, i.e. fragCoord (" + std::to_string(nf.first_x) +
                    ".5, " + std::to_string(actual->height - 1 - nf.first_y) +
                    ".5) (set allow_non_finite to accept them)");
      }
    }
    if (options_.fail_attempt && !options_.update) {  // a test seam (SuiteOptions)
      if (auto message = options_.fail_attempt(attempt_)) return fail(r, *message);
    }
    const std::string golden = c.golden_path();
    if (options_.update && !written_.count(golden)) return update(c, r, *actual, suite, ext);
    if (!fs::exists(golden, ec)) {
      write_artifact(c, r, "actual" + ext, *actual);
      return fail(r, "missing golden " + golden + "; create it with: toyrun test " +
                         quote(c.manifest) + " --update --case " + quote(c.name));
    }
    Verdict primary = compare(c, golden, *actual);
    if (!primary.usable) {
      write_artifact(c, r, "actual" + ext, *actual);
      for (const std::string& m : primary.failures) fail(r, m);
      return;
    }
    if (primary.error) return error(r, primary.failures.front());
    r.comparison = primary.all;
    r.checks = primary.outcomes;
    if (primary.failures.empty()) {
      r.baseline_file = golden;
    } else {
      // The primary failed: an accepted baseline of another machine may hold.
      std::vector<std::string> notes;
      if (match_accepted(c, r, *actual, primary, notes)) {
        if (options_.chaos_perturb != 0) probe_chaos(c, r, *actual);
        return;
      }
      for (const std::string& m : primary.failures) fail(r, m);
      for (const std::string& m : notes) fail(r, m);
    }
    if (options_.chaos_perturb != 0) probe_chaos(c, r, *actual);
    if (r.result == CaseResult::kFail) {
      write_artifact(c, r, "actual" + ext, *actual);
      write_artifact(c, r, "golden" + ext, *primary.expected);
      const double scale = std::max(primary.all.max_abs, 1.0 / 255.0);
      write_artifact(
          c, r, "diff.png",
          difference_heatmap(*actual, *primary.expected, std::isfinite(scale) ? scale : 1.0));
      if (!primary.flip.error.empty()) write_artifact(c, r, "flip.png", flip_heatmap(primary.flip));
    }
  }

  // A render against one golden file.
  struct Verdict {
    bool usable = true;                 // the file was read and has the render's size
    bool error = false;                 // the checks could not be evaluated
    std::vector<std::string> failures;  // failed checks, or why the file is unusable
    std::vector<CheckOutcome> outcomes;
    Comparison all;
    FlipResult flip;  // filled only when a check is a flip one
    std::optional<Image> expected;
  };

  static Verdict compare(const GoldenCase& c, const std::string& path, const Image& actual) {
    Verdict v;
    auto expected =
        read_image(path, c.spec.target.float_target ? ReadAs::kRGBA32F : ReadAs::kRGBA8);
    if (!expected) {
      v.usable = false;
      v.failures.push_back("unreadable golden: " + expected.error().message);
      return v;
    }
    if (expected->width != actual.width || expected->height != actual.height) {
      v.usable = false;
      v.failures.push_back("golden " + path + " is " + std::to_string(expected->width) + "x" +
                           std::to_string(expected->height) + ", the render " + c.size_tag() +
                           "; rewrite it with: toyrun test " + quote(c.manifest) +
                           " --update --case " + quote(c.name));
      return v;
    }
    auto outcomes = evaluate_checks(actual, *expected, c.checks, &v.all, {}, &v.flip);
    if (!outcomes) {
      v.error = true;
      v.failures.push_back(outcomes.error().message);
      return v;
    }
    v.outcomes = *outcomes;
    for (const CheckOutcome& o : v.outcomes) {
      if (!o.ok) v.failures.push_back(o.message());
    }
    v.expected = std::move(expected).value();
    return v;
  }

  // Tries the accepted baselines of the case's golden in their index's order; the first that
  // passes becomes the report's comparison. Otherwise `notes` says why each failed.
  bool match_accepted(const GoldenCase& c, CaseReport& r, const Image& actual,
                      const Verdict& primary, std::vector<std::string>& notes) {
    const std::string golden = c.golden_path();
    auto index = load_baseline_index(golden);
    if (!index) {
      r.result = CaseResult::kError;
      notes.push_back(index.error().message);
      return false;
    }
    const fs::path dir = fs::path(golden).parent_path();
    for (const Baseline& b : index->baselines) {
      const std::string path = (dir / b.file).string();
      Verdict v = compare(c, path, actual);
      if (v.usable && !v.error && v.failures.empty()) {
        r.comparison = v.all;
        r.checks = v.outcomes;
        r.baseline_file = path;
        r.accepted = b;
        r.messages.push_back("passed against the accepted baseline " + b.describe() +
                             "; the primary golden failed: " + primary.failures.front());
        return true;
      }
      notes.push_back("accepted baseline " + b.describe() + ": " +
                      (v.failures.empty() ? "failed" : v.failures.front()));
    }
    return false;
  }

  // --update --add-baseline with a primary golden: the render becomes this machine's accepted
  // baseline unless it already passes against the primary or an accepted baseline.
  void add_baseline(const GoldenCase& c, CaseReport& r, const Image& actual,
                    const DeviceInfo& device) {
    const std::string golden = c.golden_path();
    auto index = load_baseline_index(golden);
    if (!index) return error(r, index.error().message);
    const Verdict primary = compare(c, golden, actual);
    if (primary.usable && !primary.error && primary.failures.empty()) {
      r.result = CaseResult::kPass;
      r.baseline_file = golden;
      r.messages.push_back("no baseline added: the render passes against the primary golden " +
                           golden);
      return;
    }
    const fs::path dir = fs::path(golden).parent_path();
    for (const Baseline& b : index->baselines) {
      const Verdict v = compare(c, (dir / b.file).string(), actual);
      if (v.usable && !v.error && v.failures.empty()) {
        r.result = CaseResult::kPass;
        r.baseline_file = (dir / b.file).string();
        r.accepted = b;
        r.messages.push_back("no baseline added: the render passes against the accepted baseline " +
                             b.describe());
        return;
      }
    }
    Baseline b;
    b.renderer = device.renderer.empty() ? r.renderer : device.renderer;
    b.cpu_vendor = cpu_vendor();
    b.accepted = utc_date_today();
    b.backend = to_string(c.spec.context.backend);
    const int same = find_machine_baseline(*index, b.renderer, b.cpu_vendor);
    if (same >= 0) {
      b.file = index->baselines[static_cast<size_t>(same)].file;  // this machine's, replaced
    } else {
      const std::string tag = baseline_tag(b.renderer, b.cpu_vendor);
      b.file = baseline_file_name(golden, tag);
      for (int n = 2; std::any_of(index->baselines.begin(), index->baselines.end(),
                                  [&](const Baseline& o) { return o.file == b.file; });
           ++n) {
        b.file = baseline_file_name(golden, tag + "-" + std::to_string(n));
      }
    }
    const std::string path = (dir / b.file).string();
    if (!path_is_inside(path, c.golden_dir)) {
      return error(r, "SuiteOptions.add_baseline: " + path + " is outside " + c.golden_dir +
                          " (the manifest's golden folder)");
    }
    if (same >= 0) {
      index->baselines[static_cast<size_t>(same)] = b;
    } else {
      index->baselines.push_back(b);
    }
    if (Status s = write_image_with_file(path, actual, baseline_index_path(golden),
                                         baseline_index_json(*index));
        !s) {
      return error(r, s.error().format());
    }
    r.baseline_file = path;
    r.accepted = b;
    r.messages.push_back(std::string(same >= 0 ? "replaced" : "added") + " the accepted baseline " +
                         b.describe() + " beside " + golden + " (the primary golden is unchanged)");
  }

  // Plain --update replaced the primary's pixels: the accepted baselines showed the old image.
  void remove_accepted_baselines(const GoldenCase& c, CaseReport& r) {
    const std::string golden = c.golden_path();
    const std::string index_path = baseline_index_path(golden);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(index_path, ec))) return;
    auto index = load_baseline_index(golden);
    if (!index) {
      r.messages.push_back("accepted baselines not removed: " + index.error().message);
      return;
    }
    const fs::path dir = fs::path(golden).parent_path();
    int removed = 0;
    for (const Baseline& b : index->baselines) {
      const std::string path = (dir / b.file).string();
      if (path_is_inside(path, c.golden_dir) && fs::remove(path, ec)) ++removed;
    }
    if (path_is_inside(index_path, c.golden_dir)) fs::remove(index_path, ec);
    r.messages.push_back(
        "removed " + std::to_string(removed) + " accepted baseline" + (removed == 1 ? "" : "s") +
        " and " + index_path +
        " (they showed the old image; add them again with SuiteOptions.add_baseline)");
  }

  SessionPool& sessions_;
  const SuiteOptions& options_;
  std::map<std::string, Image> images_;
  std::set<std::string> written_;  // goldens written by this run (--update)
  int attempt_ = 0;                // of the case running: 0, or the retry's number
};

GoldenCaseRunner::GoldenCaseRunner(SessionPool& sessions, const SuiteOptions& options)
    : impl_(std::make_unique<SuiteRunner>(sessions, options)) {}
GoldenCaseRunner::~GoldenCaseRunner() = default;
CaseReport GoldenCaseRunner::run(const GoldenCase& c, SuiteReport& suite, int attempt) {
  return impl_->run(c, suite, attempt);
}

SuiteReport run_golden_suite(SessionPool& sessions, const std::vector<GoldenCase>& cases,
                             const SuiteOptions& options) {
  const auto t0 = Clock::now();
  SuiteReport suite;
  // Images are cached per render key and not needed after the run; the runner lives only here.
  GoldenCaseRunner runner(sessions, options);
  for (const GoldenCase& c : cases) {
    if (options.on_case_start) options.on_case_start(c);
    suite.cases.push_back(
        run_with_retries(c, options, [&](int attempt) { return runner.run(c, suite, attempt); }));
    if (options.on_case) options.on_case(suite.cases.back());
  }
  suite.wall_ms = ms_since(t0);
  return suite;
}

}  // namespace toyrun
