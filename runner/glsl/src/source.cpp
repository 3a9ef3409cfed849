#include "toyrun/source.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>

#include "source_lines.hpp"
#include "toyrun/builtin_names.hpp"
#include "toyrun/confine.hpp"
#include "toyrun/glsl_scan.hpp"
#include "toyrun/input_file.hpp"
#include "toyrun/strict_number.hpp"

namespace toyrun {
namespace fs = std::filesystem;

void LineMap::append(const LineMap& other) {
  lines_.insert(lines_.end(), other.lines_.begin(), other.lines_.end());
}

const SourceLocation* LineMap::lookup(int expanded_line) const {
  if (expanded_line < 1 || expanded_line > size()) return nullptr;
  return &lines_[static_cast<size_t>(expanded_line - 1)];
}

namespace {

using namespace source_lines;

constexpr std::string_view kChannelDirective = "#iChannel";
constexpr std::string_view kOrigin = "toyrun";

// The folder of `file` joined with `name` (unless absolute), lexically normalised.
std::string join_relative(const std::string& file, const std::string& name) {
  fs::path p(name);
  if (!p.is_absolute()) p = fs::path(file).parent_path() / p;
  std::string out = p.lexically_normal().generic_string();
  return out.empty() ? name : out;
}

// Identity of a file for cycle detection: the same file reached by two spellings matches.
std::string file_key(const std::string& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal().generic_string();
  fs::path canon = fs::weakly_canonical(abs, ec);
  return (ec ? abs.lexically_normal() : canon).generic_string();
}

// Only regular files, at most kMaxSourceFileBytes each (a FIFO or /dev/zero is refused before
// it is opened).
Result<std::string> read_text_file(const std::string& path) {
  return read_input_file(path, input_limits().source_file);
}

Error located_error(const std::string& summary, const std::string& file, int line, int column,
                    const std::string& message, ErrorKind kind = ErrorKind::kInput) {
  Error e = make_error(kind, summary);
  e.diagnostics.push_back(
      Diagnostic{Severity::kError, file, line, column, message, std::string(kOrigin)});
  return e;
}

// Where a directive was written.
struct Place {
  std::string file;
  int line = 0;
  int column = 0;
  std::string text() const { return file + ":" + std::to_string(line); }
};

// A channel's directives, gathered over all files before the spec is built.
struct PendingChannel {
  std::optional<Place> source_place;
  std::string source;
  ChannelType implied = ChannelType::kNone;
  std::optional<ChannelType> explicit_type;
  Place type_place;
  std::optional<Filter> min_filter;  // kMipmap for any *MipMap* value
  std::optional<Filter> mag_filter;  // kNearest or kLinear
  std::optional<Wrap> wrap;
  std::optional<bool> vflip;
  std::optional<Place> first_option;
};

// One parsed `#iChannelN[::Option] value` line.
struct Directive {
  int channel = 0;
  std::string option;  // empty for the source line
  int option_column = 0;
  std::string value;
  int value_column = 0;
};

class Loader {
 public:
  explicit Loader(const LoadOptions& options) : options_(options) {}

  Status load_text(std::string_view text, const std::string& file, int depth);
  Result<LoadedSource> finish(const std::string& main_file);
  LoadedSource& out() { return out_; }
  void set_root(const std::string& main_file) {
    root_ = fs::path(main_file).parent_path().generic_string();
  }

 private:
  Status include(std::string_view line, size_t name_pos, const std::string& file, int line_no,
                 int depth);
  Status channel_directive(std::string_view line, size_t hash_pos, const std::string& file,
                           int line_no);
  Status apply(const Directive& d, const Place& place);
  Status apply_source(const Directive& d, const Place& place);  // #iChannelN "..."
  Status apply_option(const Directive& d, const Place& place);  // #iChannelN::Option "..."
  Status build_spec(int index, PendingChannel& p);

  // `#if 0` ... `#endif` (and the `#else` branch of an `#if 1`): an #include there is not
  // resolved. One entry per open #if: whether its current branch is known to be skipped.
  bool in_skipped_branch() const;
  void track_conditional(std::string_view word, std::string_view rest);

