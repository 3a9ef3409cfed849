// A scene: the passes of one shader (the Image pass now; Buffers A-D, Common and Cube A use the
// same structure), its -D defines and its channel configuration.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "toyrun/channel.hpp"
#include "toyrun/prelude.hpp"
#include "toyrun/source.hpp"

namespace toyrun {

struct PassDesc {
  PassKind kind = PassKind::kImage;
  std::string name = "Image";
  LoadedSource source;
  ChannelSpecs channels;
};

struct Scene {
  std::vector<PassDesc> passes;        // in execution order: buffers A-D, Cube A, Image last
  std::optional<LoadedSource> common;  // pasted before every pass's code
  std::vector<Define> defines;
  std::vector<Diagnostic> warnings;    // from loading (unknown directive options...)

  // Every file the scene was read from (shaders and includes), for live reload.
  std::vector<std::string> source_files() const;
};

struct SceneOptions {
  std::vector<Define> defines;
  // --channelN flags; they replace the file's own directive for that channel.
  std::array<std::optional<ChannelSpec>, kChannelCount> channel_overrides;
};

// A single-file Shadertoy shader: one Image pass whose channels come from its directives.
Result<Scene> load_scene(const std::string& path, const SceneOptions& options = {});
Result<Scene> scene_from_string(const std::string& text, const std::string& virtual_path,
                                const SceneOptions& options = {});

}  // namespace toyrun
