#include "toyrun/render_job.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "toyrun/clock.hpp"
#include "toyrun/compile_pipeline.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun {
namespace {

Date advance(Date d, double seconds) {
  d.seconds = static_cast<float>(static_cast<double>(d.seconds) + seconds);
  return d;
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

Result<FrameRange> parse_frame_range(const std::string& text) {
  FrameRange r;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d:%d%c", &r.first, &r.last, &extra) == 2 ||
      (std::sscanf(text.c_str(), "%d%c", &r.first, &extra) == 1 && (r.last = r.first, true))) {
    if (r.first >= 0 && r.last >= r.first) return r;
  }
  return make_error(ErrorKind::kUsage, text + ": expected N or FIRST:LAST with 0 <= FIRST <= LAST");
}

Result<std::pair<int, int>> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 1 || h < 1) {
    return make_error(ErrorKind::kUsage, text + ": expected WxH, e.g. 800x450");
  }
  return std::pair{w, h};
}

bool has_frame_conversion(const std::string& pattern) {
  for (size_t i = 0; i + 1 < pattern.size(); ++i) {
    if (pattern[i] == '%' && pattern[i + 1] == '%') {
      ++i;
    } else if (pattern[i] == '%') {
      return true;
    }
  }
  return false;
}

Result<std::string> format_frame_path(const std::string& pattern, int frame) {
  std::string out;
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    bool zero = j < pattern.size() && pattern[j] == '0';
    int width = 0;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) {
      width = width * 10 + (pattern[j] - '0');
      ++j;
    }
    if (j >= pattern.size() || pattern[j] != 'd' || width > 16 || ++conversions > 1) {
      return make_error(ErrorKind::kUsage,
                        "-o " + pattern + ": the frame pattern takes one %d or %0Nd");
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, zero ? "%0*d" : "%*d", width, frame);
    out += buf;
    i = j;
  }
  return out;
}

FrameInput frame_input(const RenderSpec& job, std::optional<int> frame_index) {
  FrameInput in;
  std::optional<int> frame = frame_index ? frame_index : job.frame;
  std::optional<double> time = frame_index ? std::nullopt : job.time;
  in.timing = fixed_timestep(frame, time, job.fps);
  in.mouse = job.mouse;
  in.date = job.date ? *job.date : advance(kDefaultOfflineDate, in.timing.time);
  return in;
}

namespace {
constexpr int kMaxPrefaultSide = 16384;  // the largest framebuffer side llvmpipe allows
}  // namespace

int first_frame(const RenderSpec& spec) {
  return spec.frames ? spec.frames->first : frame_input(spec, std::nullopt).timing.frame;
}

Result<int> simulate_frames_before(Renderer& renderer, const RenderSpec& spec) {
  const int first = first_frame(spec);
  if (!renderer.usage().feedback || first <= 0) return 0;
  if (first > kMaxSimulatedFrames) {
    return make_error(ErrorKind::kUsage,
                      "frame " + std::to_string(first) +
                          " of a scene whose buffers read their last frame needs every frame "
                          "before it drawn first; at most " +
                          std::to_string(kMaxSimulatedFrames) + " are");
  }
  for (int f = 0; f < first; ++f) {
    if (Status s = renderer.simulate(frame_input(spec, f), spec.timeout_s); !s) {
      return std::move(s).error();
    }
  }
  return first;
}

