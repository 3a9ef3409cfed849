// Private: the Renderer's state, shared by renderer.cpp (frames), renderer_compile.cpp
// (programs) and renderer_textures.cpp (channel inputs).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "channel_loader.hpp"
#include "gl_api.hpp"
#include "toyrun/clock.hpp"
#include "toyrun/pass_output.hpp"  // is_buffer_name
#include "toyrun/renderer.hpp"
#include "toyrun/watchdog.hpp"

namespace toyrun {

struct MediaSource;  // renderer_media.cpp: a video or audio channel's decoder and clock
// The channel's iChannelTime at the shader's `time` (renderer_media.cpp).
float media_channel_time(const MediaSource& media, float time);

struct Texture {
  GlHandle handle;
  GLenum target = GL_TEXTURE_2D;
  std::array<float, 3> resolution{};
  // A time-based channel (video, webcam, music, microphone) updated before each frame; null for
  // a texture that never changes. media_frame/media_time: what was uploaded last.
  std::shared_ptr<MediaSource> media;
  int media_frame = -1;
  float media_time = -1;
};

struct Locations {
  GLint resolution = -1, time = -1, channel_time = -1, mouse = -1, date = -1, sample_rate = -1,
        channel_resolution = -1, frame = -1, time_delta = -1, frame_rate = -1, frag_offset = -1,
        cube_face = -1;
  std::array<GLint, kChannelCount> channel{-1, -1, -1, -1};
};

// A linked program and what it reads. Shared between loads of the same source (toyrun test
// renders many cases of one shader).
struct Program {
  GlHandle handle;
  Locations loc;
  ShaderUsage usage;
  std::vector<Diagnostic> warnings;
  std::vector<Diagnostic> webgl_notes;  // what the WebGL2 rewrite did
  bool front_ok = false;                // glslang accepted the pass; then its active uniforms:
  std::set<std::string> front_uniforms;
};

// A buffer pass's output: two RGBA32F textures of the viewport's size, written in turn.
// `current` holds the latest frame; a pass drawing writes the other one, then they swap.
struct BufferTargets {
  std::array<GlHandle, 2> textures, framebuffers;
  int current = 0;
  bool mipmaps_stale = true;
  bool cube = false;  // Cube A: two RGBA16F cube maps of kCubePassSize, drawn face by face
  // Pass::once: drawn since the targets were (re)allocated, and with which fragCoord offset.
  bool drawn = false;
  std::array<float, 2> drawn_offset{};
  GLenum target() const { return cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D; }
};

inline constexpr int kCubePassSize = kCubeFaceSize;  // the site's Cube A faces
// Pass::buffer_inputs of a channel reading a buffer that no pass writes (a JSON export naming
// Buffer C without a Buffer C pass): it reads Impl::zero_buffer, as the site's never-drawn buffer.
inline constexpr int kNoPassBuffer = -2;

struct Pass {
  PassKind kind = PassKind::kImage;
  std::shared_ptr<Program> program;
  std::array<std::shared_ptr<Texture>, kChannelCount> inputs;
  // kBuffer channels: the index of the pass read, and a sampler object (a buffer can be read
  // with different filters by different readers).
  std::array<int, kChannelCount> buffer_inputs{-1, -1, -1, -1};
  std::array<GlHandle, kChannelCount> samplers;
  std::array<Filter, kChannelCount> buffer_filters{};
  std::optional<BufferTargets> targets;  // buffer passes only, allocated by set_target
  std::string name;                      // "Buffer A", ..., "Image"
  // Reads nothing that changes between frames (pass_schedule.hpp): drawn once after each
  // (re)allocation of its targets, then kept. `why` says what makes a pass every-frame.
  bool once = false;
  std::string why;
  int draws = 0;  // since load
};

struct Renderer::Impl {
  explicit Impl(GlContext& c) : context(c) {}
  ~Impl() { (void)context.make_current(); }  // handles below are destroyed with it current

