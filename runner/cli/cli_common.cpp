#include "cli_common.hpp"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "toyrun/harness/diagnostics_json.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/input_file.hpp"
#include "toyrun/strict_number.hpp"
#include "toyrun/watchdog.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun::cli {

void add_max_file_flag(CLI::App& app) {
  app.add_option_function<int64_t>(
         "--max-file-mb",
         [](int64_t mib) {
           set_input_limits(input_limits_of_at_least(static_cast<uint64_t>(mib)));
         },
         "Read input files up to this many MiB (default: a shader or include 4, with its includes "
         "16, a manifest or export 16, an image 512)")
      ->check(integer_in(1, static_cast<int64_t>(kMaxFileMbFlag)));
}

void add_scene_content_flags(CLI::App& app, SceneFlags& flags) {
  add_max_file_flag(app);
  app.add_option("-D,--define", flags.defines,
                 "Define a macro before the shader's code: -D NAME=VALUE (repeatable)");
  for (int i = 0; i < kChannelCount; ++i) {
    app.add_option("--channel" + std::to_string(i), flags.channels[i],
                   "iChannel" + std::to_string(i) +
                       ": PATH[,type=2d|cube|3d|video|music|webcam|mic,filter=nearest|linear|"
                       "mipmap,wrap=clamp|repeat,vflip=true|false]; PATH may be "
                       "builtin://sky|faces|noise|checker, a cube pattern with {}, a folder of "
                       "six faces, a .bin volume, a video (.webm .ogv .mp4) or audio (.mp3 .ogg "
                       ".wav)");
  }
  app.add_option("--media-dir", flags.media_dirs,
                 "A folder besides the shader's own that its #include, #iChannel files and an "
                 "export's media may come from; an export's media are looked for in it by "
                 "their /media/a/ path, hash name or preset name (repeatable)");
  app.add_option("--missing-media", flags.missing_media,
                 "An export's medium found nowhere: error (exit 3, naming the names tried) or "
                 "black (an empty channel and a warning, as the site shows a medium loading)")
      ->capture_default_str();
  app.add_option("--webcam", flags.webcam,
                 "The file an export's webcam inputs show (a video, looped, or an image); "
                 "without it they are black");
  app.add_option("--mic", flags.mic,
                 "The audio file an export's microphone inputs hear; without it they are silent");
  app.add_option("--media-map", flags.media_map,
                 "URL=FILE: the file read for an input whose src is URL (a musicstream's "
                 "SoundCloud URL, or a video or music src); repeatable");
}

void add_scene_flags(CLI::App& app, SceneFlags& flags, bool with_size) {
  add_scene_content_flags(app, flags);
  app.add_option("--backend", flags.backend,
                 "GL backend: egl (OpenGL ES 3, default) or osmesa (desktop GL 3.3); in `view`, "
                 "the window's ES or desktop context")
      ->capture_default_str();
  if (with_size) {
    app.add_option("--size", flags.size, "Output size WxH")->capture_default_str();
  }
  app.add_option("--precision", flags.precision,
                 "webgl: mediump and lowp compute at 32 bits, as WebGL2 on desktop GPUs; driver: "
                 "as the GL driver does (llvmpipe: mediump is fp16, as on mobile GPUs)")
      ->capture_default_str();
  app.add_flag("--driver-semantics", flags.driver_semantics,
               "Hand the driver the shader as written: no WebGL2 zero-initialisation, index "
               "clamping or implicit returns (what GLSL leaves undefined, the driver decides)");
}

namespace {
std::mutex& before_exit_mutex() {
  static std::mutex m;
  return m;
}
std::function<void()>& before_exit() {
  static std::function<void()> f;
  return f;
}
}  // namespace

void set_before_timeout_exit(std::function<void()> f) {
  std::lock_guard<std::mutex> lock(before_exit_mutex());
  before_exit() = std::move(f);
}

void install_timeout_exit() {
  set_timeout_handler([](const TimeoutEvent& e) {
    std::fprintf(stderr, "error: %s (--timeout); stopped\n", e.message.c_str());
    std::fflush(stderr);
    {
      std::lock_guard<std::mutex> lock(before_exit_mutex());
      if (before_exit()) before_exit()();
    }
    std::fflush(nullptr);
    remove_pending_temp_files();
    _exit(static_cast<int>(ExitCode::kTimeout));
  });
}

namespace {
void remove_temps_and_reraise(int sig) {
  remove_pending_temp_files();
  signal(sig, SIG_DFL);  // then die of the signal, as without the handler
  raise(sig);
}
}  // namespace

void install_signal_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
    struct sigaction sa {};
    sa.sa_handler = remove_temps_and_reraise;
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, nullptr);
  }
}

CLI::Validator real_in(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) {
        auto v = parse_real(text, min, max);
        return v ? std::string() : v.error().message;
      },
      "NUMBER " + describe_range(min, max));
}

CLI::Validator integer_in(int64_t min, int64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) {
        auto v = parse_integer(text, min, max);
        return v ? std::string() : v.error().message;
      },
      "INTEGER " + describe_range(min, max));
}

