#include "toyrun/scene.hpp"

#include <algorithm>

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

namespace {

Result<Scene> scene_from_loaded(Result<LoadedSource> loaded, const SceneOptions& options) {
  if (!loaded) return std::move(loaded).error();
  Scene scene;
  PassDesc image;
  image.kind = PassKind::kImage;
  image.source = std::move(loaded).value();
  image.channels = image.source.channels;
  for (int i = 0; i < kChannelCount; ++i) {
    if (options.channel_overrides[i]) image.channels[i] = *options.channel_overrides[i];
  }
  scene.warnings = image.source.warnings;
  scene.passes.push_back(std::move(image));
  scene.defines = options.defines;
  return scene;
}

}  // namespace

Result<Scene> load_scene(const std::string& path, const SceneOptions& options) {
  return scene_from_loaded(load_source(path), options);
}

Result<Scene> scene_from_string(const std::string& text, const std::string& virtual_path,
                                const SceneOptions& options) {
  return scene_from_loaded(load_source_from_string(text, virtual_path), options);
}

}  // namespace toyrun
