#include "toyrun/preprocess.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <set>
#include <string_view>
#include <vector>

#include "toyrun/glsl_scan.hpp"
#include "toyrun/glslang_parse.hpp"

namespace toyrun {
namespace {

constexpr int kEsVersion = 300;

// The offset of 1-based line `line` of `text` (its size when the text has fewer lines).
size_t line_offset(std::string_view text, int line) {
  size_t at = 0;
  for (int l = 1; l < line && at < text.size(); ++l) {
    const size_t nl = text.find('\n', at);
    if (nl == std::string_view::npos) return text.size();
    at = nl + 1;
  }
  return at;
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
std::string with_empty_arguments_named(const std::string& text, const UserStart& start) {
  if (!start.after_prelude()) return {};
  const size_t user = start.line_directive() - 1;  // the newline before `#line 1`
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

// Takes out the line the placeholder's #define left (blank in the output) before `#line 1`, the
// line before user line 1 (`start` is the unexpanded text's: the placeholder's line is one more).
bool drop_placeholder_line(std::string& expanded, const UserStart& start) {
  if (start.line < 2) return false;
  const size_t begin = line_offset(expanded, start.line - 1);
  const size_t user = expanded.find('\n', begin);  // the newline before `#line 1`
  if (user == std::string::npos) return false;
  if (expanded.find_first_not_of(" \t", begin) != user) return false;  // not blank
  expanded.erase(begin, user + 1 - begin);
  return true;
}

// Whether the line before user line 1 of `text` is still the prelude's `#line 1`.
bool keeps_line_directive(std::string_view text, const UserStart& start) {
  const size_t at = line_offset(text, start.line - 1);
  return text.substr(at, kUserLineDirective.size()) == kUserLineDirective;
}

}  // namespace

MacroExpansion expand_macros(const std::string& wrapped_text, const UserStart& start) {
  MacroExpansion out;
  out.text = wrapped_text;
  out.user = start;
  if (!has_define(std::string_view(wrapped_text).substr(start.offset))) return out;
  std::string expanded;
  if (!run_preprocessor(wrapped_text, expanded, out.problem)) {
    const std::string named = with_empty_arguments_named(wrapped_text, start);
    std::string ignored;
    expanded.clear();
    if (named.empty() || !run_preprocessor(named, expanded, ignored) ||
        !drop_placeholder_line(expanded, start)) {
      return out;
    }
    out.problem.clear();
  }
  // The prelude's `#line 1` must survive, on its line (the user's region starts on the same line
  // of the expanded text); glslang keeps it, as it keeps every line's number.
  if (start.after_prelude() && !keeps_line_directive(expanded, start)) {
    out.problem = "glslang's preprocessor dropped the prelude's #line 1";
    return out;
  }
  out.user = {line_offset(expanded, start.line), start.line};
  out.text = std::move(expanded);
  out.expanded = true;
  return out;
}

}  // namespace toyrun