Result<RenderStats> run_render_job(Session& session, const Scene& scene, const RenderJob& job,
                                   const ProgressFn& progress, Image* image_storage) {
  const auto t_start = Clock::now();
  const RenderSpec& spec = job.spec;
  RenderStats stats;
  const bool sequence = spec.frames.has_value();
  if (sequence && spec.frames->count() > 1 && !has_frame_conversion(job.output)) {
    return make_error(ErrorKind::kUsage, "-o " + job.output +
                                             ": a sequence needs a frame pattern such as "
                                             "frames/f%04d.png");
  }
  const PixelFormat format = spec.target.float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
  Image local;
  Image& image = image_storage ? *image_storage : local;
  Renderer& renderer = session.renderer();
  stats.warnings = scene.warnings;
  stats.device = renderer.device();

  auto report = renderer.load(scene);
  if (!report) return std::move(report).error();
  stats.compile_ms = report->compile_ms;
  stats.upload_ms = report->upload_ms;
  stats.usage = report->usage;
  for (const Diagnostic& d : report->warnings) stats.warnings.push_back(d);
  if (Status s = renderer.set_target(spec.target); !s) return std::move(s).error();

  auto t_sim = Clock::now();
  auto simulated = simulate_frames_before(renderer, spec);
  if (!simulated) return std::move(simulated).error();
  stats.frames_simulated = *simulated;
  stats.simulate_ms = ms_since(t_sim);

  const FrameRange range = sequence ? *spec.frames : FrameRange{0, 0};
  // A shader that depends on nothing that changes between frames is drawn once.
  const bool draw_once = !report->usage.animated();
  std::string first_file, encoded;  // a static sequence encodes its one frame once
  bool have_image = false;
  for (int f = range.first; f <= range.last; ++f) {
    if (!have_image || !draw_once) {
      auto t0 = Clock::now();
      const FrameInput input = frame_input(spec, sequence ? std::optional<int>(f) : std::nullopt);
      if (Status s = renderer.draw(input, spec.timeout_s); !s) return std::move(s).error();
      const double frame_ms = ms_since(t0);
      if (stats.frames_drawn == 0) stats.first_draw_ms = frame_ms;
      stats.draw_ms += frame_ms;
      ++stats.frames_drawn;
      t0 = Clock::now();
      if (Status s = renderer.read_pixels_into(format, image); !s) return std::move(s).error();
      have_image = true;
      stats.readback_ms += ms_since(t0);
    }
    auto t0 = Clock::now();
    auto path = format_frame_path(job.output, f);
    if (!path) return std::move(path).error();
    std::filesystem::path parent = std::filesystem::path(*path).parent_path();
    if (!parent.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(parent, ec);
    }
    if (draw_once && !first_file.empty() && encoded.empty()) encoded = read_whole_file(first_file);
    if (!encoded.empty()) {
      // The same frame again: its encoded bytes are copied, not encoded anew.
      if (Status s = write_file_atomic(*path, encoded); !s) return std::move(s).error();
    } else {
      if (Status s = write_image(*path, image); !s) return std::move(s).error();
      first_file = *path;
    }
    stats.encode_ms += ms_since(t0);
    ++stats.frames_written;
    if (progress) progress(f - range.first + 1, range.count());
  }
  stats.total_ms = ms_since(t_start);
  return stats;
}

std::optional<CompileWeight> scene_compile_weight(const Scene& scene) {
  std::optional<CompileWeight> worst;
  for (const PassDesc& pass : scene.passes) {
    // The text the driver gets: the WebGL2 rewrite's index clamps alone stop NIR's forced
    // unrolling of loops that index arrays with their counter (docs/compile-time.md).
    const std::string text =
        apply_webgl_semantics(wrap_pass(scene, pass).wrapped.text, scene.webgl).text;
    auto pre = preprocess_for_estimate(text);
    if (!pre) continue;
    const CompileWeight w = estimate_compile_weight(*pre);
    if (!worst || w.largest_block > worst->largest_block) worst = w;
  }
  return worst;
}

