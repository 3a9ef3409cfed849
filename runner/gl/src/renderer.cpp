#include "toyrun/renderer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "renderer_impl.hpp"
#include "toyrun/builtin_assets.hpp"

namespace toyrun {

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
  max_texture_size = tex;
  gl.GetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &max_cube_map_size);
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_3d_texture_size);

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

void Renderer::Impl::set_uniforms(const Pass& pass, const FrameInput& in, int width, int height) {
  const Locations& l = pass.program->loc;
  std::array<float, 3> res = {static_cast<float>(width), static_cast<float>(height), 1.0f};
  if (l.resolution >= 0) gl.Uniform3fv(l.resolution, 1, res.data());
  if (l.time >= 0) gl.Uniform1f(l.time, in.timing.time);
  if (l.channel_time >= 0) {
    std::array<float, kChannelCount> times = in.channel_time;
    for (int i = 0; i < kChannelCount; ++i) {
      if (pass.inputs[i] && pass.inputs[i]->media) {
        times[i] = media_channel_time(*pass.inputs[i]->media, in.timing.time);
      }
    }
    gl.Uniform1fv(l.channel_time, 4, times.data());
  }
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
      if (int b = pass.buffer_inputs[i]; b >= 0 || b == kNoPassBuffer) {
        bool cube = b >= 0 && passes[b].targets->cube;
        r[i * 3] = static_cast<float>(cube ? kCubePassSize : target.width);
        r[i * 3 + 1] = static_cast<float>(cube ? kCubePassSize : target.height);
        r[i * 3 + 2] = 1.0f;
      }
    }
    gl.Uniform3fv(l.channel_resolution, kChannelCount, r);
  }
  if (l.frame >= 0) gl.Uniform1i(l.frame, in.timing.frame);
  if (l.time_delta >= 0) gl.Uniform1f(l.time_delta, in.timing.time_delta);
  if (l.frame_rate >= 0) gl.Uniform1f(l.frame_rate, in.timing.frame_rate);
  if (l.frag_offset >= 0) gl.Uniform2fv(l.frag_offset, 1, in.frag_offset.data());
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) { impl_->owner = this; }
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

const ShaderUsage& Renderer::usage() const { return impl_->usage; }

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

namespace {

// The Image pass's usage, with what any pass reads that changes between frames, and whether a
// pass reads itself or a later pass (feedback).
// Which passes can be drawn once (their output is the same every frame): a buffer or Cube A
// whose program reads no per-frame uniform (time, delta, frame, frame rate, mouse, date,
// channel time), no keyboard, and no buffer other than an earlier drawn-once one (itself or a
// later pass is last frame's output). Textures from files and the zero buffer never change; a
// new size or reset_buffers reallocates the targets, and the pass is drawn again.
void schedule_passes(std::vector<Pass>& passes, const Scene& scene) {
  for (size_t p = 0; p < passes.size(); ++p) {
    Pass& pass = passes[p];
    pass.once = false;
    const ShaderUsage& u = pass.program->usage;
    if (pass.kind == PassKind::kImage) {
      pass.why = "the Image pass is drawn for every frame written";
      continue;
    }
    std::vector<std::string> reads;
    if (u.time || u.time_delta) reads.push_back("iTime");
    if (u.frame || u.frame_rate) reads.push_back("iFrame");
    if (u.mouse) reads.push_back("iMouse");
    if (u.date) reads.push_back("iDate");
    if (u.channel_time) reads.push_back("iChannelTime");
    for (int i = 0; i < kChannelCount; ++i) {
      if (!u.channels[i]) continue;
      const std::string ch = "iChannel" + std::to_string(i);
      const int b = pass.buffer_inputs[i];
      if (scene.passes[p].channels[i].type == ChannelType::kKeyboard) {
        reads.push_back(ch + " (the keyboard)");
      } else if (pass.inputs[i] && pass.inputs[i]->media) {
        reads.push_back(ch + " (a " + to_string(scene.passes[p].channels[i].type) + ")");
      } else if (b >= static_cast<int>(p)) {
        reads.push_back(ch + " (" + passes[b].name + ", last frame's)");
      } else if (b >= 0 && !passes[b].once) {
        reads.push_back(ch + " (" + passes[b].name + ", drawn every frame)");
      }
    }
    if (reads.empty()) {
      pass.once = true;
      pass.why = "reads nothing that changes between frames";
      continue;
    }
    pass.why = "reads ";
    for (size_t k = 0; k < reads.size(); ++k) pass.why += (k ? ", " : "") + reads[k];
  }
}

// Whether a pass other than `self` has a channel naming the same buffer as `spec` and reads it.
bool buffer_read_by_other_pass(const Scene& scene, const std::vector<Pass>& passes, size_t self,
                               const ChannelSpec& spec) {
  for (size_t q = 0; q < passes.size(); ++q) {
    if (q == self) continue;
    for (int i = 0; i < kChannelCount; ++i) {
      const ChannelSpec& other = scene.passes[q].channels[i];
      if (other.type == ChannelType::kBuffer && other.source == spec.source &&
          passes[q].program->usage.channels[i]) {
        return true;
      }
    }
  }
  return false;
}

ShaderUsage scene_usage(const std::vector<Pass>& passes) {
  ShaderUsage usage = passes.back().program->usage;
  for (size_t p = 0; p < passes.size(); ++p) {
    const ShaderUsage& u = passes[p].program->usage;
    usage.time |= u.time;
    usage.time_delta |= u.time_delta;
    usage.frame |= u.frame;
    usage.frame_rate |= u.frame_rate;
    usage.mouse |= u.mouse;
    usage.date |= u.date;
    usage.channel_time |= u.channel_time;
    usage.stateful |= passes[p].kind != PassKind::kImage && !passes[p].once;
    for (int i = 0; i < kChannelCount; ++i) {
      if (passes[p].inputs[i] && passes[p].inputs[i]->media && u.channels[i]) usage.media = true;
    }
    for (int i = 0; i < kChannelCount; ++i) {
      const int read = passes[p].buffer_inputs[i];
      if (read >= static_cast<int>(p) && u.channels[i]) usage.feedback = true;
    }
    // Where a buffer drawn every frame discards, its target keeps frame N-2's texture.
    if (passes[p].kind != PassKind::kImage && !passes[p].once && u.discards) usage.feedback = true;
  }
  return usage;
}

}  // namespace

