// #include expansion through load_source_from_string: the fuzzed text is a shader in a temporary
// folder of real files (a leaf, a file including it twice, a cycle), so includes resolve, nest,
// repeat and cross the bounds. The first byte picks the bounds: at most 1-64 expansions and a
// nesting depth of 1-8, so that the count and depth limits are reached with small inputs.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "toyrun/source.hpp"

namespace {

namespace fs = std::filesystem;

// The folder, made once per process and removed at exit.
const std::string& folder() {
  static const std::string dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("toyrun_fuzz_include_" + std::to_string(getpid()));
    fs::create_directories(d);
    const auto write = [&](const char* name, const char* text) {
      if (FILE* f = std::fopen((d / name).string().c_str(), "wb")) {
        std::fputs(text, f);
        std::fclose(f);
      }
    };
    write("leaf.glsl", "float leaf_value() { return 1.0; }\n");
    write("twice.glsl", "#include \"leaf.glsl\"\n#include \"leaf.glsl\" // again\n");
    write("cycle_a.glsl", "#include \"cycle_b.glsl\"\n");
    write("cycle_b.glsl", "#include \"cycle_a.glsl\"\n");
    write("channel.glsl", "#iChannel0 \"file://tex_{}.png\"\n#include \"twice.glsl\"\n");
    static struct Cleanup {
      fs::path path;
      ~Cleanup() {
        std::error_code ec;
        fs::remove_all(path, ec);
      }
    } cleanup{d};
    return d.string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  toyrun::LoadOptions options;
  options.max_includes = 1 + (data[0] & 63);
  options.max_include_depth = 1 + ((data[0] >> 6) & 3) * 2;
  options.deadline = toyrun::Clock::now() + std::chrono::hours(1);
  options.time_limit_s = 3600;
  const std::string text = toyrun_fuzz::as_text(data + 1, size - 1);
  auto loaded = toyrun::load_source_from_string(text, folder() + "/shader.glsl", options);
  if (loaded) {
    const auto& map = loaded->line_map;
    for (int line = 1; line <= map.size(); ++line) {
      if (map.lookup(line) == nullptr) __builtin_trap();
    }
  } else {
    const toyrun::Error& e = loaded.error();
    if (e.message.empty()) __builtin_trap();  // an error must say what is wrong
    // A bound crossed is an input error at the #include that crossed it.
    if (e.message == "too many includes" || e.message == "includes nested too deeply") {
      if (e.kind != toyrun::ErrorKind::kInput || e.diagnostics.empty() ||
          e.diagnostics[0].line < 1) {
        __builtin_trap();
      }
    }
  }
  return 0;
}
