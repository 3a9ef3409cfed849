#include "toyrun/render_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

#include "toyrun/clock.hpp"
#include "toyrun/compile_pipeline.hpp"
#include "toyrun/frame_memory.hpp"
#include "toyrun/glsl_scan.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/pass_output.hpp"
#include "toyrun/point_cloud.hpp"
#include "toyrun/strict_number.hpp"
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
  const auto bad = [&] {
    return make_error(ErrorKind::kUsage, text +
                                             ": expected N or FIRST:LAST with 0 <= FIRST <= "
                                             "LAST <= " +
                                             std::to_string(kMaxFrameIndex));
  };
  const size_t colon = text.find(':');
  const std::string_view all(text);
  auto first = parse_integer(all.substr(0, colon), 0, kMaxFrameIndex);
  auto last =
      colon == std::string::npos ? first : parse_integer(all.substr(colon + 1), 0, kMaxFrameIndex);
  if (!first || !last || *last < *first) return bad();
  return FrameRange{static_cast<int>(*first), static_cast<int>(*last)};
}

Result<std::pair<int, int>> parse_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x != std::string::npos) {
    const std::string_view all(text);
    auto w = parse_integer(all.substr(0, x), 1, kMaxSizeSide);
    auto h = parse_integer(all.substr(x + 1), 1, kMaxSizeSide);
    if (w && h) return std::pair{static_cast<int>(*w), static_cast<int>(*h)};
  }
  return make_error(ErrorKind::kUsage, text + ": expected WxH, e.g. 800x450, each side from 1 to " +
                                           std::to_string(kMaxSizeSide));
}

Result<Scene> load_spec_scene(const RenderSpec& spec) {
  SceneOptions options = spec.scene;
  options.load_timeout_s = spec.timeout_s;
  return load_scene(spec.shader, options);
}

Status check_frame_inputs(const RenderSpec& spec) {
  const auto bad = [](const std::string& what) {
    return Status(make_error(ErrorKind::kUsage, what));
  };
  if (!(spec.fps >= kMinFps && spec.fps <= kMaxFps)) {
    return bad("fps " + exact_number(spec.fps) + ": expected a number " +
               describe_range(kMinFps, kMaxFps));
  }
  if (!(spec.timeout_s >= 0 && spec.timeout_s <= kMaxTimeoutSeconds)) {
    return bad("timeout " + exact_number(spec.timeout_s) + ": expected seconds " +
               describe_range(0.0, kMaxTimeoutSeconds) + " (0: no limit)");
  }
  if (spec.frame && (*spec.frame < 0 || *spec.frame > kMaxFrameIndex)) {
    return bad("frame " + std::to_string(*spec.frame) + ": expected an integer " +
               describe_range(int64_t{0}, int64_t{kMaxFrameIndex}));
  }
  if (spec.frames && (spec.frames->first < 0 || spec.frames->last < spec.frames->first ||
                      spec.frames->last > kMaxFrameIndex)) {
    return bad("frames " + std::to_string(spec.frames->first) + ":" +
               std::to_string(spec.frames->last) +
               ": expected 0 <= FIRST <= LAST <= " + std::to_string(kMaxFrameIndex));
  }
  if (spec.time) {
    const double t = *spec.time;
    if (!(t >= 0 && t <= kMaxTimeSeconds)) {
      return bad("time " + exact_number(t) + ": expected seconds " +
                 describe_range(0.0, kMaxTimeSeconds));
    }
    if (!spec.frame && std::floor(t * spec.fps) > kMaxFrameIndex) {
      return bad("time " + exact_number(t) + " at " + exact_number(spec.fps) + " fps is frame " +
                 exact_number(std::floor(t * spec.fps)) + ", past the last frame allowed (" +
                 std::to_string(kMaxFrameIndex) + ")");
    }
  }
  return Status::success();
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
                        "RenderJob.output " + pattern + ": the frame pattern takes one %d or %0Nd");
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
  in.mouse = job.input ? input_at(*job.input, in.timing.frame).mouse : job.mouse;
  in.date = job.date ? *job.date : advance(kDefaultOfflineDate, in.timing.time);
  return in;
}

namespace {
constexpr int kMaxPrefaultSide = 16384;  // the largest framebuffer side llvmpipe allows
}  // namespace

