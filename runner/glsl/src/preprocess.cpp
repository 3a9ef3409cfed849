#include "toyrun/preprocess.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <set>
#include <string_view>
#include <vector>

#include "toyrun/glslang_parse.hpp"
#include "toyrun/glsl_scan.hpp"

namespace toyrun {
namespace {

constexpr int kEsVersion = 300;

constexpr std::string_view kUserStart = "\n#line 1\n";

// The user's region: after the prelude's `#line 1`, or all of a text without one.
std::string_view user_region(const std::string& text) {
  const size_t at = text.find(kUserStart);
  return at == std::string::npos ? std::string_view(text)
                                 : std::string_view(text).substr(at + kUserStart.size());
}

// Whether `code` has a line whose first token is `#` followed by `define` (spaces allowed;
// a comment or a string of the word elsewhere costs one needless preprocessing, nothing more).
bool has_define(std::string_view code) {
  for (size_t at = code.find("define"); at != std::string_view::npos;
       at = code.find("define", at + 1)) {
    size_t i = at;
    while (i > 0 && (code[i - 1] == ' ' || code[i - 1] == '\t')) --i;
    if (i == 0 || code[i - 1] != '#') continue;
    --i;
    while (i > 0 && (code[i - 1] == ' ' || code[i - 1] == '\t')) --i;
    if (i == 0 || code[i - 1] == '\n') return true;
  }
  return false;
}

// glslang's preprocessor on `text`: true with the output, or false with its first message.
bool run_preprocessor(const std::string& text, std::string& output, std::string& problem) {
  ensure_glslang_initialised();
  glslang::TShader shader(EShLangFragment);
  const char* chars = text.c_str();
  const int length = static_cast<int>(text.size());
  shader.setStringsWithLengths(&chars, &length, 1);
  glslang::TShader::ForbidIncluder includer;  // toyrun resolved #include when it read the files
  if (shader.preprocess(GetDefaultResources(), kEsVersion, EEsProfile,
                        /*forceDefaultVersionAndProfile=*/false,
                        /*forwardCompatible=*/false, EShMsgOnlyPreprocessor, &output, includer)) {
    return true;
  }
  problem = "glslang's preprocessor failed";
  if (const char* log = shader.getInfoLog(); log != nullptr && *log != '\0') {
    std::string first(log);
    first.resize(std::min(first.find('\n'), first.size()));
    problem += ": " + first;
  }
  return false;
}

constexpr std::string_view kEmptyArgument = "toyrun_empty_argument";

// glslang refuses an empty argument to a one-parameter macro (`F()`: "Too few args in Macro");
// ANGLE, glcpp and C take it. The text with such calls given an argument that expands to nothing,
// `F(toyrun_empty_argument)`, and that macro defined on a line of its own right before the
// prelude's `#line 1` (so the user's lines keep their numbers; the line is taken out of the
// output again). Empty when there is no such call or no `#line 1`.
std::string with_empty_arguments_named(const std::string& text) {
  const size_t user = text.find(kUserStart);
  if (user == std::string::npos) return {};
  const glsl::Scan scan = glsl::scan(text);
  std::set<std::string_view> one_parameter;
  for (const glsl::MacroDef& m : scan.macros) {
    if (m.function_like && m.params.size() == 1) one_parameter.insert(m.name);
  }
  if (one_parameter.empty()) return {};
  std::vector<size_t> inserts;  // offsets of the ')' of an empty call
  auto find_calls = [&](const std::vector<glsl::Token>& tokens) {
    for (size_t i = 0; i + 2 < tokens.size(); ++i) {
      if (tokens[i].kind == glsl::TokenKind::kIdentifier &&
          one_parameter.count(glsl::token_text(text, tokens[i])) &&
          glsl::token_text(text, tokens[i + 1]) == "(" &&
          glsl::token_text(text, tokens[i + 2]) == ")") {
        inserts.push_back(tokens[i + 2].offset);
      }
    }
  };
  find_calls(scan.tokens);
  for (const glsl::MacroDef& m : scan.macros) find_calls(m.body);
  if (inserts.empty()) return {};
  std::sort(inserts.begin(), inserts.end());
  std::string out = text.substr(0, user + 1) + "#define " + std::string(kEmptyArgument) + "\n";
  size_t from = user + 1;
  for (size_t at : inserts) {
    if (at < from) continue;
    out.append(text, from, at - from);
    out += kEmptyArgument;
    from = at;
  }
  out.append(text, from, std::string::npos);
  return out;
}

// Takes out the line the placeholder's #define left (blank in the output) before `#line 1`.
bool drop_placeholder_line(std::string& expanded) {
  const size_t user = expanded.find(kUserStart);
  if (user == std::string::npos) return false;
  size_t begin = expanded.rfind('\n', user - 1);
  begin = begin == std::string::npos ? 0 : begin + 1;
  if (expanded.find_first_not_of(" \t", begin) != user) return false;  // not blank
  expanded.erase(begin, user + 1 - begin);
  return true;
}

}  // namespace

MacroExpansion expand_macros(const std::string& wrapped_text) {
  MacroExpansion out;
  out.text = wrapped_text;
  if (!has_define(user_region(wrapped_text))) return out;
  std::string expanded;
  if (!run_preprocessor(wrapped_text, expanded, out.problem)) {
    const std::string named = with_empty_arguments_named(wrapped_text);
    std::string ignored;
    expanded.clear();
    if (named.empty() || !run_preprocessor(named, expanded, ignored) ||
        !drop_placeholder_line(expanded)) {
      return out;
    }
    out.problem.clear();
  }
  // The prelude's `#line 1` must survive (the rewrite and the stages after it find the user's
  // region by it); glslang keeps it, as it keeps every line's number.
  if (user_region(wrapped_text).size() != wrapped_text.size() &&
      user_region(expanded).size() == expanded.size()) {
    out.problem = "glslang's preprocessor dropped the prelude's #line 1";
    return out;
  }
  out.text = std::move(expanded);
  out.expanded = true;
  return out;
}

}  // namespace toyrun
