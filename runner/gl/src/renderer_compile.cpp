#include <algorithm>
#include <cstdio>
#include <cstring>
#include <future>
#include <optional>

#include "renderer_impl.hpp"
#include "toyrun/compile_pipeline.hpp"
#include "toyrun/diagnostics.hpp"
#include "toyrun/glsl_scan.hpp"
#include "toyrun/validate.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun {
namespace {

std::string strip_array(std::string name) {
  auto b = name.find('[');
  if (b != std::string::npos) name.resize(b);
  return name;
}

ShaderUsage usage_from_uniforms(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  ShaderUsage u;
  for (const std::string& n : names) {
    u.time |= n == "iTime";
    u.time_delta |= n == "iTimeDelta";
    u.frame |= n == "iFrame";
    u.frame_rate |= n == "iFrameRate";
    u.mouse |= n == "iMouse";
    u.date |= n == "iDate";
    u.channel_time |= n == "iChannelTime";
    u.channel_resolution |= n == "iChannelResolution";
    u.resolution |= n == "iResolution";
    for (int i = 0; i < kChannelCount; ++i) u.channels[i] |= n == "iChannel" + std::to_string(i);
  }
  u.uniforms = std::move(names);
  return u;
}

// What the rewrite did, as notes at the user's places (for --stats and info).
std::vector<Diagnostic> rewrite_notes(const Rewrite& rewrite, const WrappedPass& pass) {
  std::vector<RawDiagnostic> raw;
  for (const RewriteNote& n : rewrite.notes) {
    raw.push_back(
        {Severity::kNote, 0, n.line, n.column, std::string(to_string(n.kind)) + ": " + n.message});
  }
  return user_diagnostics(raw, pass, "webgl");
}

// The driver accepted the shader: glslang's objections are only warnings (real shaders that
// WebGL2 runs trip glslang now and then), then the driver's own.
void append_accepted_warnings(std::vector<Diagnostic> front, std::vector<Diagnostic> driver,
                              std::vector<Diagnostic>& out) {
  for (Diagnostic& d : front) {
    if (d.severity == Severity::kError) {
      d.severity = Severity::kWarning;
      d.message = "glslang: " + d.message + " (the GL driver accepts this)";
    }
    out.push_back(std::move(d));
  }
  for (Diagnostic& d : driver) out.push_back(std::move(d));
}

}  // namespace

void Renderer::Impl::evict_unused_programs() {
  // A viewer reloads forever: keep the programs in use and the most recently used others.
  while (programs.size() >= kMaxCachedPrograms) {
    auto oldest = programs.end();
    for (auto it = programs.begin(); it != programs.end(); ++it) {
      if (it->second.program.use_count() > 1) continue;  // a loaded pass holds it
      if (oldest == programs.end() || it->second.last_use < oldest->second.last_use) oldest = it;
    }
    if (oldest == programs.end()) return;
    programs.erase(oldest);
  }
}

Renderer::Impl::BuiltProgram Renderer::Impl::build_program(const std::string& text) {
  BuiltProgram b;
  GlHandle fs = make_shader(gl, GL_FRAGMENT_SHADER);
  const char* src = text.c_str();
  gl.ShaderSource(fs.get(), 1, &src, nullptr);
  gl.CompileShader(fs.get());
  GLint len = 0;
  gl.GetShaderiv(fs.get(), GL_COMPILE_STATUS, &b.compiled);
  gl.GetShaderiv(fs.get(), GL_INFO_LOG_LENGTH, &len);
  b.log.assign(std::max(len, 1), '\0');
  gl.GetShaderInfoLog(fs.get(), len, nullptr, b.log.data());
  b.log.resize(std::strlen(b.log.c_str()));
  if (!b.compiled) return b;
  b.program = make_program(gl);
  GLuint p = b.program.get();
  gl.AttachShader(p, vertex_shader.get());
  gl.AttachShader(p, fs.get());
  gl.LinkProgram(p);
  gl.GetProgramiv(p, GL_LINK_STATUS, &b.linked);
  gl.GetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
  if (len > 1) {
    std::string link_log(len, '\0');
    gl.GetProgramInfoLog(p, len, nullptr, link_log.data());
    b.log += '\n';  // (two appends, not "\n" + s: GCC 12 warns -Wrestrict on that)
    b.log += link_log.c_str();
  }
  return b;
}