void apply_frame_keyboard(Renderer& renderer, const RenderSpec& spec, int frame) {
  if (spec.input && spec.input->has_keys()) {
    renderer.set_keyboard(input_at(*spec.input, frame).keyboard);
  }
}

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
    apply_frame_keyboard(renderer, spec, f);
    if (Status s = renderer.simulate(frame_input(spec, f), spec.timeout_s); !s) {
      return std::move(s).error();
    }
  }
  return first;
}

namespace {

// Missing folders above `path` are created; failing to is the error.
Status create_parent_folders(const std::string& path, const std::string& flag) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return {};
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    return make_error(ErrorKind::kInput, flag + " " + path + ": cannot create the folder '" +
                                             parent.string() + "': " + ec.message());
  }
  return {};
}

// Which passes a job reads (RenderJob::pass, ::pointcloud_pass), checked against its scene and
// its other outputs before anything is drawn.
struct PassPlan {
  int output = -1;      // the pass written to -o
  int faces = 1;        // 6 for Cube A
  int pointcloud = -1;  // the position pass of --pointcloud; -1: no cloud
};

Result<PassPlan> plan_passes(const Scene& scene, const RenderJob& job) {
  PassPlan plan;
  plan.output = static_cast<int>(scene.passes.size()) - 1;  // the Image pass is last
  if (!job.pass.empty()) {
    auto index = find_pass(scene, job.pass, "RenderJob.pass");
    if (!index) return std::move(index).error();
    plan.output = *index;
  }
  const bool sequence = job.spec.frames && job.spec.frames->count() > 1;
  if (scene.passes[static_cast<size_t>(plan.output)].kind == PassKind::kCubeMap) {
    plan.faces = 6;
    if (is_video_path(job.output)) {
      return make_error(ErrorKind::kUsage,
                        "RenderJob.pass " + job.pass + ": Cube A is six images, not a video");
    }
  }
  if (job.pointcloud.empty()) return plan;
  const std::string& ply = job.pointcloud;
  if (!ply.ends_with(".ply")) {
    return make_error(ErrorKind::kUsage,
                      "RenderJob.pointcloud " + ply + ": the cloud is written as .ply");
  }
  if (sequence) {
    return make_error(
        ErrorKind::kUsage,
        "RenderJob.pointcloud writes one frame's cloud: RenderSpec.frame or RenderSpec.time, "
        "not RenderSpec.frames");
  }
  auto index = find_pass(scene, job.pointcloud_pass, "RenderJob.pointcloud_pass");
  if (!index) return std::move(index).error();
  const PassKind kind = scene.passes[static_cast<size_t>(*index)].kind;
  if (kind == PassKind::kCubeMap) {
    return make_error(ErrorKind::kUsage, "RenderJob.pointcloud_pass " + job.pointcloud_pass +
                                             ": Cube A's faces are not the Image pass's pixels; "
                                             "name a buffer pass");
  }
  if (kind == PassKind::kImage && !job.spec.target.float_target) {
    return make_error(ErrorKind::kUsage, "RenderJob.pointcloud_pass " + job.pointcloud_pass +
                                             ": positions from the Image pass need "
                                             "TargetOptions.float_target");
  }
  plan.pointcloud = *index;
  if (Status s = check_output_path(ply); !s) return std::move(s).error();
  return plan;
}

// Cube A's six faces after a draw, each to its cube_face_path.
Status write_cube_faces(Renderer& renderer, int pass, PixelFormat format, const std::string& path,
                        Image& image) {
  for (int face = 0; face < 6; ++face) {
    if (Status s = renderer.read_pass_into(pass, format, face, image); !s) return s;
    if (Status s = write_image(cube_face_path(path, face), image); !s) return s;
  }
  return {};
}

// The cloud of the last frame drawn: `plan.pointcloud`'s hits, coloured from the Image pass.
Result<int> write_point_cloud(Renderer& renderer, const Scene& scene, const PassPlan& plan,
                              const std::string& path) {
  Image positions, colors;
  if (Status s = renderer.read_pass_into(plan.pointcloud, PixelFormat::kRGBA32F, 0, positions);
      !s) {
    return std::move(s).error();
  }
  const int image = static_cast<int>(scene.passes.size()) - 1;
  if (Status s = renderer.read_pass_into(image, PixelFormat::kRGBA8, 0, colors); !s) {
    return std::move(s).error();
  }
  auto points = extract_point_cloud(
      positions, colors,
      "RenderJob.pointcloud_pass " + shadertoy_pass_name(scene, plan.pointcloud));
  if (!points) return std::move(points).error();
  if (Status s = create_parent_folders(path, "RenderJob.pointcloud"); !s)
    return std::move(s).error();
  if (Status s = write_ply(path, *points); !s) return std::move(s).error();
  return static_cast<int>(points->size());
}

}  // namespace

