#include "toyrun/confine.hpp"

#include <filesystem>
#include <system_error>

namespace toyrun {
namespace {

namespace fs = std::filesystem;

fs::path resolved(const std::string& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p.empty() ? "." : p, ec);
  if (ec) return fs::path(p).lexically_normal();
  fs::path canon = fs::weakly_canonical(abs, ec);
  return (ec ? abs : canon).lexically_normal();
}

}  // namespace

bool path_is_inside(const std::string& path, const std::string& dir) {
  const fs::path p = resolved(path), d = resolved(dir);
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di) {
    if (di->empty()) continue;  // a trailing separator's empty element
    if (pi == p.end() || *pi != *di) return false;
    ++pi;
  }
  return true;
}

Status check_confined(const std::string& path, const std::string& base_dir,
                      const std::vector<std::string>& media_dirs, const std::string& what) {
  if (path_is_inside(path, base_dir)) return Status::success();
  for (const std::string& dir : media_dirs) {
    if (path_is_inside(path, dir)) return Status::success();
  }
  const std::string base = base_dir.empty() ? "." : base_dir;
  return make_error(ErrorKind::kInput, what + " " + path + " is outside " + base +
                                           " (the shader's or export's folder, symbolic links followed); "
                                           "allow its folder with SceneOptions.media_dirs DIR");
}

}  // namespace toyrun