void Renderer::Impl::reflect(Program& program) {
  GLuint p = program.handle.get();
  GLint count = 0;
  gl.GetProgramiv(p, GL_ACTIVE_UNIFORMS, &count);
  std::vector<std::string> names;
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLsizei n = 0;
    GLint size = 0;
    GLenum type = 0;
    gl.GetActiveUniform(p, i, sizeof name, &n, &size, &type, name);
    std::string base = strip_array(std::string(name, n));
    if (base.rfind("toyrun_", 0) != 0) names.push_back(base);
  }
  program.usage = usage_from_uniforms(std::move(names));
  Locations& l = program.loc;
  auto loc = [&](const char* n) { return gl.GetUniformLocation(p, n); };
  l.resolution = loc("iResolution");
  l.time = loc("iTime");
  l.channel_time = loc("iChannelTime");
  l.mouse = loc("iMouse");
  l.date = loc("iDate");
  l.sample_rate = loc("iSampleRate");
  l.channel_resolution = loc("iChannelResolution");
  l.frame = loc("iFrame");
  l.time_delta = loc("iTimeDelta");
  l.frame_rate = loc("iFrameRate");
  l.frag_offset = loc("toyrun_FragOffset");
  l.cube_face = loc("toyrun_CubeFace");
  gl.UseProgram(p);
  for (int i = 0; i < kChannelCount; ++i) {
    l.channel[i] = loc(("iChannel" + std::to_string(i)).c_str());
    if (l.channel[i] >= 0) gl.Uniform1i(l.channel[i], i);
  }
}

namespace {

// A program's cache key: the wrapped text and every option that changes what the driver gets.
std::string program_key(const WrappedSource& wrapped, const Scene& scene) {
  std::string key = wrapped.text;
  key += '\0';
  key += scene.webgl.key();
  if (scene.no_unroll) key += "|nounroll";
  if (scene.perturb != 0) {
    char perturb[40];
    std::snprintf(perturb, sizeof perturb, "|perturb%.17g", scene.perturb);
    key += perturb;
  }
  return key;
}

// What the front end hands over before glslang links and reflects.
struct FrontReady {
  std::vector<Diagnostic> limits;  // WebGL refused the pass: nothing else is filled in
  Rewrite rewrite;
  bool expanded = false;
};

// The driver's result for a pass, after the fallback to the original text.
struct DriverResult {
  std::vector<RawDiagnostic> raw;
  std::optional<RawDiagnostic> rewrite_rejected;
};

// The first error of a log that the original text does not have: about the rewritten text, not
// a place in the user's.
RawDiagnostic rejection(const std::vector<RawDiagnostic>& raw_driver) {
  RawDiagnostic r{Severity::kWarning, 0, 0, 0, "the driver said nothing"};
  for (const RawDiagnostic& d : raw_driver) {
    if (d.severity == Severity::kError) {
      r = d;
      break;
    }
  }
  r.line = 0;
  r.column = 0;
  return r;
}

// The driver on the rewritten text, with Scene::no_unroll's and Scene::perturb's changes, into
// `built` (`build` is Renderer::Impl::build_program). Neither the expansion nor the rewrite may
// turn a good shader into an error: when the driver refuses a changed text, the original
// decides, and when it fails too, its messages (the user's own lines and columns) are what the
// user sees.
template <typename Build, typename Built>
DriverResult build_pass(const Build& build, const std::string& vendor, const WrappedPass& pass,
                        const FrontReady& ready, const Scene& scene, Built& built) {
  const Rewrite& rewrite = ready.rewrite;
  StageText text{rewrite.text, rewrite.user_start()};
  if (scene.no_unroll) text = apply_no_unroll(text);
  built = build(apply_perturbation(text, scene.perturb).text);
  DriverResult out;
  out.raw = parse_driver_log(vendor, built.log);
  bool rewritten_text = rewrite.changed();  // (columns of an expanded text are the expansion's)
  if (!built.ok() && (rewrite.changed() || ready.expanded)) {
    const WrappedSource& wrapped = pass.wrapped;
    Built original =
        build(apply_perturbation({wrapped.text, wrapped.user_start()}, scene.perturb).text);
    if (original.ok()) out.rewrite_rejected = rejection(out.raw);
    built = std::move(original);
    out.raw = parse_driver_log(vendor, built.log);
    rewritten_text = false;
  }
  if (rewritten_text) {
    for (RawDiagnostic& d : out.raw) {
      if (d.line > 0 && d.column > 0) d.column = rewrite.original_column(d.line, d.column);
    }
  }
  return out;
}

}  // namespace

