#include "toyrun/scene.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>

#include "toyrun/glsl_scan.hpp"

namespace toyrun {

std::vector<std::string> Scene::source_files() const {
  std::vector<std::string> files;
  auto add = [&](const LoadedSource& s) {
    for (const std::string& f : s.files) {
      if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
    }
  };
  if (common) add(*common);
  for (const PassDesc& p : passes) add(p.source);
  return files;
}

int Scene::pass_index(const std::string& name) const {
  for (size_t i = 0; i < passes.size(); ++i) {
    if (passes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::array<ChannelType, kChannelCount> Scene::sampler_types(const PassDesc& pass) const {
  std::array<ChannelType, kChannelCount> types{};
  for (int i = 0; i < kChannelCount; ++i) {
    const ChannelSpec& spec = pass.channels[i];
    types[i] = spec.type;
    if (spec.type == ChannelType::kBuffer) {
      int b = pass_index(spec.source);
      if (b >= 0 && passes[b].kind == PassKind::kCubeMap) types[i] = ChannelType::kCubeMap;
    }
  }
  return types;
}

namespace {

inline constexpr int kMaxBuffers = 4;

// Depth-first from the Image pass: every channel of type kBuffer names another shader file (or
// "self"); each file becomes one buffer pass, in the order first met (Shadertoy's A, B, C, D).
// What every file of a scene is loaded with: the confinement folders and one deadline for all.
LoadOptions scene_load_options(const SceneOptions& options) {
  LoadOptions load_options;
  load_options.media_dirs = options.media_dirs;
  if (options.load_timeout_s > 0) {
    load_options.time_limit_s = options.load_timeout_s;
    load_options.deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(options.load_timeout_s));
  }
  return load_options;
}

class PassCollector {
 public:
  PassCollector(Scene& scene, LoadOptions load_options)
      : scene_(scene), load_options_(std::move(load_options)) {}

  Status visit_channels(PassDesc& pass) {
    for (ChannelSpec& spec : pass.channels) {
      if (spec.type != ChannelType::kBuffer) continue;
      if (spec.source == "self") {
        if (pass.kind == PassKind::kImage) {
          return make_error(ErrorKind::kInput, spec.origin +
                                                   ": the Image pass cannot read itself (\"self\" "
                                                   "is for buffer passes)");
        }
        spec.source = pass.name;
        continue;
      }
      spec.source = std::filesystem::path(spec.source).lexically_normal().string();
      if (Status s = add_buffer(spec); !s) return s;
    }
    return {};
  }

  std::deque<PassDesc> buffers;

 private:
  Status add_buffer(const ChannelSpec& spec) {
    const std::string& key = spec.source;
    for (const PassDesc& b : buffers) {
      if (b.name == key) return {};
    }
    auto loaded = load_source(spec.source, load_options_);
    if (!loaded) return std::move(loaded).error();
    PassDesc pass;
    // A file that declares void mainCubemap(...) is the Cube A pass (drawn after the buffers).
    const bool cube = glsl::declares_function(loaded.value().code, "void", "mainCubemap");
    const auto is_cube = [](const PassDesc& b) { return b.kind == PassKind::kCubeMap; };
    const auto cubes = std::count_if(buffers.begin(), buffers.end(), is_cube);
    if (cube && cubes > 0) {
      return make_error(ErrorKind::kInput,
                        spec.origin +
                            ": a second Cube A pass (a file that declares mainCubemap; "
                            "Shadertoy has one)");
    }
    if (!cube && static_cast<int>(buffers.size() - cubes) == kMaxBuffers) {
      return make_error(ErrorKind::kInput,
                        spec.origin + ": more than four buffer passes (Shadertoy has A-D)");
    }
    pass.kind = cube ? PassKind::kCubeMap : PassKind::kBuffer;
    pass.name = key;
    pass.source = std::move(loaded).value();
    pass.channels = pass.source.channels;
    for (const Diagnostic& w : pass.source.warnings) scene_.warnings.push_back(w);
    buffers.push_back(std::move(pass));
    return visit_channels(buffers.back());  // a deque: the reference survives more push_backs
  }

  Scene& scene_;
  LoadOptions load_options_;  // a buffer file's own reads (confine.hpp) and the deadline
};

Result<Scene> scene_from_loaded(Result<LoadedSource> loaded, const SceneOptions& options,
                                const LoadOptions& load_options) {
  if (!loaded) return std::move(loaded).error();
  Scene scene;
  PassDesc image;
  image.kind = PassKind::kImage;
  image.source = std::move(loaded).value();
  image.name = image.source.files.empty() ? "Image" : image.source.files[0];
  image.channels = image.source.channels;
  for (int i = 0; i < kChannelCount; ++i) {
    if (options.channel_overrides[i]) image.channels[i] = *options.channel_overrides[i];
  }
  scene.warnings = image.source.warnings;
  PassCollector collector(scene, load_options);
  if (Status s = collector.visit_channels(image); !s) return std::move(s).error();
  // Shadertoy's order: Buffers A-D, then Cube A, then Image.
  std::stable_partition(collector.buffers.begin(), collector.buffers.end(),
                        [](const PassDesc& p) { return p.kind != PassKind::kCubeMap; });
  scene.passes.assign(std::make_move_iterator(collector.buffers.begin()),
                      std::make_move_iterator(collector.buffers.end()));
  scene.passes.push_back(std::move(image));
  scene.defines = options.defines;
  scene.webgl = options.webgl;
  scene.no_unroll = options.no_unroll;
  scene.perturb = options.perturb;
  return scene;
}

}  // namespace

Result<Scene> load_scene(const std::string& path, const SceneOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".json") return load_shadertoy_json(path, options);
  const LoadOptions load_options = scene_load_options(options);
  return scene_from_loaded(load_source(path, load_options), options, load_options);
}

Result<Scene> scene_from_string(const std::string& text, const std::string& virtual_path,
                                const SceneOptions& options) {
  const LoadOptions load_options = scene_load_options(options);
  return scene_from_loaded(load_source_from_string(text, virtual_path, load_options), options,
                           load_options);
}

}  // namespace toyrun
