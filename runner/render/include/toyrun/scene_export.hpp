// A loaded Scene written as shadertoy.com's API v1 export ({"Shader": {"ver", "info",
// "renderpass": [...]}}), the format load_shadertoy_json reads, so that a course scene can be
// pasted into the site (or imported by a tool that takes the site's JSON) unchanged.
//
// What the export holds, and the decisions behind it:
// * Passes: Common (when the scene has one), Buffers A-D in the scene's order (the order the
//   site draws them), Cube A, Image, Sound. Output ids are the site's: Buffers 257-260 (a scene
//   read from an export keeps its buffers' letters, a .glsl scene numbers them in the order they
//   are met), Cube A "4dX3Rr", Image 37.
// * Code: each pass self-contained, as toyrun compiles it: #include files inlined, the
//   toyrun-only directives (#iChannelN..., #line) removed (their lines left empty), -D defines as
//   `#define NAME VALUE` lines at the top (of Common when there is one, since the site pastes it
//   before every pass; else of every pass). Nothing of toyrun's prelude is in it: the site
//   pastes its own. The code is checked with glslang (ES 3.00) after that prelude, as
//   `toyrun validate` does; a pass it rejects is ErrorKind::kCompile with the diagnostics.
// * Inputs: buffers by their ids (a buffer reading itself names its own id: the site's
//   feedback), Cube A by its id, the keyboard as the site's (id 33, /presets/tex00.jpg), each
//   with the sampler toyrun used ({filter, wrap, vflip, srgb "false", internal "byte"}: toyrun
//   uploads images as RGBA8 without colour-space conversion).
// * Media the site does not have are kept, with a warning naming the pass and channel: the
//   user picks an input for that channel on the site. A file (a PNG, a cube map pattern or
//   folder) becomes an input whose src is its path relative to the Image pass's folder (the
//   export loader finds a texture there again when the JSON sits in that folder); a built-in
//   (builtin://sky, faces, noise, checker) keeps "builtin://NAME" as its src, which
//   load_shadertoy_json reads back as the built-in. None of them has an honest equivalent on the
//   site (builtin://noise is closest to the site's "RGBA Noise Medium", whose values differ).
// * What the site cannot express is an error naming the field (ErrorKind::kUsage): WebGL2
//   semantics switched off or driver precision (Scene::webgl: --driver-semantics, --precision
//   driver), loops that do not unroll (Scene::no_unroll: --opt nounroll), perturbed builtins
//   (Scene::perturb). A buffer read with different wraps by several passes is a warning: on the
//   site the last input loaded sets the buffer's wrap for every reader.
#pragma once

#include <string>
#include <vector>

#include "toyrun/result.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {

struct ExportOptions {
  std::string name;         // info.name; empty: the Image pass file's stem ("Image" if none)
  std::string description;  // info.description
  bool validate = true;     // glslang on every pass's exported code (no GL)
};

struct ShadertoyExport {
  std::string json;                  // the export, indented, ending in '\n'
  std::vector<Diagnostic> warnings;  // what the user must do on the site (media to pick...)
};

Result<ShadertoyExport> export_shadertoy_json(const Scene& scene,
                                              const ExportOptions& options = {});

}  // namespace toyrun