Result<std::shared_ptr<Program>> Renderer::Impl::compile(const PassDesc& pass, const Scene& scene) {
  const WrappedPass wrapped_pass = wrap_pass(scene, pass);
  const std::string key = program_key(wrapped_pass.wrapped, scene);
  if (auto it = programs.find(key); it != programs.end()) {
    it->second.last_use = ++program_clock;
    return it->second.program;
  }
  // One glslang parse on another thread serves the WebGL2 rewrite and validation: the rewrite is
  // handed over as soon as it is ready, and glslang links and reflects while the driver compiles.
  // WebGL's limits come first and the user's macros are expanded before the rewrite, as ANGLE
  // does (compile_pipeline.hpp says why there).
  std::promise<FrontReady> ready_promise;
  std::future<FrontReady> ready_future = ready_promise.get_future();
  auto front_done = std::async(std::launch::async, [&ready_promise, &scene, &pass] {
    return front_end(scene, pass, [&](const PassFrontEnd& f) {
      ready_promise.set_value({f.limits, f.front.rewrite, f.expansion.expanded});
    });
  });
  FrontReady ready = ready_future.get();
  if (!ready.limits.empty()) return webgl_limits_error(wrapped_pass, std::move(ready.limits));

  BuiltProgram built;
  const DriverResult driver_result =
      build_pass([this](const std::string& text) { return build_program(text); }, device.vendor,
                 wrapped_pass, ready, scene, built);
  auto program = std::make_shared<Program>();
  program->handle = std::move(built.program);
  const ValidationResult vr = front_done.get().front.validation;
  program->front_ok = vr.ok;
  if (vr.ok) {
    for (const std::string& u : vr.reflection.uniforms) {
      if (u.rfind("toyrun_", 0) != 0) program->front_uniforms.insert(u);
    }
  }
  std::vector<Diagnostic> driver = user_diagnostics(driver_result.raw, wrapped_pass, "driver");
  std::vector<Diagnostic> front = user_diagnostics(vr.raw, wrapped_pass, "glslang");
  const std::string& main_file = wrapped_pass.main_file;
  if (!built.ok()) {
    Error e =
        make_error(ErrorKind::kCompile, main_file + ": " + (built.compiled ? "link" : "compile") +
                                            " failed (" + device.renderer + ")");
    e.diagnostics = merge_diagnostics(std::move(front), std::move(driver));
    if (e.diagnostics.empty()) {
      e.diagnostics.push_back({Severity::kError, main_file, 0, 0,
                               "the driver rejected the shader without a message", "driver"});
    }
    return e;
  }
  const Rewrite& rewrite = ready.rewrite;
  if (driver_result.rewrite_rejected) {
    program->warnings.push_back(
        {Severity::kWarning, main_file, 0, 0,
         std::string(ready.expanded ? "toyrun's macro expansion and " : "toyrun's ") +
             "WebGL2 rewrite (" + rewrite.summary() + ") made the driver reject the shader (" +
             driver_result.rewrite_rejected->message +
             "); it runs as written, without WebGL2's zero-initialisation, index clamping, "
             "returns and precision",
         "toyrun"});
  } else {
    program->webgl_notes = rewrite_notes(rewrite, wrapped_pass);
  }
  append_accepted_warnings(std::move(front), std::move(driver), program->warnings);

  reflect(*program);
  program->usage.discards = glsl::uses_word(wrapped_pass.wrapped.text, "discard");
  evict_unused_programs();
  programs[key] = {program, ++program_clock};
  return program;
}

}  // namespace toyrun