namespace {

// What a job's outputs allow, checked before anything is drawn: a video is RGBA8, a sequence
// of files needs a frame pattern, and a path no image can be written to is found now.
Status check_job_outputs(const RenderJob& job, bool write_images) {
  const RenderSpec& spec = job.spec;
  const bool video = is_video_path(job.output);
  if (video && spec.target.float_target) {
    return make_error(ErrorKind::kUsage, "RenderJob.output " + job.output +
                                             ": a video is RGBA8 (no TargetOptions.float_target)");
  }
  if (spec.frames && spec.frames->count() > 1 && !has_frame_conversion(job.output) && !video) {
    return make_error(ErrorKind::kUsage, "RenderJob.output " + job.output +
                                             ": a sequence needs a frame pattern such as "
                                             "frames/f%04d.png");
  }
  if (write_images) return check_output_path(job.output);
  return {};
}

Result<std::unique_ptr<VideoWriter>> open_video(const RenderJob& job) {
  const std::filesystem::path parent = std::filesystem::path(job.output).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  const TargetOptions& t = job.spec.target;
  return VideoWriter::open(job.output, t.width, t.height, job.spec.fps, job.video);
}

// Where a job's frames go, one frame at a time: a video encoder, or files (Cube A's six faces;
// a static sequence's one frame encoded once and its bytes copied to the other files).
class FrameSink {
 public:
  FrameSink(const RenderJob& job, const PassPlan& plan, PixelFormat format, bool draw_once)
      : job_(job), plan_(plan), format_(format), draw_once_(draw_once) {}

  Status open() {
    if (!is_video_path(job_.output)) return {};
    auto w = open_video(job_);
    if (!w) return std::move(w).error();
    writer_ = std::move(w).value();
    return {};
  }

  // `image` is the frame read back; Cube A's faces are read into it one after another.
  Status write(Renderer& renderer, Image& image, int frame) {
    if (writer_) return writer_->write(image);  // every frame is encoded: a video has no copy
    auto path = format_frame_path(job_.output, frame);
    if (!path) return std::move(path).error();
    if (Status s = create_parent_folders(*path, "RenderJob.output"); !s) return s;
    if (draw_once_ && !first_file_.empty() && encoded_.empty()) {
      encoded_ = read_whole_file(first_file_);
    }
    if (plan_.faces > 1) {  // Cube A: six files
      return write_cube_faces(renderer, plan_.output, format_, *path, image);
    }
    // The same frame again: its encoded bytes are copied, not encoded anew.
    if (!encoded_.empty()) return write_file_atomic(*path, encoded_);
    if (Status s = write_image(*path, image); !s) return s;
    first_file_ = *path;
    return {};
  }

  Status finish() { return writer_ ? writer_->finish() : Status{}; }

 private:
  const RenderJob& job_;
  const PassPlan& plan_;
  PixelFormat format_;
  bool draw_once_;
  std::unique_ptr<VideoWriter> writer_;
  std::string first_file_, encoded_;
};

// Draws frame `f` (or the single frame) and reads the output pass back into `image`.
Status draw_frame(Renderer& renderer, const RenderSpec& spec, std::optional<int> f,
                  const PassPlan& plan, bool read_back, Image& image, RenderStats& stats) {
  auto t0 = Clock::now();
  const FrameInput input = frame_input(spec, f);
  apply_frame_keyboard(renderer, spec, input.timing.frame);
  if (Status s = renderer.draw(input, spec.timeout_s); !s) return s;
  const double frame_ms = ms_since(t0);
  if (stats.frames_drawn == 0) stats.first_draw_ms = frame_ms;
  stats.draw_ms += frame_ms;
  ++stats.frames_drawn;
  t0 = Clock::now();
  if (plan.faces == 1 && read_back) {
    const PixelFormat format =
        spec.target.float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
    if (Status s = renderer.read_pass_into(plan.output, format, 0, image); !s) return s;
  }
  stats.readback_ms += ms_since(t0);
  return {};
}

// Loads the scene into the session's renderer and sets its target; the compile's figures and
// warnings go into `stats`.
Result<CompileReport> load_scene(Renderer& renderer, const Scene& scene, const RenderSpec& spec,
                                 RenderStats& stats) {
  stats.warnings = scene.warnings;
  stats.device = renderer.device();
  auto report = renderer.load(scene, spec.timeout_s);
  if (!report) return std::move(report).error();
  stats.compile_ms = report->compile_ms;
  stats.upload_ms = report->upload_ms;
  stats.usage = report->usage;
  for (const Diagnostic& d : report->warnings) stats.warnings.push_back(d);
  if (Status s = renderer.set_target(spec.target); !s) return std::move(s).error();
  return report;
}

}  // namespace