CLI::Validator not_empty(const std::string& expected) {
  return CLI::Validator(
      [expected](std::string& text) {
        return text.empty() ? "empty value (expected " + expected + ")" : std::string();
      },
      "");
}

Error flag_error(Error error, const std::string& flag) {
  error.message = flag + " " + error.message;
  return error;
}

Result<RenderSpec> resolve_spec(const std::string& shader, const SceneFlags& flags) {
  RenderSpec spec;
  spec.shader = shader;
  auto scene = resolve_scene_options(flags);
  if (!scene) return std::move(scene).error();
  spec.scene = std::move(scene).value();
  auto backend = from_flag(parse_backend(flags.backend), "--backend");
  if (!backend) return std::move(backend).error();
  spec.context.backend = *backend;
  auto size = from_flag(parse_size(flags.size), "--size");
  if (!size) return std::move(size).error();
  spec.target.width = size->first;
  spec.target.height = size->second;
  return spec;
}

void add_opt_flag(CLI::App& cmd, std::string& value, const char* what_auto_does) {
  cmd.add_option("--opt", value,
                 std::string("How the driver compiles: auto (") + what_auto_does +
                     "), full, fast (GALLIVM_PERF=nopt), nounroll (docs/compile-time.md)")
      ->capture_default_str();
}

Result<CompileDecision> plan_opt(const std::string& value, const Workload& workload,
                                 const FullCompileProbe& probe, bool quiet) {
  auto request = from_flag(parse_opt_request(value), "--opt");
  if (!request) return std::move(request).error();
  CompileDecision d = plan_compile(*request, workload, probe);
  // What a user may not expect: a rewrite, nopt asked for, or a long run that fell back to it.
  const bool fast =
      d.mode.llvm == LlvmOpt::kFast && (*request != OptRequest::kAuto || d.probe_full);
  if (!quiet && (d.mode.no_unroll || fast)) {
    std::fprintf(stderr, "compile mode %s: %s\n", to_string(d.mode).c_str(),
                 with_flag_names(d.reason).c_str());
  }
  return d;
}

Result<OpenedSpec> open_spec(const RenderSpec& spec, const std::string& opt,
                             const Workload& workload, bool quiet) {
  auto scene = load_spec_scene(spec);
  if (!scene) return std::move(scene).error();
  auto decision = plan_opt(
      opt, workload, [&](double budget) { return probe_full_compile(spec, budget); }, quiet);
  if (!decision) return std::move(decision).error();
  scene->no_unroll = scene->no_unroll || decision->mode.no_unroll;
  auto session = Session::open(spec.context);
  if (!session) return std::move(session).error();
  return OpenedSpec{std::move(scene).value(), std::move(session).value()};
}

Result<SceneOptions> resolve_scene_options(const SceneFlags& flags) {
  SceneOptions options;
  auto precision = from_flag(parse_precision_mode(flags.precision), "--precision");
  if (!precision) return std::move(precision).error();
  options.webgl.precision = *precision;
  if (flags.driver_semantics) {
    options.webgl.zero_init = options.webgl.clamp_indices = options.webgl.implicit_return = false;
  }
  for (const std::string& d : flags.defines) {
    auto def = parse_define(d);
    if (!def) return std::move(def).error();
    options.defines.push_back(*def);
  }
  std::string cwd = std::filesystem::current_path().string();
  for (int i = 0; i < kChannelCount; ++i) {
    if (flags.channels[i].empty()) continue;
    std::string origin = "--channel" + std::to_string(i);
    auto spec = parse_channel_flag(flags.channels[i], cwd, origin);
    if (!spec) return std::move(spec).error();
    options.channel_overrides[i] = *spec;
  }
  options.media_dirs = flags.media_dirs;
  auto missing = from_flag(parse_missing_media(flags.missing_media), "--missing-media");
  if (!missing) return std::move(missing).error();
  options.missing_media = *missing;
  const auto absolute = [&](const std::string& p) {
    return p.empty() ? p : (std::filesystem::path(cwd) / p).lexically_normal().string();
  };
  options.webcam = absolute(flags.webcam);
  options.mic = absolute(flags.mic);
  for (const std::string& m : flags.media_map) {
    const size_t eq = m.rfind('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == m.size()) {
      return make_error(ErrorKind::kUsage, "--media-map " + m + ": expected URL=FILE");
    }
    options.media_map[m.substr(0, eq)] = absolute(m.substr(eq + 1));
  }
  return options;
}

