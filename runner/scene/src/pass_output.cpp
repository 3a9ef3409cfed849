#include "toyrun/pass_output.hpp"

#include <cctype>
#include <filesystem>

namespace toyrun {
namespace {

// Lower case without spaces, '_' or '-': "Buffer A" -> "buffera".
std::string fold(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c == ' ' || c == '_' || c == '-') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace

std::string shadertoy_pass_name(const Scene& scene, int index) {
  const PassDesc& pass = scene.passes[static_cast<size_t>(index)];
  switch (pass.kind) {
    case PassKind::kImage:
      return "Image";
    case PassKind::kCubeMap:
      return "Cube A";
    default:
      break;
  }
  const std::string& n = pass.name;
  if (is_buffer_name(n)) return n;
  int before = 0;  // a .glsl scene's buffers: A, B, ... in execution order
  for (int i = 0; i < index; ++i)
    before += scene.passes[static_cast<size_t>(i)].kind == PassKind::kBuffer;
  return std::string("Buffer ") + static_cast<char>('A' + before);
}

Result<int> find_pass(const Scene& scene, const std::string& name, const std::string& flag) {
  const int count = static_cast<int>(scene.passes.size());
  for (int i = 0; i < count; ++i) {
    if (scene.passes[static_cast<size_t>(i)].name == name) return i;
  }
  std::string want = fold(name);
  if (want.size() == 1) want = "buffer" + want;  // "A" -> Buffer A
  if (want == "cube") want = "cubea";
  std::string listed;
  for (int i = 0; i < count; ++i) {
    const std::string shadertoy = shadertoy_pass_name(scene, i);
    if (fold(shadertoy) == want) return i;
    listed += (listed.empty() ? "" : ", ") + shadertoy;
  }
  return make_error(ErrorKind::kUsage,
                    flag + " " + name + ": the scene has no such pass; its passes: " + listed);
}

std::string cube_face_path(const std::string& path, int face) {
  const std::filesystem::path p(path);
  const std::string ext = p.extension().string();
  const std::string stem = path.substr(0, path.size() - ext.size());
  return stem + "_" + kCubeFaceSuffixes[static_cast<size_t>(face)] + ext;
}

}  // namespace toyrun
