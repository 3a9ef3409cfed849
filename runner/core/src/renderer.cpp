#include "toyrun/renderer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <chrono>
#include <future>
#include <map>
#include <optional>

#include "channel_loader.hpp"
#include "gl_api.hpp"
#include "mipmap.hpp"
#include "toyrun/diagnostics.hpp"
#include "toyrun/validate.hpp"
#include "toyrun/watchdog.hpp"

namespace toyrun {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Texture {
  GlHandle handle;
  GLenum target = GL_TEXTURE_2D;
  std::array<float, 3> resolution{};
};

struct Locations {
  GLint resolution = -1, time = -1, channel_time = -1, mouse = -1, date = -1, sample_rate = -1,
        channel_resolution = -1, frame = -1, time_delta = -1, frame_rate = -1, frag_offset = -1;
  std::array<GLint, kChannelCount> channel{-1, -1, -1, -1};
};

// A linked program and what it reads. Shared between loads of the same source (toyrun test
// renders many cases of one shader).
struct Program {
  GlHandle handle;
  Locations loc;
  ShaderUsage usage;
  std::vector<Diagnostic> warnings;
};

struct Pass {
  PassKind kind = PassKind::kImage;
  std::shared_ptr<Program> program;
  std::array<std::shared_ptr<Texture>, kChannelCount> inputs;
};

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

std::string texture_key(const ChannelSpec& spec) {
  Sampler s = spec.sampler();
  return std::string(to_string(spec.type)) + "|" + spec.source + "|" + to_string(s.filter) + "|" +
         to_string(s.wrap) + "|" + (s.vflip ? "flip" : "noflip");
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(GlContext& c) : context(c) {}
  ~Impl() { (void)context.make_current(); }  // handles below are destroyed with it current

  GlContext& context;
  GlApi gl;
  DeviceInfo device;
  std::optional<Watchdog> watchdog;  // started on the first draw with a time limit
  TargetOptions target;
  bool have_target = false;
  // GL objects: declared after `gl`, so destroyed before it.
  GlHandle vao, vertex_shader, fbo, color;
  std::map<std::string, std::shared_ptr<Program>> programs;   // by wrapped source
  std::map<std::string, std::shared_ptr<Texture>> textures;   // by texture_key
  std::shared_ptr<Texture> keyboard;
  std::vector<Pass> passes;
  std::string label;  // the Image pass's file, for messages

  Status init();
  Result<std::shared_ptr<Program>> compile(const PassDesc& pass, const Scene& scene);
  Result<std::shared_ptr<Texture>> texture_for(const ChannelSpec& spec);
  std::shared_ptr<Texture> upload(const ChannelData& data, const Sampler& sampler);
  void set_uniforms(const Pass& pass, const FrameInput& in);
};

Status Renderer::Impl::init() {
  auto api = GlApi::load(context);
  if (!api) return std::move(api).error();
  gl = *api;
  auto str = [&](GLenum e) {
    const GLubyte* s = gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  device.backend = context.backend_name();
  device.vendor = str(GL_VENDOR);
  device.renderer = str(GL_RENDERER);
  device.version = str(GL_VERSION);
  device.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
  GLint tex = 0, rb = 0, vp[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  device.max_width = std::min({tex, rb, vp[0]});
  device.max_height = std::min({tex, rb, vp[1]});

  if (!gl.is_es) gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  gl.Disable(GL_DITHER);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  vao = make_vertex_array(gl);
  gl.BindVertexArray(vao.get());

  vertex_shader = make_shader(gl, GL_VERTEX_SHADER);
  const char* vs = fullscreen_vertex_shader();
  gl.ShaderSource(vertex_shader.get(), 1, &vs, nullptr);
  gl.CompileShader(vertex_shader.get());
  GLint ok = 0;
  gl.GetShaderiv(vertex_shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) return make_error(ErrorKind::kRender, "the driver rejected toyrun's vertex shader");
  return {};
}

Result<std::shared_ptr<Program>> Renderer::Impl::compile(const PassDesc& pass, const Scene& scene) {
  PreludeOptions opt;
  opt.pass = pass.kind;
  for (int i = 0; i < kChannelCount; ++i) opt.channel_types[i] = pass.channels[i].type;
  opt.defines = scene.defines;
  const LoadedSource* common = scene.common ? &*scene.common : nullptr;
  WrappedSource wrapped = wrap_source(pass.source, common, opt);
  if (auto it = programs.find(wrapped.text); it != programs.end()) return it->second;

  std::string user_text = (common ? common->code : std::string()) + pass.source.code;
  // glslang runs on another thread while the driver compiles.
  auto validation = std::async(std::launch::async, [text = wrapped.text] {
    return validate_fragment(text);
  });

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
  std::vector<Diagnostic> front =
      map_diagnostics(vr.raw, wrapped.line_map, user_text, "glslang");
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
  gl.UseProgram(p);
  for (int i = 0; i < kChannelCount; ++i) {
    l.channel[i] = loc(("iChannel" + std::to_string(i)).c_str());
    if (l.channel[i] >= 0) gl.Uniform1i(l.channel[i], i);
  }
  programs.emplace(wrapped.text, program);
  return program;
}

std::shared_ptr<Texture> Renderer::Impl::upload(const ChannelData& data, const Sampler& sampler) {
  auto t = std::make_shared<Texture>();
  t->handle = make_texture(gl);
  bool cube = data.type == ChannelType::kCubeMap;
  t->target = cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
  gl.BindTexture(t->target, t->handle.get());
  for (size_t f = 0; f < data.faces.size(); ++f) {
    Image img = data.faces[f];  // copy: a flip must not change the cached decode
    if (sampler.vflip) img.flip_vertically();
    GLenum face = cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f) : GL_TEXTURE_2D;
    bool is_float = img.format == PixelFormat::kRGBA32F;
    auto upload_level = [&](GLint level, const Image& l) {
      gl.TexImage2D(face, level, is_float ? GL_RGBA16F : GL_RGBA8, l.width, l.height, 0, GL_RGBA,
                    is_float ? GL_FLOAT : GL_UNSIGNED_BYTE, l.bytes.data());
    };
    upload_level(0, img);
    if (sampler.filter == Filter::kMipmap) {
      GLint level = 1;
      for (const Image& l : build_mip_chain(img)) upload_level(level++, l);
    }
  }
  GLint min = sampler.filter == Filter::kNearest  ? GL_NEAREST
              : sampler.filter == Filter::kLinear ? GL_LINEAR
                                                  : GL_LINEAR_MIPMAP_LINEAR;
  GLint mag = sampler.filter == Filter::kNearest ? GL_NEAREST : GL_LINEAR;
  GLint wrap = sampler.wrap == Wrap::kRepeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  gl.TexParameteri(t->target, GL_TEXTURE_MIN_FILTER, min);
  gl.TexParameteri(t->target, GL_TEXTURE_MAG_FILTER, mag);
  gl.TexParameteri(t->target, GL_TEXTURE_WRAP_S, wrap);
  gl.TexParameteri(t->target, GL_TEXTURE_WRAP_T, wrap);
  if (cube) gl.TexParameteri(t->target, GL_TEXTURE_WRAP_R, wrap);
  t->resolution = channel_resolution(data.type, data.faces[0].width, data.faces[0].height);
  return t;
}

Result<std::shared_ptr<Texture>> Renderer::Impl::texture_for(const ChannelSpec& spec) {
  if (spec.type == ChannelType::kKeyboard) {
    if (!keyboard) {
      keyboard = std::make_shared<Texture>();
      keyboard->handle = make_texture(gl);
      gl.BindTexture(GL_TEXTURE_2D, keyboard->handle.get());
      std::vector<uint8_t> zeros(256 * 3, 0);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, 256, 3, 0, GL_RED, GL_UNSIGNED_BYTE, zeros.data());
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      keyboard->resolution = channel_resolution(ChannelType::kKeyboard, 256, 3);
    }
    return keyboard;
  }
  std::string key = texture_key(spec);
  if (auto it = textures.find(key); it != textures.end()) return it->second;
  auto data = load_channel_data(spec);
  if (!data) return std::move(data).error();
  auto t = upload(*data, spec.sampler());
  textures.emplace(key, t);
  return t;
}

void Renderer::Impl::set_uniforms(const Pass& pass, const FrameInput& in) {
  const Locations& l = pass.program->loc;
  std::array<float, 3> res = {static_cast<float>(target.width), static_cast<float>(target.height),
                              1.0f};
  if (l.resolution >= 0) gl.Uniform3fv(l.resolution, 1, res.data());
  if (l.time >= 0) gl.Uniform1f(l.time, in.timing.time);
  if (l.channel_time >= 0) gl.Uniform1fv(l.channel_time, 4, in.channel_time.data());
  if (l.mouse >= 0) {
    const float m[4] = {in.mouse.x, in.mouse.y, in.mouse.z, in.mouse.w};
    gl.Uniform4fv(l.mouse, 1, m);
  }
  if (l.date >= 0) {
    const float d[4] = {in.date.year, in.date.month, in.date.day, in.date.seconds};
    gl.Uniform4fv(l.date, 1, d);
  }
  if (l.sample_rate >= 0) gl.Uniform1f(l.sample_rate, kSampleRate);
  if (l.channel_resolution >= 0) {
    float r[kChannelCount * 3] = {};
    for (int i = 0; i < kChannelCount; ++i) {
      if (pass.inputs[i]) std::copy_n(pass.inputs[i]->resolution.data(), 3, r + i * 3);
    }
    gl.Uniform3fv(l.channel_resolution, kChannelCount, r);
  }
  if (l.frame >= 0) gl.Uniform1i(l.frame, in.timing.frame);
  if (l.time_delta >= 0) gl.Uniform1f(l.time_delta, in.timing.time_delta);
  if (l.frame_rate >= 0) gl.Uniform1f(l.frame_rate, in.timing.frame_rate);
  if (l.frag_offset >= 0) gl.Uniform2fv(l.frag_offset, 1, in.frag_offset.data());
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(GlContext& context) {
  auto impl = std::make_unique<Impl>(context);
  if (Status s = impl->init(); !s) return std::move(s).error();
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

const DeviceInfo& Renderer::device() const { return impl_->device; }
bool Renderer::loaded() const { return !impl_->passes.empty(); }
const TargetOptions& Renderer::target() const { return impl_->target; }
unsigned Renderer::output_framebuffer() const { return impl_->fbo.get(); }

const ShaderUsage& Renderer::usage() const {
  static const ShaderUsage kNone;
  return impl_->passes.empty() ? kNone : impl_->passes.back().program->usage;
}

void Renderer::set_keyboard(const std::array<uint8_t, kKeyboardBytes>& state) {
  Impl& m = *impl_;
  if (!m.keyboard) return;  // no shader reads it
  m.gl.BindTexture(GL_TEXTURE_2D, m.keyboard->handle.get());
  m.gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 256, 3, GL_RED, GL_UNSIGNED_BYTE, state.data());
}

Status Renderer::present(int width, int height) {
  Impl& m = *impl_;
  if (!m.have_target) return make_error(ErrorKind::kRender, "present() before a draw");
  m.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo.get());
  m.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  m.gl.BlitFramebuffer(0, 0, m.target.width, m.target.height, 0, 0, width, height,
                       GL_COLOR_BUFFER_BIT, GL_LINEAR);
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  if (GLenum e = m.gl.GetError(); e != GL_NO_ERROR) {
    char msg[64];
    std::snprintf(msg, sizeof msg, "GL error 0x%x while presenting", e);
    return make_error(ErrorKind::kRender, msg);
  }
  return {};
}

Result<CompileReport> Renderer::load(const Scene& scene) {
  Impl& m = *impl_;
  if (scene.passes.empty()) return make_error(ErrorKind::kInput, "the scene has no pass");
  CompileReport report;
  auto t0 = Clock::now();
  std::vector<Pass> passes;
  for (const PassDesc& desc : scene.passes) {
    auto program = m.compile(desc, scene);
    if (!program) return std::move(program).error();
    Pass pass;
    pass.kind = desc.kind;
    pass.program = *program;
    for (const Diagnostic& w : pass.program->warnings) report.warnings.push_back(w);
    passes.push_back(std::move(pass));
  }
  report.compile_ms = ms_since(t0);
  auto t1 = Clock::now();
  for (size_t p = 0; p < passes.size(); ++p) {
    const PassDesc& desc = scene.passes[p];
    const ShaderUsage& usage = passes[p].program->usage;
    for (int i = 0; i < kChannelCount; ++i) {
      const ChannelSpec& spec = desc.channels[i];
      if (spec.empty()) continue;
      // A channel the program never reads is not decoded or uploaded.
      if (!usage.channels[i] && !usage.channel_resolution) {
        report.warnings.push_back({Severity::kWarning, spec.origin, 0, 0,
                                   "iChannel" + std::to_string(i) +
                                       " is configured but the shader never reads it; not loaded",
                                   "toyrun"});
        continue;
      }
      if (spec.type == ChannelType::kBuffer) {
        return make_error(ErrorKind::kInput, spec.origin + ": buffer inputs are not supported yet");
      }
      auto tex = m.texture_for(spec);
      if (!tex) return std::move(tex).error();
      passes[p].inputs[i] = *tex;
    }
  }
  report.upload_ms = ms_since(t1);
  report.usage = passes.back().program->usage;
  m.passes = std::move(passes);
  const PassDesc& image = scene.passes.back();
  m.label = image.source.files.empty() ? image.name : image.source.files[0];
  return report;
}

Status Renderer::set_target(const TargetOptions& target) {
  Impl& m = *impl_;
  if (target.width < 1 || target.height < 1 || target.width > m.device.max_width ||
      target.height > m.device.max_height) {
    return make_error(ErrorKind::kUsage,
                      "--size " + std::to_string(target.width) + "x" +
                          std::to_string(target.height) + ": must be between 1x1 and " +
                          std::to_string(m.device.max_width) + "x" +
                          std::to_string(m.device.max_height) + " (the driver's maximum)");
  }
  if (m.have_target && target.width == m.target.width && target.height == m.target.height &&
      target.float_target == m.target.float_target) {
    return {};
  }
  m.color = make_texture(m.gl);
  m.gl.BindTexture(GL_TEXTURE_2D, m.color.get());
  m.gl.TexImage2D(GL_TEXTURE_2D, 0, target.float_target ? GL_RGBA32F : GL_RGBA8, target.width,
                  target.height, 0, GL_RGBA, target.float_target ? GL_FLOAT : GL_UNSIGNED_BYTE,
                  nullptr);
  m.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  m.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  if (!m.fbo) m.fbo = make_framebuffer(m.gl);
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  m.gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.color.get(), 0);
  GLenum status = m.gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE || m.gl.GetError() != GL_NO_ERROR) {
    m.have_target = false;
    return make_error(ErrorKind::kRender,
                      std::string("cannot allocate a ") + (target.float_target ? "RGBA32F" : "RGBA8") +
                          " framebuffer of " + std::to_string(target.width) + "x" +
                          std::to_string(target.height) + " (status 0x" +
                          [&] { char b[16]; std::snprintf(b, sizeof b, "%x", status); return std::string(b); }() +
                          ")");
  }
  m.target = target;
  m.have_target = true;
  return {};
}