void Renderer::Impl::bind_buffer_input(Pass& pass, int channel, int buffer, const Sampler& s) {
  pass.buffer_inputs[channel] = buffer;
  pass.buffer_filters[channel] = s.filter;
  pass.samplers[channel] = make_sampler(gl);
  GLuint id = pass.samplers[channel].get();
  GLint wrap = s.wrap == Wrap::kRepeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  gl.SamplerParameteri(id, GL_TEXTURE_MIN_FILTER,
                       s.filter == Filter::kNearest  ? GL_NEAREST
                       : s.filter == Filter::kLinear ? GL_LINEAR
                                                     : GL_LINEAR_MIPMAP_LINEAR);
  gl.SamplerParameteri(id, GL_TEXTURE_MAG_FILTER,
                       s.filter == Filter::kNearest ? GL_NEAREST : GL_LINEAR);
  gl.SamplerParameteri(id, GL_TEXTURE_WRAP_S, wrap);
  gl.SamplerParameteri(id, GL_TEXTURE_WRAP_T, wrap);
  gl.SamplerParameteri(id, GL_TEXTURE_WRAP_R, wrap);
}

// Every pass's program, under one time limit: the compile can blow up in glslang or in the
// driver's GLSL compiler (before llvmpipe's code generation, which the first draw's watchdog
// times). Warnings and WebGL notes go into `report`.
Result<std::vector<Pass>> Renderer::Impl::compile_passes(const Scene& scene, double timeout_s,
                                                         CompileReport& report) {
  std::vector<Pass> passes;
  char timeout_msg[512] = "";
  if (timeout_s > 0) {
    const PassDesc& image = scene.passes.back();
    if (!watchdog) watchdog.emplace();
    std::snprintf(timeout_msg, sizeof timeout_msg,
                  "%s: the shader did not compile within %.3g s (stage: compile and link)",
                  image.source.files.empty() ? image.name.c_str() : image.source.files[0].c_str(),
                  timeout_s);
    watchdog->arm(timeout_s, timeout_msg);
  }
  struct DisarmOnExit {
    std::optional<Watchdog>& watchdog;
    bool armed;
    ~DisarmOnExit() {
      if (armed) watchdog->disarm();
    }
  } guard{watchdog, timeout_s > 0};
  for (const PassDesc& desc : scene.passes) {
    auto program = compile(desc, scene);
    if (!program) return std::move(program).error();
    Pass pass;
    pass.kind = desc.kind;
    pass.name = desc.name;
    pass.program = *program;
    for (const Diagnostic& w : pass.program->warnings) report.warnings.push_back(w);
    for (const Diagnostic& n : pass.program->webgl_notes) report.webgl_notes.push_back(n);
    passes.push_back(std::move(pass));
  }
  if (guard.armed) {
    guard.armed = false;
    if (watchdog->disarm()) return make_error(ErrorKind::kTimeout, timeout_msg);
  }
  return passes;
}