Result<RenderStats> run_render_job(Session& session, const Scene& scene, const RenderJob& job,
                                   const ProgressFn& progress, Image* image_storage) {
  const auto t_start = Clock::now();
  const RenderSpec& spec = job.spec;
  RenderStats stats;
  if (Status s = check_frame_inputs(spec); !s) return std::move(s).error();
  auto plan = plan_passes(scene, job);
  if (!plan) return std::move(plan).error();
  const bool write_images = !job.output.empty() || plan->pointcloud < 0;  // a cloud alone
  if (Status s = check_job_outputs(job, write_images); !s) return std::move(s).error();
  Image local;
  Image& image = image_storage ? *image_storage : local;
  Renderer& renderer = session.renderer();
  auto report = load_scene(renderer, scene, spec, stats);
  if (!report) return std::move(report).error();
  const MediaCost media_before = renderer.media_cost();
  // A shader that depends on nothing that changes between frames is drawn once.
  const bool draw_once = !report->usage.animated() && !spec.input;
  const PixelFormat format = spec.target.float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
  FrameSink sink(job, *plan, format, draw_once);
  if (write_images) {
    if (Status s = sink.open(); !s) return std::move(s).error();
  }
  auto t_sim = Clock::now();
  auto simulated = simulate_frames_before(renderer, spec);
  if (!simulated) return std::move(simulated).error();
  stats.frames_simulated = *simulated;
  stats.simulate_ms = ms_since(t_sim);

  const bool sequence = spec.frames.has_value();
  const FrameRange range = sequence ? *spec.frames : FrameRange{0, 0};
  for (int f = range.first; f <= range.last; ++f) {
    if (stats.frames_drawn == 0 || !draw_once) {
      const std::optional<int> frame = sequence ? std::optional<int>(f) : std::nullopt;
      if (Status s = draw_frame(renderer, spec, frame, *plan, write_images, image, stats); !s) {
        return std::move(s).error();
      }
    }
    if (!write_images) continue;
    const auto t0 = Clock::now();
    if (Status s = sink.write(renderer, image, f); !s) return std::move(s).error();
    stats.encode_ms += ms_since(t0);
    ++stats.frames_written;
    if (progress) progress(f - range.first + 1, range.count());
  }
  const auto t_finish = Clock::now();
  if (Status s = sink.finish(); !s) return std::move(s).error();
  stats.encode_ms += ms_since(t_finish);
  if (plan->pointcloud >= 0) {
    const auto t0 = Clock::now();
    auto points = write_point_cloud(renderer, scene, *plan, job.pointcloud);
    if (!points) return std::move(points).error();
    stats.points = *points;
    stats.encode_ms += ms_since(t0);
  }
  const MediaCost media_after = renderer.media_cost();
  stats.media.frames_uploaded = media_after.frames_uploaded - media_before.frames_uploaded;
  stats.media.decode_ms = media_after.decode_ms - media_before.decode_ms;
  stats.media.analyse_ms = media_after.analyse_ms - media_before.analyse_ms;
  stats.total_ms = ms_since(t_start);
  return stats;
}