Status Renderer::draw(const FrameInput& input, double timeout_s) {
  Impl& m = *impl_;
  if (m.passes.empty()) return make_error(ErrorKind::kRender, "draw() before a successful load()");
  if (!m.have_target) {
    if (Status s = set_target(m.target); !s) return s;
  }
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  m.gl.Viewport(0, 0, m.target.width, m.target.height);
  m.gl.BindVertexArray(m.vao.get());
  for (const Pass& pass : m.passes) {
    m.gl.UseProgram(pass.program->handle.get());
    m.set_uniforms(pass, input);
    for (int i = 0; i < kChannelCount; ++i) {
      m.gl.ActiveTexture(GL_TEXTURE0 + i);
      if (pass.inputs[i]) {
        m.gl.BindTexture(pass.inputs[i]->target, pass.inputs[i]->handle.get());
      } else {
        m.gl.BindTexture(GL_TEXTURE_2D, 0);
        m.gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
      }
    }
    m.gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }
  if (timeout_s > 0) {
    if (!m.watchdog) m.watchdog.emplace();
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "error: %s: the shader did not finish a frame within %.3g s (--timeout); stopped",
                  m.label.c_str(), timeout_s);
    m.watchdog->arm(timeout_s, msg);
  }
  m.gl.Finish();
  if (m.watchdog) m.watchdog->disarm();
  if (GLenum e = m.gl.GetError(); e != GL_NO_ERROR) {
    char msg[64];
    std::snprintf(msg, sizeof msg, "GL error 0x%x while drawing", e);
    return make_error(ErrorKind::kRender, msg);
  }
  return {};
}