namespace {
// The one table from the core's field names to this command line's flags. The core names a
// request's field as `Type.field` (several fields set by one flag as `Type.a/b`), never a flag.
constexpr std::pair<std::string_view, std::string_view> kFieldFlags[] = {
    {"SceneOptions.media_dirs", "--media-dir"},
    {"SceneOptions.missing_media", "--missing-media"},
    {"SceneOptions.defines", "-D"},
    {"WebglOptions.precision", "--precision"},
    {"WebglOptions.zero_init/clamp_indices/implicit_return", "--driver-semantics"},
    {"ContextOptions.backend", "--backend"},
    {"TargetOptions.width/height", "--size"},
    {"TargetOptions.float_target", "--float"},
    {"RenderSpec.frames", "--frames"},
    {"RenderSpec.frame", "--frame"},
    {"RenderSpec.time", "--time"},
    {"RenderJob.output", "-o"},
    {"RenderJob.pass", "--pass"},
    {"RenderJob.pointcloud_pass", "--pointcloud-pass"},
    {"RenderJob.pointcloud", "--pointcloud"},
    {"OptRequest", "--opt"},
    {"render_sound", "render --sound FILE.wav"},
    {"CiShard.index/count", "--shard"},
    {"CiShard.count", "--shard-count"},
    {"BenchOptions.sweeps", "--sweep"},
    {"BenchOptions.metric", "--metric"},
    {"BenchOptions.reference_image", "--reference-image"},
    {"BenchOptions.reference_shader", "--reference-shader"},
    {"BenchOptions.sizes", "--size"},
    {"BenchOptions.supersample", "--supersample"},
    {"BenchOptions.reference_supersample", "--reference-supersample"},
    {"BenchOptions.min_repeats", "--min-repeats"},
    {"BenchOptions.max_repeats", "--max-repeats"},
    {"BenchOptions.warmup_frames", "--warmup"},
    {"BenchOptions.budget_s", "--budget"},
    {"StressOptions.max_simulated_frames", "--max-simulated-frames"},
    {"StressThresholds.max_pixels", "--max-pixels"},
    {"SuiteOptions.update", "--update"},
    {"SuiteOptions.add_baseline", "--add-baseline"},
    {"SuiteOptions.require_renderer", "--require-renderer"},
};

bool field_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
}  // namespace

std::string with_flag_names(std::string message) {
  for (const auto& [field, flag] : kFieldFlags) {
    for (size_t at = message.find(field); at != std::string::npos; at = message.find(field, at)) {
      const size_t end = at + field.size();
      const bool word_start = at == 0 || !(field_char(message[at - 1]) || message[at - 1] == '-' ||
                                           message[at - 1] == '.');
      const bool word_end = end >= message.size() || !field_char(message[end]);
      if (word_start && word_end) {
        message.replace(at, field.size(), flag);
        at += flag.size();
      } else {
        at = end;
      }
    }
  }
  return message;
}

Diagnostic with_flag_names(Diagnostic d) {
  d.file = with_flag_names(std::move(d.file));
  d.message = with_flag_names(std::move(d.message));
  return d;
}

Error with_flag_names(Error e) {
  e.message = with_flag_names(std::move(e.message));
  for (Diagnostic& d : e.diagnostics) d = with_flag_names(std::move(d));
  return e;
}

nlohmann::json to_json(const Diagnostic& d) { return diagnostic_json(with_flag_names(d)); }

nlohmann::json to_json(const std::vector<Diagnostic>& ds) {
  std::vector<Diagnostic> named;
  named.reserve(ds.size());
  for (const Diagnostic& d : ds) named.push_back(with_flag_names(d));
  return diagnostics_json(named);
}

nlohmann::json to_json(const ShaderUsage& u) {
  nlohmann::json channels = nlohmann::json::array();
  for (bool c : u.channels) channels.push_back(c);
  return {{"uniforms", u.uniforms},     {"channels", channels},    {"time", u.time},
          {"time_delta", u.time_delta}, {"frame", u.frame},        {"frame_rate", u.frame_rate},
          {"mouse", u.mouse},           {"date", u.date},          {"channel_time", u.channel_time},
          {"media", u.media},           {"animated", u.animated()}};
}

nlohmann::json to_json(const DeviceInfo& d) {
  return {{"backend", d.backend},           {"vendor", d.vendor},
          {"renderer", d.renderer},         {"version", d.version},
          {"glsl_version", d.glsl_version}, {"max_size", {d.max_width, d.max_height}}};
}

void print_warnings(const std::vector<Diagnostic>& warnings) {
  for (const Diagnostic& d : warnings) {
    std::cerr << terminal_safe(with_flag_names(d).format()) << "\n";
  }
}

int report_error(const Error& original, bool json) {
  const Error error = with_flag_names(original);
  int code = static_cast<int>(exit_code_for(error.kind));
  if (json) {
    nlohmann::json j = {{"ok", false},
                        {"exit_code", code},
                        {"kind", to_string(error.kind)},
                        {"error", error.message},
                        {"diagnostics", to_json(error.diagnostics)}};
    std::cout << j.dump(2) << "\n";
  }
  // Diagnostics first, in the compiler's `file:line:col: error:` form, then the summary.
  for (const Diagnostic& d : error.diagnostics) std::cerr << terminal_safe(d.format()) << "\n";
  if (!error.message.empty()) std::cerr << "toyrun: " << terminal_safe(error.message) << "\n";
  return code;
}

}  // namespace toyrun::cli
