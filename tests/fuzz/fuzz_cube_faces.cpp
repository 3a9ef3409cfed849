// Cube-map channels through parse_channel_flag, resolve_cube_faces and check_channel_confined:
// the fuzzed text is a --channelN value in a temporary folder of real files (a {} pattern's six
// faces, a face folder, a face that is a symbolic link out of the folder), so faces resolve, are
// missing, or lead outside the folder that confines them.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "toyrun/channel.hpp"

namespace {

namespace fs = std::filesystem;

const std::string& folder() {
  static const std::string dir = [] {
    const fs::path d = fs::temp_directory_path() / ("toyrun_fuzz_cube_" + std::to_string(getpid()));
    const fs::path outside = d / "outside";
    fs::create_directories(d / "in" / "faces");
    fs::create_directories(outside);
    const auto touch = [](const fs::path& p) {
      if (FILE* f = std::fopen(p.string().c_str(), "wb")) std::fclose(f);
    };
    for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"}) {
      touch(d / "in" / (std::string("sky_") + face + ".png"));
      touch(d / "in" / "faces" / (std::string(face) + ".png"));
    }
    touch(outside / "secret.png");
    std::error_code ec;
    for (const char* face : {"", "_1", "_2", "_3", "_4", "_5"}) {
      fs::create_symlink(outside / "secret.png", d / "in" / (std::string("link") + face + ".png"),
                         ec);
    }
    static struct Cleanup {
      fs::path path;
      ~Cleanup() {
        std::error_code e;
        fs::remove_all(path, e);
      }
    } cleanup{d};
    return d.string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string base = folder() + "/in";
  const std::string value = toyrun_fuzz::as_text(data, size);
  auto spec = toyrun::parse_channel_flag(value, base, "--channel0");
  if (!spec) return 0;
  auto faces = toyrun::resolve_cube_faces(spec->source);
  (void)faces;
  toyrun::Status confined =
      toyrun::check_channel_confined(spec->source, spec->type, base, {}, "--channel0");
  (void)confined;
  return 0;
}
