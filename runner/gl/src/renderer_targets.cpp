// The renderer's targets: the Image pass's framebuffer, the buffer passes' ping-pong textures
// (allocated, cleared, checked against the memory a frame may take) and their read-back.
#include <cstdio>
#include <cstring>

#include "renderer_impl.hpp"
#include "toyrun/frame_memory.hpp"
#include "toyrun/renderer.hpp"

namespace toyrun {

Status Renderer::set_target(const TargetOptions& target) {
  Impl& m = *impl_;
  if (target.width < 1 || target.height < 1 || target.width > m.device.max_width ||
      target.height > m.device.max_height) {
    return make_error(ErrorKind::kUsage,
                      "target size " + std::to_string(target.width) + "x" +
                          std::to_string(target.height) + ": must be between 1x1 and " +
                          std::to_string(m.device.max_width) + "x" +
                          std::to_string(m.device.max_height) + " (the driver's maximum)");
  }
  if (m.have_target && target.width == m.target.width && target.height == m.target.height &&
      target.float_target == m.target.float_target) {
    return {};
  }
  if (Status s = m.check_memory(target); !s) return s;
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
    return make_error(
        ErrorKind::kRender, std::string("cannot allocate a ") +
                                (target.float_target ? "RGBA32F" : "RGBA8") + " framebuffer of " +
                                std::to_string(target.width) + "x" + std::to_string(target.height) +
                                " (status 0x" +
                                [&] {
                                  char b[16];
                                  std::snprintf(b, sizeof b, "%x", status);
                                  return std::string(b);
                                }() +
                                ")");
  }
  m.target = target;
  m.have_target = true;
  m.clear_image_target();  // TexImage2D without data leaves the contents undefined
  return m.allocate_buffers();
}

void Renderer::Impl::clear_image_target() {
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT);
}

// The texture a read of a buffer without a pass sees: zeros of the viewport's size (so
// textureSize and iChannelResolution are the site's), made only when some pass reads one.
void Renderer::Impl::allocate_zero_buffer() {
  zero_buffer = GlHandle();
  bool used = false;
  for (const Pass& pass : passes) {
    for (int b : pass.buffer_inputs) used |= b == kNoPassBuffer;
  }
  if (!used) return;
  zero_buffer = make_texture(gl);
  gl.BindTexture(GL_TEXTURE_2D, zero_buffer.get());
  std::vector<float> zeros(static_cast<size_t>(target.width) * target.height * 4, 0.0f);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, target.width, target.height, 0, GL_RGBA, GL_FLOAT,
                zeros.data());
  gl.GenerateMipmap(GL_TEXTURE_2D);  // complete for a reader's mipmap filter too
}

Status Renderer::Impl::check_memory(const TargetOptions& t) const {
  FrameFootprint f = frame_footprint(t.width, t.height, t.float_target, passes,
                                     [](const Pass& p) { return p.kind; });
  for (const Pass& pass : passes) {
    for (int b : pass.buffer_inputs) f.zero_buffer |= b == kNoPassBuffer;
  }
  // Mesa's software rasterizers keep textures in this process; a GPU driver keeps them on the
  // card, whose memory no portable call tells.
  const std::string& r = device.renderer;
  f.software = r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos ||
               r.find("swrast") != std::string::npos;
  return check_frame_memory(f, available_memory_bytes());
}

Status Renderer::Impl::allocate_buffers() {
  allocate_zero_buffer();
  for (Pass& pass : passes) {
    if (!pass.targets) continue;
    BufferTargets& t = *pass.targets;
    const int w = t.cube ? kCubePassSize : target.width, h = t.cube ? kCubePassSize : target.height;
    for (int k = 0; k < 2; ++k) {
      t.textures[k] = make_texture(gl);
      gl.BindTexture(t.target(), t.textures[k].get());
      for (int face = 0; face < (t.cube ? 6 : 1); ++face) {
        GLenum image = t.cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : GL_TEXTURE_2D;
        gl.TexImage2D(image, 0, t.cube ? GL_RGBA16F : GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT,
                      nullptr);
      }
      gl.TexParameteri(t.target(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.TexParameteri(t.target(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      t.framebuffers[k] = make_framebuffer(gl);
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.framebuffers[k].get());
      for (int face = 0; face < (t.cube ? 6 : 1); ++face) {
        GLenum image = t.cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : GL_TEXTURE_2D;
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, image, t.textures[k].get(),
                                0);
        if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
          return make_error(ErrorKind::kRender,
                            std::string("cannot render into an ") +
                                (t.cube ? "RGBA16F cube map" : "RGBA32F buffer") + " of " +
                                std::to_string(w) + "x" + std::to_string(h));
        }
        gl.ClearColor(0, 0, 0, 0);  // frame 0 reads zeros
        gl.Clear(GL_COLOR_BUFFER_BIT);
      }
    }
    t.current = 0;
    t.mipmaps_stale = true;
    t.drawn = false;
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  return {};
}

Status Renderer::reset_buffers() {
  Impl& m = *impl_;
  if (m.passes.empty()) return make_error(ErrorKind::kRender, "reset_buffers() before a load()");
  if (!m.have_target) return {};  // allocated, cleared, with the first target
  return m.allocate_buffers();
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
    return make_error(ErrorKind::kRender, "a float read-back needs a float target (TargetOptions.float_target)");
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

Status Renderer::read_pass_into(int index, PixelFormat format, int face, Image& out) {
  Impl& m = *impl_;
  if (index < 0 || index >= static_cast<int>(m.passes.size())) {
    return make_error(ErrorKind::kUsage, "read_pass(): no pass " + std::to_string(index));
  }
  const Pass& pass = m.passes[static_cast<size_t>(index)];
  if (!pass.targets) return read_pixels_into(format, out);  // the Image pass
  if (!m.have_target) return make_error(ErrorKind::kRender, "read_pass() before a draw");
  const BufferTargets& t = *pass.targets;
  if (face < 0 || face >= (t.cube ? 6 : 1)) {
    return make_error(ErrorKind::kUsage, pass.name + ": no face " + std::to_string(face));
  }
  const int w = t.cube ? kCubePassSize : m.target.width;
  const int h = t.cube ? kCubePassSize : m.target.height;
  Image floats = std::move(out);  // its storage, when it already has the size
  if (floats.width != w || floats.height != h || floats.format != PixelFormat::kRGBA32F) {
    floats = Image::make(w, h, PixelFormat::kRGBA32F);
  }
  // A framebuffer of its own: the pass's framebuffers are the draw's (Cube A's is re-aimed at
  // each face while drawing).
  GlHandle read_fbo = make_framebuffer(m.gl);
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, read_fbo.get());
  m.gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                            t.cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : GL_TEXTURE_2D,
                            t.textures[t.current].get(), 0);
  Status status;
  if (m.gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    status = make_error(ErrorKind::kRender, pass.name + ": cannot read its texture");
  } else {
    m.gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, floats.bytes.data());
    if (GLenum e = m.gl.GetError(); e != GL_NO_ERROR) {
      char msg[64];
      std::snprintf(msg, sizeof msg, "GL error 0x%x in glReadPixels", e);
      status = make_error(ErrorKind::kRender, pass.name + ": " + msg);
    }
  }
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  if (!status) return status;
  floats.flip_vertically();
  out = format == PixelFormat::kRGBA8 ? floats.to_rgba8() : std::move(floats);
  return {};
}

}  // namespace toyrun
