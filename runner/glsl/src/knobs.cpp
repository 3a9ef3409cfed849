#include "toyrun/knobs.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace toyrun {
namespace {

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// Removes a trailing `// ...` or `/* ... */` comment.
std::string strip_comment(const std::string& s) {
  size_t c = std::min(s.find("//"), s.find("/*"));
  return trim(c == std::string::npos ? s : s.substr(0, c));
}

// "#  define NAME rest" -> ("define", "NAME rest"); not a directive: empty keyword.
std::pair<std::string, std::string> directive(const std::string& line) {
  std::string t = trim(line);
  if (t.empty() || t[0] != '#') return {};
  t = trim(t.substr(1));
  size_t i = 0;
  while (i < t.size() && std::isalpha(static_cast<unsigned char>(t[i]))) ++i;
  return {t.substr(0, i), trim(t.substr(i))};
}

std::pair<std::string, std::string> split_name(const std::string& rest) {
  size_t i = 0;
  while (i < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[i])) || rest[i] == '_')) {
    ++i;
  }
  return {rest.substr(0, i), strip_comment(rest.substr(i))};
}

bool is_comment_or_blank(const std::string& line) {
  std::string t = trim(line);
  return t.empty() || t.rfind("//", 0) == 0;
}

void classify(Knob& k) {
  std::string v = k.value;
  if (!v.empty() && (v.back() == 'f' || v.back() == 'F') && v.size() > 1) v.pop_back();
  if (v.empty()) return;
  char* end = nullptr;
  std::strtod(v.c_str(), &end);
  k.numeric = end && *end == '\0' && std::isfinite(std::strtod(v.c_str(), nullptr));
  k.integer = k.numeric && v.find_first_of(".eE") == std::string::npos;
}

}  // namespace

std::vector<Knob> find_knobs(const std::string& code, const LineMap* line_map) {
  std::vector<std::string> lines;
  std::istringstream in(code);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<Knob> knobs;
  for (size_t i = 0; i < lines.size(); ++i) {
    auto [kw, rest] = directive(lines[i]);
    if (kw != "ifndef") continue;
    std::string name = split_name(rest).first;
    size_t j = i + 1;
    while (j < lines.size() && is_comment_or_blank(lines[j])) ++j;
    if (j >= lines.size()) break;
    auto [kw2, rest2] = directive(lines[j]);
    auto [name2, value] = split_name(rest2);
    if (kw2 != "define" || name2 != name || name.empty()) continue;
    // A function-like macro (NAME(x)) is not a knob.
    if (!rest2.empty() && rest2.size() > name2.size() && rest2[name2.size()] == '(') continue;
    bool seen =
        std::any_of(knobs.begin(), knobs.end(), [&](const Knob& k) { return k.name == name; });
    if (seen) continue;
    Knob k;
    k.name = name;
    k.value = value;
    classify(k);
    int line = static_cast<int>(j) + 1;
    const SourceLocation* loc = line_map ? line_map->lookup(line) : nullptr;
    k.where = loc ? *loc : SourceLocation{"", line};
    knobs.push_back(std::move(k));
  }
  return knobs;
}

std::vector<Knob> find_knobs(const LoadedSource& source) {
  return find_knobs(source.code, &source.line_map);
}

std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> parts;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(trim(cur));
  return parts;
}

Result<std::vector<Define>> parse_define_list(const std::string& text) {
  std::vector<Define> out;
  if (trim(text).empty()) return out;
  for (const std::string& part : split_top_level(text)) {
    auto d = parse_define(part);
    if (!d) return std::move(d).error();
    out.push_back(*d);
  }
  return out;
}

void set_define(std::vector<Define>& defines, const Define& d) {
  for (Define& e : defines) {
    if (e.name == d.name) {
      e.value = d.value;
      return;
    }
  }
  defines.push_back(d);
}

}  // namespace toyrun