// Each pass's channels: buffers bound, media decoded and uploaded. A channel the program never
// reads is not decoded or uploaded (a warning says so), except a buffer channel that another
// pass reads: in a .glsl scene its directive may be there only to give the buffers their order
// (ssao.glsl). A video or audio channel gives its iChannelTime even where nothing samples it.
Status Renderer::Impl::bind_channels(const Scene& scene, std::vector<Pass>& passes,
                                     CompileReport& report) {
  for (size_t p = 0; p < passes.size(); ++p) {
    const PassDesc& desc = scene.passes[p];
    const ShaderUsage& usage = passes[p].program->usage;
    for (int i = 0; i < kChannelCount; ++i) {
      const ChannelSpec& spec = desc.channels[i];
      if (spec.empty()) continue;
      const bool reads_time = usage.channel_time && is_time_based(spec.type);
      if (!usage.channels[i] && !usage.channel_resolution && !reads_time) {
        if (spec.type == ChannelType::kBuffer &&
            buffer_read_by_other_pass(scene, passes, p, spec)) {
          continue;
        }
        report.warnings.push_back({Severity::kWarning, spec.origin, 0, 0,
                                   "iChannel" + std::to_string(i) +
                                       " is configured but the shader never reads it; not loaded",
                                   "toyrun"});
        continue;
      }
      if (spec.type == ChannelType::kBuffer) {
        int b = scene.pass_index(spec.source);
        if (b < 0 && is_buffer_name(spec.source)) b = kNoPassBuffer;  // reads zeros
        if (b == -1 || (b >= 0 && scene.passes[b].kind == PassKind::kImage)) {
          return make_error(ErrorKind::kInput,
                            spec.origin + ": '" + spec.source + "' is not a buffer pass");
        }
        bind_buffer_input(passes[p], i, b, spec.sampler());
        continue;
      }
      auto tex = texture_for(spec);
      if (!tex) return std::move(tex).error();
      passes[p].inputs[i] = *tex;
    }
  }
  return {};
}

Result<CompileReport> Renderer::load(const Scene& scene, double timeout_s) {
  Impl& m = *impl_;
  if (scene.passes.empty()) return make_error(ErrorKind::kInput, "the scene has no pass");
  CompileReport report;
  auto t0 = Clock::now();
  auto compiled = m.compile_passes(scene, timeout_s, report);
  if (!compiled) return std::move(compiled).error();
  std::vector<Pass> passes = std::move(compiled).value();
  report.compile_ms = ms_since(t0);
  report.reflection_ok = passes.back().program->front_ok;
  report.reflection = passes.back().program->front_uniforms;
  auto t1 = Clock::now();
  if (Status s = m.bind_channels(scene, passes, report); !s) return std::move(s).error();
  report.upload_ms = ms_since(t1);
  schedule_passes(passes, scene);
  report.usage = scene_usage(passes);
  for (Pass& pass : passes) {
    if (pass.kind == PassKind::kImage) continue;
    pass.targets.emplace();
    pass.targets->cube = pass.kind == PassKind::kCubeMap;
  }
  m.passes = std::move(passes);
  m.usage = report.usage;
  if (m.have_target) {
    if (Status s = m.check_memory(m.target); !s) return std::move(s).error();
    if (Status s = m.allocate_buffers(); !s) return std::move(s).error();
    // A new scene starts from a cleared picture, as in a fresh process: where its Image pass
    // discards, the scene loaded before it must not show through (a batch's next shader).
    m.clear_image_target();
  }
  const PassDesc& image = scene.passes.back();
  m.label = image.source.files.empty() ? image.name : image.source.files[0];
  m.drawn_since_load = false;
  return report;
}

void Renderer::Impl::bind_inputs(Pass& pass) {
  for (int i = 0; i < kChannelCount; ++i) {
    gl.ActiveTexture(GL_TEXTURE0 + i);
    if (pass.buffer_inputs[i] == kNoPassBuffer) {
      gl.BindTexture(GL_TEXTURE_2D, zero_buffer.get());
      gl.BindSampler(i, pass.samplers[i].get());
    } else if (int b = pass.buffer_inputs[i]; b >= 0) {
      // A buffer that already ran this frame shows this frame; itself or a later one, the last.
      BufferTargets& t = *passes[b].targets;
      GLuint tex = t.textures[t.current].get();
      gl.BindTexture(t.target(), tex);
      if (pass.buffer_filters[i] == Filter::kMipmap && t.mipmaps_stale) {
        gl.GenerateMipmap(t.target());  // only when some reader samples it with mipmaps
        t.mipmaps_stale = false;
      }
      gl.BindSampler(i, pass.samplers[i].get());
    } else if (pass.inputs[i]) {
      gl.BindSampler(i, 0);
      gl.BindTexture(pass.inputs[i]->target, pass.inputs[i]->handle.get());
    } else {
      gl.BindSampler(i, 0);
      gl.BindTexture(GL_TEXTURE_2D, 0);
      gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
      gl.BindTexture(GL_TEXTURE_3D, 0);
    }
  }
}