  // `path`, and each face of a cube map, inside the folders allowed (confine.hpp).
  Status confined(const std::string& path, const std::string& what,
                  ChannelType type = ChannelType::kNone) const {
    if (!options_.confine) return Status::success();
    return check_channel_confined(path, type, root_, options_.media_dirs, what);
  }

  LoadOptions options_;
  std::string root_;  // the top-level file's folder: what its files may read without a flag
  LoadedSource out_;
  uint64_t bytes_read_ = 0;  // every file so far, against input_limits().source_total
  int includes_ = 0;         // #include expansions so far, against options_.max_includes
  struct Conditional {
    bool literal = false;  // #if 0 or #if 1: its branches are known
    bool skipped = false;  // the current branch is not compiled
  };
  std::vector<Conditional> conditionals_;
  std::vector<std::string> stack_keys_;
  std::vector<std::string> stack_names_;
  std::array<PendingChannel, kChannelCount> pending_;
};

bool Loader::in_skipped_branch() const {
  return std::any_of(conditionals_.begin(), conditionals_.end(),
                     [](const Conditional& c) { return c.skipped; });
}

// Only the literal forms are followed (`#if 0`, `#if 1`, their #else and #endif); any other
// condition depends on macros the loader does not evaluate, so its includes are resolved. `rest`
// is the directive's text after its name, read as glsl_scan's tokens (comments are none).
void Loader::track_conditional(std::string_view word, std::string_view rest) {
  const std::vector<glsl::Token> tokens = glsl::scan(rest).tokens;
  const std::string_view value =
      tokens.size() == 1 ? glsl::token_text(rest, tokens[0]) : std::string_view();
  if (word == "if" || word == "ifdef" || word == "ifndef") {
    const bool literal = word == "if" && (value == "0" || value == "1");
    conditionals_.push_back({literal, literal && value == "0"});
  } else if (word == "else" || word == "elif") {
    if (!conditionals_.empty() && conditionals_.back().literal) {
      Conditional& c = conditionals_.back();
      if (!c.skipped) {
        c.skipped = true;  // after `#if 1`, every later branch is out
      } else if (word == "else") {
        c.skipped = false;  // `#if 0` ... `#else`: compiled
      } else {
        c = Conditional{};  // `#if 0` ... `#elif X`: X is not evaluated here
      }
    }
  } else if (word == "endif") {
    if (!conditionals_.empty()) conditionals_.pop_back();
  }
}

// The lines (0-based) where glsl_scan reads a directive: a '#' first on a line that is not
// inside a comment or continued from the line before.
std::vector<bool> directive_lines(const std::vector<std::string_view>& lines) {
  std::string text;
  for (std::string_view line : lines) {
    text.append(line);
    text += '\n';
  }
  std::vector<bool> out(lines.size(), false);
  for (const glsl::Directive& d : glsl::scan(text).directives) {
    if (d.line >= 1 && static_cast<size_t>(d.line) <= out.size()) out[d.line - 1] = true;
  }
  return out;
}

Status Loader::load_text(std::string_view text, const std::string& file, int depth) {
  if (depth == 0) bytes_read_ += text.size();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  stack_keys_.push_back(file_key(file));
  stack_names_.push_back(file);
  const std::vector<std::string_view> lines = split_lines(text);
  const std::vector<bool> directives = directive_lines(lines);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const int line_no = static_cast<int>(i) + 1;
    const size_t first = skip_blanks(line, 0);
    if (directives[i] && first < line.size() && line[first] == '#') {
      if (line.compare(first, kChannelDirective.size(), kChannelDirective) == 0) {
        Status s = channel_directive(line, first, file, line_no);
        if (!s.ok()) return s;
        out_.code += '\n';
        out_.line_map.push(SourceLocation{file, line_no});
        continue;
      }
      const size_t word = skip_blanks(line, first + 1);
      size_t word_end = word;
      while (word_end < line.size() && is_ident(line[word_end])) ++word_end;
      const std::string_view directive = line.substr(word, word_end - word);
      if (directive == "include" && in_skipped_branch()) {
        out_.code += '\n';  // not compiled: left out, not resolved
        out_.line_map.push(SourceLocation{file, line_no});
        continue;
      }
      if (directive == "include") {
        Status s = include(line, word_end, file, line_no, depth);
        if (!s.ok()) return s;
        continue;
      }
      if (directive == "line" && !in_skipped_branch()) {
        // The prelude's `#line 1` numbers the user's lines; another #line (0, or past the end)
        // would move every later error off them, onto "<prelude>" or a wrong line. It is left
        // out (the line stays, empty), so the shader still runs as pasted and errors keep
        // pointing at this file's own lines.
        out_.warnings.push_back(Diagnostic{
            Severity::kWarning, file, line_no, static_cast<int>(first) + 1,
            "#line is ignored: toyrun numbers the lines itself, so that every error points at "
            "this file's own lines",
            std::string(kOrigin)});
        out_.code += '\n';
        out_.line_map.push(SourceLocation{file, line_no});
        continue;
      }
      track_conditional(directive, line.substr(word_end));
    }
    out_.code.append(line);
    out_.code += '\n';
    out_.line_map.push(SourceLocation{file, line_no});
  }
  stack_keys_.pop_back();
  stack_names_.pop_back();
  return Status::success();
}

Status Loader::include(std::string_view line, size_t after_word, const std::string& file,
                       int line_no, int depth) {
  const size_t open = skip_blanks(line, after_word);
  const int column = static_cast<int>(open) + 1;
  if (open >= line.size() || line[open] != '"') {
    return located_error("bad #include", file, line_no, column,
                         "expected #include \"file\" (a quoted path)");
  }
  const size_t close = line.find('"', open + 1);
  if (close == std::string_view::npos) {
    return located_error("bad #include", file, line_no, column, "missing closing '\"'");
  }
  const std::string name(line.substr(open + 1, close - open - 1));
  if (name.empty()) return located_error("bad #include", file, line_no, column, "empty path");
  if (!only_trailing_comment(line, close + 1)) {
    return located_error("bad #include", file, line_no, static_cast<int>(close) + 2,
                         "unexpected text after the #include path");
  }
  const std::string path = join_relative(file, name);
  if (Status s = confined(path, "#include \"" + name + "\":"); !s) {
    return located_error(s.error().message, file, line_no, column, s.error().message);
  }
  const std::string key = file_key(path);
  const auto seen = std::find(stack_keys_.begin(), stack_keys_.end(), key);
  if (seen != stack_keys_.end()) {
    std::string chain;
    for (size_t i = static_cast<size_t>(seen - stack_keys_.begin()); i < stack_names_.size(); ++i) {
      chain += stack_names_[i] + " -> ";
    }
    chain += path;
    return located_error("include cycle: " + chain, file, line_no, column,
                         "#include \"" + name + "\" forms a cycle: " + chain);
  }
  if (depth + 1 > options_.max_include_depth) {
    return located_error("includes nested too deeply", file, line_no, column,
                         "includes are nested deeper than " +
                             std::to_string(options_.max_include_depth) + " levels");
  }
  if (++includes_ > options_.max_includes) {
    return located_error("too many includes", file, line_no, column,
                         "more than " + std::to_string(options_.max_includes) +
                             " #include expansions (a file included again counts again)");
  }
  if (options_.deadline && Clock::now() > *options_.deadline) {
    const std::string limit = exact_number(options_.time_limit_s) + " s";
    return located_error(
        "the includes did not load within " + limit, file, line_no, column,
        "#include \"" + name + "\": the includes did not load within the " + limit + " time limit",
        ErrorKind::kTimeout);
  }
  Result<std::string> text = read_text_file(path);
  const uint64_t total_limit = input_limits().source_total;
  if (text.ok() && bytes_read_ + text->size() > total_limit) {
    text = make_error(ErrorKind::kInput, "the shader and its includes would be " +
                                             std::to_string(bytes_read_ + text->size()) +
                                             " bytes; at most " + std::to_string(total_limit) +
                                             " (" + describe_bytes(total_limit) + ") are read");
  }
  if (!text.ok()) {
    return located_error("cannot include " + path, file, line_no, column,
                         "cannot include \"" + name + "\" (" + path + "): " + text.error().message);
  }
  bytes_read_ += text->size();
  if (std::find(out_.files.begin(), out_.files.end(), path) == out_.files.end()) {
    out_.files.push_back(path);
  }
  return load_text(*text, path, depth + 1);
}

Status Loader::channel_directive(std::string_view line, size_t hash_pos, const std::string& file,
                                 int line_no) {
  const auto fail = [&](size_t pos, const std::string& message) {
    return Status(
        located_error("bad channel directive", file, line_no, static_cast<int>(pos) + 1, message));
  };
  Directive d;
  size_t pos = hash_pos + kChannelDirective.size();
  const size_t digits = pos;
  while (pos < line.size() && std::isdigit(static_cast<unsigned char>(line[pos]))) ++pos;
  if (pos == digits) return fail(digits, "expected a channel number 0-3 after #iChannel");
  const std::string number(line.substr(digits, pos - digits));
  if (number.size() > 1 || number[0] > '3') {
    return fail(digits, "channel " + number + " does not exist (iChannel0-3)");
  }
  d.channel = number[0] - '0';
  if (line.compare(pos, 2, "::") == 0) {
    pos += 2;
    const size_t name = pos;
    while (pos < line.size() && is_ident(line[pos])) ++pos;
    if (pos == name) return fail(name, "expected an option name after '::'");
    d.option = std::string(line.substr(name, pos - name));
    d.option_column = static_cast<int>(name) + 1;
  } else if (pos < line.size() && !is_blank(line[pos])) {
    return fail(pos, "expected a blank or '::' after #iChannel" + number);
  }
  pos = skip_blanks(line, pos);
  d.value_column = static_cast<int>(pos) + 1;
  if (pos >= line.size()) return fail(pos, "missing value (e.g. \"file://texture.png\")");
  if (line[pos] == '"') {
    const size_t close = line.find('"', pos + 1);
    if (close == std::string_view::npos) return fail(pos, "missing closing '\"'");
    d.value = std::string(line.substr(pos + 1, close - pos - 1));
    pos = close + 1;
  } else {
    const size_t start = pos;
    while (pos < line.size() && !is_blank(line[pos])) ++pos;
    d.value = std::string(line.substr(start, pos - start));
  }
  if (!only_trailing_comment(line, pos)) {
    return fail(skip_blanks(line, pos), "unexpected text after the value");
  }
  return apply(d, Place{file, line_no, d.value_column});
}

// A directive's error names the directive, its value and what was expected.
Status bad_directive(const Directive& d, const Place& place, const std::string& what,
                     const std::string& expected) {
  const std::string name = "iChannel" + std::to_string(d.channel);
  return Status(located_error("bad channel directive", place.file, place.line, place.column,
                              what + " '" + d.value + "' for " + name +
                                  (d.option.empty() ? "" : "::" + d.option) + " (expected " +
                                  expected + ")"));
}

Status Loader::apply(const Directive& d, const Place& place) {
  return d.option.empty() ? apply_source(d, place) : apply_option(d, place);
}

Status Loader::apply_source(const Directive& d, const Place& place) {
  PendingChannel& p = pending_[static_cast<size_t>(d.channel)];
  const std::string v = lower(d.value);
  const std::string name = "iChannel" + std::to_string(d.channel);
  const auto bad = [&](const std::string& what, const std::string& expected) {
    return bad_directive(d, place, what, expected);
  };
  if (p.source_place) {
    out_.warnings.push_back(
        Diagnostic{Severity::kWarning, place.file, place.line, place.column,
                   name + " was already set at " + p.source_place->text() + "; this one wins",
                   std::string(kOrigin)});
  }
  if (v == "keyboard") {
    p.source = "keyboard";
    p.implied = ChannelType::kKeyboard;
  } else if (v == "self") {  // a buffer pass reading its own previous frame
    p.source = "self";
    p.implied = ChannelType::kBuffer;
  } else if (is_builtin_source(v)) {
    const std::optional<ChannelType> type = builtin_channel_type(v);
    if (!type) return bad("unknown built-in", known_builtin_names());
    p.source = v;
    p.implied = *type;
  } else {
    std::string path = d.value;
    if (v.compare(0, 7, "file://") == 0) path.erase(0, 7);
    if (path.empty()) return bad("empty path", "\"file://texture.png\"");
    p.source = join_relative(place.file, path);
    std::error_code ec;
    const bool cube = p.source.find("{}") != std::string::npos || fs::is_directory(p.source, ec);
    const std::string ext = lower(fs::path(p.source).extension().string());
    const bool shader = ext == ".glsl" || ext == ".frag" || ext == ".fs";
    p.implied = cube                       ? ChannelType::kCubeMap
                : shader                   ? ChannelType::kBuffer  // a buffer drawn from that file
                : is_volume_path(p.source) ? ChannelType::kVolume  // the site's .bin volumes
                                           : media_type_of_path(p.source).value_or(
                                                 ChannelType::kTexture2D);
    if (Status s = confined(
            p.source, "iChannel" + std::to_string(d.channel) + " \"" + d.value + "\":", p.implied);
        !s) {
      return located_error(s.error().message, place.file, place.line, place.column,
                           s.error().message);
    }
  }
  p.source_place = place;
  return Status::success();
}

Status Loader::apply_option(const Directive& d, const Place& place) {
  PendingChannel& p = pending_[static_cast<size_t>(d.channel)];
  const std::string v = lower(d.value);
  const std::string name = "iChannel" + std::to_string(d.channel);
  const auto bad = [&](const std::string& what, const std::string& expected) {
    return bad_directive(d, place, what, expected);
  };
  const std::string option = lower(d.option);
  if (!p.first_option) p.first_option = place;
  if (option == "type") {
    const std::optional<ChannelType> type = parse_channel_type(v);
    if (!type) return bad("unknown type", "CubeMap, Texture, Volume, Video or Music");
    p.explicit_type = *type;
    p.type_place = place;
  } else if (option == "minfilter") {
    const std::optional<Filter> f = parse_filter(v);
    if (!f) {
      return bad("unknown filter", "Nearest, Linear or a MipMap filter such as LinearMipMapLinear");
    }
    p.min_filter = *f;
  } else if (option == "magfilter") {
    const std::optional<Filter> f = parse_filter(v);
    if (!f || *f == Filter::kMipmap) return bad("unknown filter", "Nearest or Linear");
    p.mag_filter = *f;
  } else if (option == "wrapmode") {
    const std::optional<Wrap> w = parse_wrap(v);
    if (!w) {  // MirroredRepeat and the like exist in WebGL but not in Shadertoy's sampler
      const bool mirror = v.find("mirror") != std::string::npos;
      return bad(mirror ? "unsupported wrap mode" : "unknown wrap mode", "Repeat or Clamp");
    }
    p.wrap = *w;
  } else if (option == "vflip") {
    const std::optional<bool> b = v == "true" || v == "false" ? parse_bool(v) : std::nullopt;
    if (!b) return bad("bad value", "true or false");
    p.vflip = *b;
  } else {
    out_.warnings.push_back(
        Diagnostic{Severity::kWarning, place.file, place.line, d.option_column,
                   "unknown option " + name + "::" + d.option +
                       " ignored (known: Type, MinFilter, MagFilter, WrapMode, VFlip)",
                   std::string(kOrigin)});
  }
  return Status::success();
}

Status Loader::build_spec(int index, PendingChannel& p) {
  const std::string name = "iChannel" + std::to_string(index);
  if (!p.source_place) {
    if (p.first_option) {
      out_.warnings.push_back(Diagnostic{
          Severity::kWarning, p.first_option->file, p.first_option->line, p.first_option->column,
          "options for " + name + " without an #" + name + " \"...\" line are ignored",
          std::string(kOrigin)});
    }
    return Status::success();
  }
  ChannelSpec& spec = out_.channels[static_cast<size_t>(index)];
  spec.source = p.source;
  spec.origin = p.source_place->text();
  spec.type = p.implied;
  if (p.explicit_type && *p.explicit_type != p.implied) {
    // A file path may be declared a cube map (or a 2D texture) whatever it looks like; a
    // built-in or the keyboard is what it is.
    const bool fixed_kind = p.implied == ChannelType::kKeyboard ||
                            *p.explicit_type == ChannelType::kKeyboard ||
                            is_builtin_source(p.source);
    if (fixed_kind) {
      return located_error("bad channel directive", p.type_place.file, p.type_place.line,
                           p.type_place.column,
                           name + "::Type " + to_string(*p.explicit_type) + " does not fit '" +
                               p.source + "' (a " + to_string(p.implied) + " input)");
    }
    spec.type = *p.explicit_type;
  }
  // MinFilter decides whether mipmaps are used: any *MipMap* value gives Filter::kMipmap
  // (which magnifies linearly; a MagFilter is then ignored). Without mipmaps Shadertoy's sampler
  // has one filter for both directions, so when MinFilter and MagFilter disagree between
  // Nearest and Linear, MagFilter wins: it is what shows when a texture is magnified, the usual
  // case for texel-exact lookups. A MagFilter alone: Nearest gives kNearest; Linear keeps the
  // type's default (mipmap, whose magnification is linear anyway).
  if (p.min_filter == Filter::kMipmap) {
    spec.filter = Filter::kMipmap;
  } else if (p.min_filter) {
    spec.filter = p.mag_filter ? *p.mag_filter : *p.min_filter;
  } else if (p.mag_filter == Filter::kNearest) {
    spec.filter = Filter::kNearest;
  }
  spec.wrap = p.wrap;
  spec.vflip = p.vflip;
  return Status::success();
}

Result<LoadedSource> Loader::finish(const std::string& main_file) {
  for (int i = 0; i < kChannelCount; ++i) {
    Status s = build_spec(i, pending_[static_cast<size_t>(i)]);
    if (!s.ok()) return std::move(s).error();
  }
  if (out_.code.empty()) {
    out_.code = "\n";
    out_.line_map.push(SourceLocation{main_file, 1});
  }
  return std::move(out_);
}

Result<LoadedSource> load(const std::string* text, const std::string& path,
                          const LoadOptions& options) {
  try {
    Loader loader(options);
    loader.set_root(path);
    std::string read;
    if (text == nullptr) {
      Result<std::string> r = read_text_file(path);
      if (!r.ok()) {
        Error e = make_error(ErrorKind::kInput, "cannot read " + path + ": " + r.error().message);
        e.diagnostics.push_back(Diagnostic{Severity::kError, path, 0, 0,
                                           "cannot read shader: " + r.error().message,
                                           std::string(kOrigin)});
        return e;
      }
      read = std::move(r).value();
      text = &read;
      loader.out().files.push_back(path);
    }
    Status s = loader.load_text(*text, path, 0);
    if (!s.ok()) return std::move(s).error();
    return loader.finish(path);
  } catch (const std::exception& e) {
    return make_error(ErrorKind::kInput, "cannot load " + path + ": " + e.what());
  }
}

}  // namespace

Result<LoadedSource> load_source(const std::string& path, const LoadOptions& options) {
  return load(nullptr, path, options);
}

// The virtual path is not read, so it is not listed in `files`; included files are.
Result<LoadedSource> load_source_from_string(const std::string& text,
                                             const std::string& virtual_path,
                                             const LoadOptions& options) {
  return load(&text, virtual_path, options);
}

}  // namespace toyrun