namespace {

// What a render job asks of the compile: its frames (simulated ones too) and their size.
// Whether the scene's picture can change from frame to frame, from its text alone (before any
// compile): a buffer may carry state, or some pass's code (or Common) names a uniform that
// changes. Text names every uniform the compiled program reads, so `false` is certain; the
// renderer decides from the driver's active uniforms once compiled (ShaderUsage::animated).
bool may_animate(const Scene& scene, const RenderSpec& spec) {
  if (spec.input || scene.passes.size() > 1) return true;
  static constexpr const char* kChanging[] = {"iTime",  "iTimeDelta", "iFrame",      "iFrameRate",
                                              "iMouse", "iDate",      "iChannelTime"};
  for (const PassDesc& pass : scene.passes) {
    for (const char* name : kChanging) {
      if (glsl::uses_word(pass.source.code, name)) return true;
      if (scene.common && glsl::uses_word(scene.common->code, name)) return true;
    }
  }
  return false;
}

Workload render_workload(const RenderSpec& spec, const Scene& scene) {
  Workload workload;
  // A picture that cannot change is drawn once, however many frames are written; the frames
  // before the first are run only for buffers (simulate_frames_before).
  if (!may_animate(scene, spec)) return workload;
  workload.frames = spec.frames ? spec.frames->count() : 1;
  if (scene.passes.size() > 1) workload.frames += std::max(0, first_frame(spec));
  return workload;
}

Result<RenderStats> run_decided(Session& session, Scene& scene, const RenderJob& job,
                                const CompileDecision& decision, const ProgressFn& progress,
                                Image* image, double load_ms) {
  scene.no_unroll = decision.mode.no_unroll;
  auto stats = run_render_job(session, scene, job, progress, image);
  if (!stats) return stats;
  stats->load_ms = load_ms;
  stats->compile_mode = to_string(decision.mode);
  stats->compile_reason = decision.reason;
  return stats;
}

}  // namespace

namespace {

// The frame's memory as llvmpipe would need it, from the scene alone (before any context).
FrameFootprint software_footprint(const Scene& scene, const TargetOptions& target) {
  return frame_footprint(target.width, target.height, target.float_target, scene.passes,
                         [](const PassDesc& p) { return p.kind; });
}

}  // namespace

Result<RenderStats> render_once(const RenderJob& job, const ProgressFn& progress) {
  const auto t_start = Clock::now();
  const RenderSpec& spec = job.spec;
  if (Status s = check_frame_inputs(spec); !s) return std::move(s).error();  // before any GL
  auto t0 = Clock::now();
  auto scene = load_spec_scene(spec);
  if (!scene) return std::move(scene).error();
  if (auto plan = plan_passes(*scene, job); !plan) return std::move(plan).error();  // before GL
  const double load_ms = ms_since(t0);
  // llvmpipe reads GALLIVM_PERF once, when the process's first context is made: decided now.
  const CompileDecision decision = plan_compile(job.opt, render_workload(spec, *scene), job.probe);
  // The output image's memory is touched on the idle core while the other creates the context:
  // first-touching fresh memory is slow here (~2.5 ms per MB), and context creation is serial.
  const PixelFormat format = spec.target.float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
  Image image;
  // Only sizes a driver could draw and frames that fit in memory: a bad size or a frame too
  // large is set_target's error (frame_memory.hpp), not a failed or crippling allocation.
  const bool prefault =
      spec.target.width <= kMaxPrefaultSide && spec.target.height <= kMaxPrefaultSide &&
      check_frame_memory(software_footprint(*scene, spec.target), available_memory_bytes()).ok();
  auto session = Session::open(spec.context, [&] {
    if (prefault) image = Image::make(spec.target.width, spec.target.height, format);
  });
  if (!session) return std::move(session).error();
  auto stats = run_decided(*session, *scene, job, decision, progress, &image, load_ms);
  if (!stats) return stats;
  stats->context_ms = session->open_ms();
  stats->total_ms = ms_since(t_start);
  return stats;
}

Result<RenderStats> render_in_session(Session& session, const RenderJob& job,
                                      const ProgressFn& progress, Image* image) {
  const auto t_start = Clock::now();
  const RenderSpec& spec = job.spec;
  auto t0 = Clock::now();
  auto scene = load_spec_scene(spec);
  if (!scene) return std::move(scene).error();
  const double load_ms = ms_since(t0);
  // LLVM's level is the process's, set before the session opened (plan_compile); the loop
  // rewrite is per shader.
  CompileDecision decision;
  decision.mode.llvm = process_llvm_opt();
  decision.mode.no_unroll = job.opt == OptRequest::kNoUnroll;
  decision.reason = std::string("the session's process compiles with ") +
                    (decision.mode.llvm == LlvmOpt::kFast ? "nopt" : "Mesa's default level");
  auto stats = run_decided(session, *scene, job, decision, progress, image, load_ms);
  if (!stats) return stats;
  stats->total_ms = ms_since(t_start);
  return stats;
}

}  // namespace toyrun