// Cube A: each face is drawn with the rays through its texels (the direction of texel (s, t) of
// face f is cube_face_direction(f, 2s - 1, 2t - 1): GL's cube-map rules, so that sampling the
// result in a direction finds the texel drawn for it).
void Renderer::Impl::draw_cube_faces(Pass& pass, const FrameInput& in) {
  BufferTargets& t = *pass.targets;
  set_uniforms(pass, in, kCubePassSize, kCubePassSize);
  gl.Viewport(0, 0, kCubePassSize, kCubePassSize);
  for (int face = 0; face < 6; ++face) {
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                            GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, t.textures[1 - t.current].get(),
                            0);
    std::array<float, 3> forward = cube_face_direction(face, 0, 0);
    std::array<float, 3> s_axis = cube_face_direction(face, 1, 0);
    std::array<float, 3> t_axis = cube_face_direction(face, 0, 1);
    float axes[9];
    for (int c = 0; c < 3; ++c) {
      axes[c] = forward[c];
      axes[3 + c] = s_axis[c] - forward[c];
      axes[6 + c] = t_axis[c] - forward[c];
    }
    if (pass.program->loc.cube_face >= 0) gl.Uniform3fv(pass.program->loc.cube_face, 3, axes);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }
  gl.Viewport(0, 0, target.width, target.height);
}

std::vector<PassSchedule> Renderer::pass_schedule() const {
  std::vector<PassSchedule> out;
  for (const Pass& pass : impl_->passes)
    out.push_back({pass.name, pass.once, pass.why, pass.draws, {}});
  return out;
}

void Renderer::set_redraw_every_frame(bool on) { impl_->redraw_every_frame = on; }

Status Renderer::draw(const FrameInput& input, double timeout_s) {
  return impl_->draw(input, timeout_s, true);
}

Status Renderer::simulate(const FrameInput& input, double timeout_s) {
  return impl_->draw(input, timeout_s, false);
}

Status Renderer::Impl::draw(const FrameInput& input, double timeout_s, bool image_pass) {
  Impl& m = *this;
  if (m.passes.empty()) return make_error(ErrorKind::kRender, "draw() before a successful load()");
  if (!m.have_target) {
    if (Status s = owner->set_target(m.target); !s) return s;
  }
  // Armed before the first draw call: llvmpipe compiles the shader's code inside it, and that
  // compile can take minutes on shaders LLVM's optimiser blows up on.
  const bool first = !m.drawn_since_load;
  char timeout_msg[512] = "";  // the handler's message, and the error of a frame that ends late
  if (timeout_s > 0) {
    if (!m.watchdog) m.watchdog.emplace();
    std::snprintf(timeout_msg, sizeof timeout_msg,
                  "%s: the shader did not finish a frame within %.3g s%s", m.label.c_str(),
                  timeout_s, first ? " (stage: compile and first draw)" : "");
    m.watchdog->arm(timeout_s, timeout_msg);
  }
  if (Status s = m.update_media(input); !s) {
    if (m.watchdog) m.watchdog->disarm();
    return s;
  }
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  m.gl.Viewport(0, 0, m.target.width, m.target.height);
  m.gl.BindVertexArray(m.vao.get());
  for (Pass& pass : m.passes) {
    if (!image_pass && pass.kind == PassKind::kImage) continue;
    if (pass.once && !m.redraw_every_frame && pass.targets->drawn &&
        pass.targets->drawn_offset == input.frag_offset) {
      continue;  // its output is what it would draw again
    }
    ++pass.draws;
    if (pass.targets) {
      BufferTargets& t = *pass.targets;
      t.drawn = true;
      t.drawn_offset = input.frag_offset;
      m.gl.BindFramebuffer(GL_FRAMEBUFFER, t.framebuffers[1 - t.current].get());
    } else {
      m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
    }
    m.gl.UseProgram(pass.program->handle.get());
    m.bind_inputs(pass);
    if (pass.kind == PassKind::kCubeMap) {
      m.draw_cube_faces(pass, input);
    } else {
      m.set_uniforms(pass, input, m.target.width, m.target.height);
      m.gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    if (pass.targets) {  // this frame's output becomes what later passes (and next frame) read
      pass.targets->current = 1 - pass.targets->current;
      pass.targets->mipmaps_stale = true;
    }
  }
  m.gl.Finish();
  m.drawn_since_load = true;
  if (m.watchdog && m.watchdog->disarm()) return make_error(ErrorKind::kTimeout, timeout_msg);
  if (GLenum e = m.gl.GetError(); e != GL_NO_ERROR) {
    char msg[64];
    std::snprintf(msg, sizeof msg, "GL error 0x%x while drawing", e);
    return make_error(ErrorKind::kRender, msg);
  }
  return {};
}

}  // namespace toyrun
