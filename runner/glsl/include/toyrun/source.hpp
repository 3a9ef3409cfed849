// Loading a shader file: `#include "file"` (relative to the including file, cycles detected)
// and the VS Code Shader Toy channel directives (`#iChannel0 "file://tex.png"`,
// `#iChannel0::Type "CubeMap"`, `::MinFilter`, `::MagFilter`, `::WrapMode`, `::VFlip`).
// The result is the user's code with every directive line blanked and every include spliced,
// plus a map from each line of that text back to the file and line it came from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "toyrun/channel.hpp"
#include "toyrun/clock.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

struct SourceLocation {
  std::string file;  // as the user named it (relative paths kept relative)
  int line = 0;      // 1-based
};

// Line i (1-based) of an expanded text came from lines_[i-1].
class LineMap {
 public:
  void push(SourceLocation loc) { lines_.push_back(std::move(loc)); }
  // Appends every line of `other` (used to concatenate Common + pass code).
  void append(const LineMap& other);
  int size() const { return static_cast<int>(lines_.size()); }
  // nullptr when `expanded_line` is outside the map.
  const SourceLocation* lookup(int expanded_line) const;

 private:
  std::vector<SourceLocation> lines_;
};

struct LoadedSource {
  std::string code;                // expanded user code, ends with '\n'
  LineMap line_map;                // one entry per line of `code`
  std::vector<std::string> files;  // every file read (the main file first), for watching
  ChannelSpecs channels;           // from the in-file directives (paths resolved to the file's dir)
  std::vector<Diagnostic> warnings;  // e.g. an unknown ::Option
};

inline constexpr int kMaxIncludes = 4096;  // #include expansions of a shader (LoadOptions)

struct LoadOptions {
  int max_include_depth = 32;
  // Every #include read counts, a file included twice twice: a "diamond" of files that each
  // include the next one twice is 2^depth expansions of a few bytes, within the size limits
  // (input_limits().source_total) but minutes of reading. Past it, ErrorKind::kInput at the
  // #include that crossed it.
  int max_includes = kMaxIncludes;
  // The caller's time limit (e.g. --timeout): past `deadline` the expansion stops with
  // ErrorKind::kTimeout at the #include being read; `time_limit_s` is the limit it names.
  std::optional<Clock::time_point> deadline;
  double time_limit_s = 0;
  // Confinement (confine.hpp): #include and #iChannel "file://..." paths must resolve inside the
  // top-level file's folder or one of these folders (--media-dir); else ErrorKind::kInput naming
  // the path and the flag.
  std::vector<std::string> media_dirs;
  bool confine = true;
};

// Reads `path` and everything it includes. Errors (missing file, include cycle, bad directive)
// are ErrorKind::kInput with a diagnostic naming the file and line.
Result<LoadedSource> load_source(const std::string& path, const LoadOptions& options = {});

// The same from text already in memory; includes resolve relative to `virtual_path`'s folder.
Result<LoadedSource> load_source_from_string(const std::string& text,
                                             const std::string& virtual_path,
                                             const LoadOptions& options = {});

}  // namespace toyrun