Result<Image> Renderer::read_pixels(PixelFormat format) {
  Image img;
  if (Status s = read_pixels_into(format, img); !s) return std::move(s).error();
  return img;
}

Status Renderer::read_pixels_into(PixelFormat format, Image& out) {
  Impl& m = *impl_;
  if (!m.have_target) return make_error(ErrorKind::kRender, "read_pixels() before a draw");
  if (format == PixelFormat::kRGBA32F && !m.target.float_target) {
    return make_error(ErrorKind::kRender, "a float read-back needs a float target (--float)");
  }
  const int w = m.target.width, h = m.target.height;
  PixelFormat target_format = m.target.float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
  // GL returns the bottom row first: read into `out` (reusing its storage when it already has
  // this size: on this machine first-touching fresh memory costs ~2.5 ms per MB, far more than
  // the read itself), then flip in place while the rows are warm.
  if (out.width != w || out.height != h || out.format != target_format) {
    out.width = w;
    out.height = h;
    out.format = target_format;
    out.bytes.resize(static_cast<size_t>(w) * h * (target_format == PixelFormat::kRGBA8 ? 4 : 16));
  }
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  m.gl.ReadPixels(0, 0, w, h, GL_RGBA, m.target.float_target ? GL_FLOAT : GL_UNSIGNED_BYTE,
                  out.bytes.data());
  if (GLenum e = m.gl.GetError(); e != GL_NO_ERROR) {
    char msg[64];
    std::snprintf(msg, sizeof msg, "GL error 0x%x in glReadPixels", e);
    return make_error(ErrorKind::kRender, msg);
  }
  out.flip_vertically();
  if (format != target_format) out = out.to_rgba8();  // a float target read as RGBA8
  return {};
}

}  // namespace toyrun