  GlContext& context;
  GlApi gl;
  DeviceInfo device;
  int max_texture_size = 0, max_cube_map_size = 0;  // GL_MAX_TEXTURE_SIZE, ..._CUBE_MAP_...
  int max_3d_texture_size = 0;                      // GL_MAX_3D_TEXTURE_SIZE
  std::optional<Watchdog> watchdog;                 // started on the first draw with a time limit
  bool drawn_since_load = false;    // the next draw is the first of the loaded programs
  bool redraw_every_frame = false;  // set_redraw_every_frame: no pass is kept
  Renderer* owner = nullptr;

  // Renderer::draw (image_pass) and Renderer::simulate (buffers only).
  Status draw(const FrameInput& input, double timeout_s, bool image_pass);
  TargetOptions target;
  bool have_target = false;
  // GL objects: declared after `gl`, so destroyed before it.
  GlHandle vao, vertex_shader, fbo, color;
  GlHandle zero_buffer;  // target-sized zeros, for kNoPassBuffer reads; allocate_buffers makes it
  // By wrapped source and WebglOptions::key().
  struct CachedProgram {
    std::shared_ptr<Program> program;
    uint64_t last_use = 0;
  };
  // Compiled programs by wrapped source and options; at most kMaxCachedPrograms, the least
  // recently used one not in use evicted first.
  static constexpr size_t kMaxCachedPrograms = 64;
  std::map<std::string, CachedProgram> programs;
  uint64_t program_clock = 0;
  void evict_unused_programs();
  std::map<std::string, std::shared_ptr<Texture>> textures;  // by texture_key
  std::shared_ptr<Texture> keyboard;
  std::vector<Pass> passes;
  std::string label;  // the Image pass's file, for messages
  ShaderUsage usage;  // of the loaded scene

  Status init();
  Status allocate_buffers();  // (re)creates and clears every buffer pass's targets
  void clear_image_target();  // zeros in the Image pass's target
  // check_frame_memory for `t` and the loaded passes, before anything of that size is made.
  Status check_memory(const TargetOptions& t) const;
  void allocate_zero_buffer();
  void bind_inputs(Pass& pass);
  // The compile pipeline's driver stages (renderer_compile.cpp): compile links the stages;
  // build_program is the GL compile + link of one text; reflect reads the active uniforms and
  // their locations of a linked program.
  Result<std::shared_ptr<Program>> compile(const PassDesc& pass, const Scene& scene);
  // Renderer::load's two steps: every pass's program under one time limit, then its channels.
  Result<std::vector<Pass>> compile_passes(const Scene& scene, double timeout_s,
                                           CompileReport& report);
  Status bind_channels(const Scene& scene, std::vector<Pass>& passes, CompileReport& report);
  struct BuiltProgram {
    GlHandle program;
    std::string log;  // compile log, then link log
    GLint compiled = 0, linked = 0;
    bool ok() const { return compiled && linked; }
  };
  BuiltProgram build_program(const std::string& text);
  // A kBuffer channel: which pass it reads and a sampler object with the reader's filter/wrap.
  void bind_buffer_input(Pass& pass, int channel, int buffer, const Sampler& sampler);
  void reflect(Program& program);
  Result<std::shared_ptr<Texture>> texture_for(const ChannelSpec& spec);
  // Video, webcam, music and microphone channels (renderer_media.cpp).
  Result<std::shared_ptr<Texture>> media_texture(const ChannelSpec& spec);
  Status update_media(const FrameInput& in);
  MediaCost media_cost;
  std::shared_ptr<Texture> upload(const ChannelData& data, const Sampler& sampler);
  std::shared_ptr<Texture> upload_volume(const Volume& volume, const Sampler& sampler);
  void set_uniforms(const Pass& pass, const FrameInput& in, int width, int height);
  void draw_cube_faces(Pass& pass, const FrameInput& in);
};

}  // namespace toyrun
