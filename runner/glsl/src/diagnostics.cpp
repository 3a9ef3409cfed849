// Parsing glslang's and Mesa's info logs, mapping their lines to the user's files, and merging
// the two front ends' messages for one compile.
//
// A RawDiagnostic with source_string == -1 carries no location at all (a link error such as
// "ERROR: Linking fragment stage: ..." or Mesa's "error: fragment shader lacks `main'"); its
// line is 0 and it maps to no file. Every other raw message had a "S:L" location in the log.
#include "toyrun/diagnostics.hpp"

#include <cctype>
#include <optional>
#include <tuple>

namespace toyrun {
namespace {

constexpr int kNoLocation = -1;
constexpr const char* kPreludeFile = "<prelude>";

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

// Splits into lines without their '\n' (and a trailing '\r').
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// Reads a run of decimal digits at the front of `s` (consumed). nullopt when there is none.
std::optional<int> take_int(std::string_view& s) {
  size_t n = 0;
  long value = 0;
  while (n < s.size() && std::isdigit(static_cast<unsigned char>(s[n]))) {
    if (value < 100000000) value = value * 10 + (s[n] - '0');
    ++n;
  }
  if (n == 0) return std::nullopt;
  s.remove_prefix(n);
  return static_cast<int>(value);
}

bool take(std::string_view& s, std::string_view token) {
  if (!starts_with(s, token)) return false;
  s.remove_prefix(token.size());
  return true;
}

// glslang: "<string>:<line>: " or, with EShMsgDisplayErrorColumn, "<string>:<line>:<col>: ".
// <string> is a source-string number (or a name, when names were given to setStringsWithNames).
bool take_glslang_location(std::string_view& s, RawDiagnostic& d) {
  std::string_view rest = s;
  size_t colon = rest.find(':');
  if (colon == 0 || colon == std::string_view::npos) return false;
  std::string_view source = rest.substr(0, colon);
  for (char c : source) {
    if (std::isspace(static_cast<unsigned char>(c))) return false;
  }
  rest.remove_prefix(colon + 1);
  std::optional<int> line = take_int(rest);
  if (!line || !take(rest, ":")) return false;
  std::string_view after_line = rest;
  std::optional<int> column = take_int(rest);
  if (column && take(rest, ":")) {
    d.column = *column;
  } else {
    rest = after_line;
  }
  std::string_view number = source;
  d.source_string = take_int(number).value_or(0);
  d.line = *line;
  s = rest;
  return true;
}

// "3 compilation errors.  No code generated." and the like.
bool is_glslang_summary(std::string_view message) {
  std::string_view rest = message;
  if (!take_int(rest)) return false;
  rest = trim(rest);
  return starts_with(rest, "compilation error") || starts_with(rest, "compilation warning");
}

// The quoted token a message names: 'hxx' (glslang) or `hxx' (Mesa). Empty when none.
std::string_view first_quoted_token(std::string_view message) {
  for (size_t i = 0; i < message.size(); ++i) {
    if (message[i] != '\'' && message[i] != '`') continue;
    size_t end = message.find('\'', i + 1);
    if (end == std::string_view::npos) return {};
    std::string_view token = message.substr(i + 1, end - i - 1);
    if (!trim(token).empty()) return trim(token);
    i = end;  // an empty token ('' in glslang) names nothing; look further
  }
  return {};
}

bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// 1-based column of `token` in `line`, preferring an occurrence that is a whole word when the
// token is an identifier. 0 when absent.
int find_token_column(std::string_view line, std::string_view token) {
  if (token.empty()) return 0;
  bool word = is_ident_char(token.front()) && is_ident_char(token.back());
  size_t first = std::string_view::npos;
  for (size_t pos = line.find(token); pos != std::string_view::npos;
       pos = line.find(token, pos + 1)) {
    if (first == std::string_view::npos) first = pos;
    if (!word) break;
    bool left_ok = pos == 0 || !is_ident_char(line[pos - 1]);
    size_t end = pos + token.size();
    bool right_ok = end >= line.size() || !is_ident_char(line[end]);
    if (left_ok && right_ok) return static_cast<int>(pos) + 1;
  }
  return first == std::string_view::npos ? 0 : static_cast<int>(first) + 1;
}

Severity severity_from_word(std::string_view word) {
  if (word == "warning") return Severity::kWarning;
  if (word == "note" || word == "info") return Severity::kNote;
  return Severity::kError;
}

// Mesa: "error: ", "warning: ", "preprocessor error: ", "preprocessor warning: ".
bool take_mesa_severity(std::string_view& s, Severity& severity) {
  static constexpr std::string_view kWords[] = {"preprocessor error", "preprocessor warning",
                                                "error", "warning", "note"};
  for (std::string_view word : kWords) {
    std::string_view rest = s;
    if (take(rest, word) && take(rest, ":")) {
      size_t space = word.rfind(' ');
      severity =
          severity_from_word(space == std::string_view::npos ? word : word.substr(space + 1));
      s = rest;
      return true;
    }
  }
  return false;
}

// Mesa: "<string>:<line>(<col>): ".
bool take_mesa_location(std::string_view& s, RawDiagnostic& d) {
  std::string_view rest = s;
  std::optional<int> source = take_int(rest);
  if (!source || !take(rest, ":")) return false;
  std::optional<int> line = take_int(rest);
  if (!line || !take(rest, "(")) return false;
  std::optional<int> column = take_int(rest);
  if (!column || !take(rest, "):")) return false;
  d.source_string = *source;
  d.line = *line;
  d.column = *column;
  s = trim(rest);
  return true;
}

using DiagnosticKey = std::tuple<Severity, std::string_view, int, std::string_view>;

DiagnosticKey key_of(const Diagnostic& d) { return {d.severity, d.file, d.line, d.message}; }

}  // namespace

std::vector<RawDiagnostic> parse_glslang_log(std::string_view log) {
  static constexpr std::pair<std::string_view, Severity> kPrefixes[] = {
      {"INTERNAL ERROR: ", Severity::kError},
      {"UNIMPLEMENTED: ", Severity::kError},
      {"ERROR: ", Severity::kError},
      {"WARNING: ", Severity::kWarning},
      {"NOTE: ", Severity::kNote},
  };
  std::vector<RawDiagnostic> out;
  bool continues_dropped = false;  // the last prefixed line was skipped (a summary)
  for (std::string_view line : split_lines(log)) {
    std::string_view rest = trim(line);
    RawDiagnostic d;
    bool matched = false;
    for (const auto& [prefix, severity] : kPrefixes) {
      if (take(rest, prefix)) {
        d.severity = severity;
        matched = true;
        break;
      }
    }
    if (!matched) {
      // An indented line continues the previous message ("No function definition (body)
      // found: \n    mainImage(vf4;vf2;"); anything else (blank lines, a file name echoed by
      // the validator) is not a diagnostic.
      bool indented = !line.empty() && std::isspace(static_cast<unsigned char>(line.front()));
      if (indented && !rest.empty() && !out.empty() && !continues_dropped) {
        out.back().message += ' ';
        out.back().message += rest;
      }
      continue;
    }
    continues_dropped = false;
    if (!take_glslang_location(rest, d)) {
      d.source_string = kNoLocation;
      if (is_glslang_summary(trim(rest))) {
        continues_dropped = true;
        continue;
      }
    }
    d.message = std::string(trim(rest));
    // "'' : compilation terminated" only says glslang stopped after the previous error.
    if (d.message.empty() || d.message == "'' : compilation terminated") {
      continues_dropped = true;
      continue;
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<RawDiagnostic> parse_mesa_log(std::string_view log) {
  std::vector<RawDiagnostic> out;
  for (std::string_view line : split_lines(log)) {
    std::string_view rest = trim(line);
    if (rest.empty()) continue;
    RawDiagnostic d;
    if (!take_mesa_location(rest, d)) d.source_string = kNoLocation;
    if (!take_mesa_severity(rest, d.severity)) {
      // Not in Mesa's form: kept whole as a note, never dropped.
      d = RawDiagnostic{Severity::kNote, kNoLocation, 0, 0, std::string(trim(line))};
      out.push_back(std::move(d));
      continue;
    }
    d.message = std::string(trim(rest));
    if (d.message.empty()) continue;
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<RawDiagnostic> parse_nvidia_log(std::string_view log) {
  std::vector<RawDiagnostic> out;
  for (std::string_view line : split_lines(log)) {
    std::string_view rest = trim(line);
    if (rest.empty()) continue;
    // "<string>(<line>) : error C1008: undefined variable \"x\"".
    RawDiagnostic d;
    std::string_view s = rest;
    std::optional<int> source = take_int(s);
    std::optional<int> at;
    if (source && take(s, "(") && (at = take_int(s)) && take(s, ")") && take(s, " : ")) {
      Severity severity = Severity::kNote;
      bool known = false;
      for (std::string_view word : {"error", "warning", "note"}) {
        if (take(s, word)) {
          severity = severity_from_word(word);
          known = true;
          break;
        }
      }
      if (known) {
        std::string_view code = s;
        size_t colon = code.find(':');
        if (colon != std::string_view::npos) s = code.substr(colon + 1);
        d = RawDiagnostic{severity, *source, *at, 0, std::string(trim(s))};
        out.push_back(std::move(d));
        continue;
      }
    }
    out.push_back(RawDiagnostic{Severity::kNote, kNoLocation, 0, 0, std::string(rest)});
  }
  return out;
}

std::vector<RawDiagnostic> parse_driver_log(std::string_view vendor, std::string_view log) {
  if (vendor.find("NVIDIA") != std::string_view::npos) return parse_nvidia_log(log);
  return parse_mesa_log(log);
}

std::vector<Diagnostic> map_diagnostics(const std::vector<RawDiagnostic>& raw, const LineMap& map,
                                        std::string_view expanded_code, std::string_view origin) {
  std::vector<std::string_view> code_lines = split_lines(expanded_code);
  std::vector<Diagnostic> out;
  out.reserve(raw.size());
  for (const RawDiagnostic& r : raw) {
    Diagnostic d;
    d.severity = r.severity;
    d.message = std::string(trim(r.message));
    d.origin = std::string(origin);
    d.column = r.column;
    if (r.source_string == kNoLocation) {
      out.push_back(std::move(d));
      continue;
    }
    const SourceLocation* loc = r.line > 0 ? map.lookup(r.line) : nullptr;
    if (loc == nullptr) {
      d.file = kPreludeFile;
      d.line = r.line;
      out.push_back(std::move(d));
      continue;
    }
    d.file = loc->file;
    d.line = loc->line;
    if (d.column == 0 && r.line <= static_cast<int>(code_lines.size())) {
      d.column = find_token_column(code_lines[r.line - 1], first_quoted_token(d.message));
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<Diagnostic> merge_diagnostics(std::vector<Diagnostic> glslang,
                                          std::vector<Diagnostic> driver) {
  std::vector<Diagnostic> out;
  out.reserve(glslang.size() + driver.size());
  auto seen = [&out](const Diagnostic& d) {
    for (const Diagnostic& o : out) {
      if (key_of(o) == key_of(d)) return true;
    }
    return false;
  };
  for (Diagnostic& d : glslang) {
    if (!seen(d)) out.push_back(std::move(d));
  }
  const size_t glslang_count = out.size();
  for (Diagnostic& d : driver) {
    bool covered = false;
    if (d.line > 0) {
      for (size_t i = 0; i < glslang_count; ++i) {
        Diagnostic& g = out[i];
        if (g.line != d.line || g.file != d.file) continue;
        covered = true;
        if (g.column == 0 && d.column > 0) g.column = d.column;
      }
    }
    if (covered || seen(d)) continue;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace toyrun
