#include <algorithm>
#include <cstring>
#include <future>

#include "renderer_impl.hpp"
#include "toyrun/diagnostics.hpp"
#include "toyrun/validate.hpp"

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

}  // namespace

Result<std::shared_ptr<Program>> Renderer::Impl::compile(const PassDesc& pass, const Scene& scene) {
  PreludeOptions opt;
  opt.pass = pass.kind;
  opt.channel_types = scene.sampler_types(pass);
  opt.defines = scene.defines;
  const LoadedSource* common = scene.common ? &*scene.common : nullptr;
  WrappedSource wrapped = wrap_source(pass.source, common, opt);
  if (auto it = programs.find(wrapped.text); it != programs.end()) return it->second;

  std::string user_text = (common ? common->code : std::string()) + pass.source.code;
  // glslang runs on another thread while the driver compiles.
  auto validation =
      std::async(std::launch::async, [text = wrapped.text] { return validate_fragment(text); });

  GlHandle fs = make_shader(gl, GL_FRAGMENT_SHADER);
  const char* src = wrapped.text.c_str();
  gl.ShaderSource(fs.get(), 1, &src, nullptr);
  gl.CompileShader(fs.get());
  GLint compiled = 0, linked = 0, len = 0;
  gl.GetShaderiv(fs.get(), GL_COMPILE_STATUS, &compiled);
  gl.GetShaderiv(fs.get(), GL_INFO_LOG_LENGTH, &len);
  std::string log(std::max(len, 1), '\0');
  gl.GetShaderInfoLog(fs.get(), len, nullptr, log.data());
  log.resize(std::strlen(log.c_str()));

  auto program = std::make_shared<Program>();
  if (compiled) {
    program->handle = make_program(gl);
    GLuint p = program->handle.get();
    gl.AttachShader(p, vertex_shader.get());
    gl.AttachShader(p, fs.get());
    gl.LinkProgram(p);
    gl.GetProgramiv(p, GL_LINK_STATUS, &linked);
    gl.GetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    if (len > 1) {
      std::string link_log(len, '\0');
      gl.GetProgramInfoLog(p, len, nullptr, link_log.data());
      log += "\n" + std::string(link_log.c_str());
    }
  }
  ValidationResult vr = validation.get();
  std::vector<Diagnostic> driver =
      map_diagnostics(parse_mesa_log(log), wrapped.line_map, user_text, "driver");
  std::vector<Diagnostic> front = map_diagnostics(vr.raw, wrapped.line_map, user_text, "glslang");
  const std::string& main_file = pass.source.files.empty() ? pass.name : pass.source.files[0];
  for (Diagnostic& d : driver) {
    if (d.file.empty()) d.file = main_file;
  }
  for (Diagnostic& d : front) {
    if (d.file.empty()) d.file = main_file;
  }

  if (!compiled || !linked) {
    Error e = make_error(ErrorKind::kCompile, main_file + ": " + (compiled ? "link" : "compile") +
                                                  " failed (" + device.renderer + ")");
    e.diagnostics = merge_diagnostics(std::move(front), std::move(driver));
    if (e.diagnostics.empty()) {
      e.diagnostics.push_back({Severity::kError, main_file, 0, 0,
                               "the driver rejected the shader without a message", "driver"});
    }
    return e;
  }
  // The driver accepted it: glslang's objections are only warnings (real shaders that WebGL2
  // runs trip glslang now and then).
  for (Diagnostic& d : front) {
    if (d.severity == Severity::kError) {
      d.severity = Severity::kWarning;
      d.message = "glslang: " + d.message + " (the GL driver accepts this)";
    }
    program->warnings.push_back(std::move(d));
  }
  for (Diagnostic& d : driver) program->warnings.push_back(std::move(d));

  GLuint p = program->handle.get();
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
  program->usage = usage_from_uniforms(std::move(names));
  Locations& l = program->loc;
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
  programs.emplace(wrapped.text, program);
  return program;
}

}  // namespace toyrun
