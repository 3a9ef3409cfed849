// Which pass `toyrun render --pass NAME` (and --pointcloud-pass) writes: the Shadertoy names
// that `toyrun info` shows, and where Cube A's six faces go.
#pragma once

#include <array>
#include <string>

#include "toyrun/result.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {

// "Buffer A" .. "Buffer D".
inline bool is_buffer_name(const std::string& name) {
  return name.size() == 8 && name.compare(0, 7, "Buffer ") == 0 && name[7] >= 'A' && name[7] <= 'D';
}

// The Shadertoy name of scene.passes[index]: "Buffer A".."Buffer D" (an export's own; a .glsl
// scene's buffer files in the order they are first met, A first), "Cube A" or "Image".
std::string shadertoy_pass_name(const Scene& scene, int index);

// The index in scene.passes of the pass `name` asks for. Case, spaces, '_' and '-' do not
// count: "Buffer A", "bufferA", "buffer_a" and "A" (or "a") are Buffer A; "Cube A", "cubea" and
// "cube" are Cube A; "image" is the Image pass. A pass's own name (a .glsl buffer's file as
// `toyrun info --json` gives it in "file") is taken too. Anything else is ErrorKind::kUsage:
// "FLAG NAME: the scene has no such pass; its passes: Buffer A, Image".
Result<int> find_pass(const Scene& scene, const std::string& name, const std::string& flag);

// Cube A's faces in GL's order (+X, -X, +Y, -Y, +Z, -Z) and the suffix each face's file gets.
inline constexpr std::array<const char*, 6> kCubeFaceSuffixes = {"px", "nx", "py",
                                                                 "ny", "pz", "nz"};
// "out/cube.png", face 1 -> "out/cube_nx.png" (the suffix before the extension).
std::string cube_face_path(const std::string& path, int face);

}  // namespace toyrun