Result<RenderStats> render_once(const RenderJob& job, const ProgressFn& progress) {
  const auto t_start = Clock::now();
  const RenderSpec& spec = job.spec;
  auto t0 = Clock::now();
  auto scene = load_scene(spec.shader, spec.scene);
  if (!scene) return std::move(scene).error();
  const double load_ms = ms_since(t0);
  Workload workload;
  workload.command = Command::kRender;
  workload.frames = (spec.frames ? spec.frames->count() : 1) + std::max(0, first_frame(spec));
  workload.pixels = static_cast<double>(spec.target.width) * spec.target.height;
  const char* user_perf_env = std::getenv("GALLIVM_PERF");
  const std::string user_perf = user_perf_env ? user_perf_env : "";
  CompileDecision decision;
  // --opt fast is applied before the context: llvmpipe reads GALLIVM_PERF once, when the first
  // context is made. auto only chooses between full and nounroll (a per-shader source rewrite),
  // so its estimate runs on the idle core while the other creates the context.
  if (job.opt == OptRequest::kFast || job.opt == OptRequest::kNoUnroll) {
    decision = decide_compile_policy(job.opt, workload, std::nullopt, user_perf);
    const std::string perf =
        gallivm_perf_value(user_perf, user_perf_env != nullptr, decision.mode.llvm);
    if (!perf.empty()) setenv("GALLIVM_PERF", perf.c_str(), 1);
  }
  std::optional<CompileWeight> weight;
  // The output image's memory is touched on the idle core while the other creates the context:
  // first-touching fresh memory is slow here (~2.5 ms per MB), and context creation is serial.
  const PixelFormat format = spec.target.float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
  Image image;
  // Only sizes a driver could draw: a bad size is set_target's error, not a failed allocation.
  const bool prefault =
      spec.target.width <= kMaxPrefaultSide && spec.target.height <= kMaxPrefaultSide;
  auto session = Session::open(spec.context, [&] {
    if (prefault) image = Image::make(spec.target.width, spec.target.height, format);
    if (job.opt == OptRequest::kAuto) weight = scene_compile_weight(*scene);
  });
  if (!session) return std::move(session).error();
  if (job.opt == OptRequest::kAuto) {
    decision = decide_compile_policy(job.opt, workload, weight, user_perf);
    if (decision.mode.llvm == LlvmOpt::kFast) {  // too late for this process: keep the default
      decision.mode.llvm = LlvmOpt::kFull;
      decision.reason += "; LLVM's level stays full (--opt fast sets it)";
    }
  }
  scene->no_unroll = decision.mode.no_unroll;
  auto stats = run_render_job(*session, *scene, job, progress, &image);
  if (!stats) return stats;
  stats->load_ms = load_ms;
  stats->compile_mode = to_string(decision.mode);
  stats->compile_reason = decision.reason;
  stats->context_ms = session->open_ms();
  stats->total_ms = ms_since(t_start);
  return stats;
}

Result<RenderStats> render_in_session(Session& session, const RenderJob& job,
                                      const ProgressFn& progress, Image* image) {
  const auto t_start = Clock::now();
  const RenderSpec& spec = job.spec;
  auto t0 = Clock::now();
  auto scene = load_scene(spec.shader, spec.scene);
  if (!scene) return std::move(scene).error();
  const double load_ms = ms_since(t0);
  Workload workload;
  workload.command = Command::kRender;
  workload.frames = (spec.frames ? spec.frames->count() : 1) + std::max(0, first_frame(spec));
  workload.pixels = static_cast<double>(spec.target.width) * spec.target.height;
  const char* user_perf_env = std::getenv("GALLIVM_PERF");
  const std::string user_perf = user_perf_env ? user_perf_env : "";
  std::optional<CompileWeight> weight;
  if (job.opt == OptRequest::kAuto) weight = scene_compile_weight(*scene);
  CompileDecision decision = decide_compile_policy(job.opt, workload, weight, user_perf);
  if (job.opt == OptRequest::kAuto && decision.mode.llvm == LlvmOpt::kFast) {
    decision.mode.llvm = LlvmOpt::kFull;  // the session's context was made already
    decision.reason += "; LLVM's level stays full (--opt fast sets it)";
  }
  scene->no_unroll = decision.mode.no_unroll;
  auto stats = run_render_job(session, *scene, job, progress, image);
  if (!stats) return stats;
  stats->load_ms = load_ms;
  stats->compile_mode = to_string(decision.mode);
  stats->compile_reason = decision.reason;
  stats->total_ms = ms_since(t_start);
  return stats;
}

}  // namespace toyrun
