// A GLSL ES token scanner with just enough of a preprocessor for source rewrites that must keep
// every token where it is. It skips comments, reads directives, evaluates #if/#ifdef/#elif
// (so that code in a branch the compiler skips is marked inactive) and records the macros defined,
// so that a rewrite can tell an identifier that a macro replaces from one the compiler sees.
// Macros are not expanded in the token stream: tokens are the text as written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace toyrun::glsl {

enum class TokenKind { kIdentifier, kNumber, kPunct };

struct Token {
  TokenKind kind = TokenKind::kPunct;
  size_t offset = 0;  // into the scanned text
  size_t length = 0;
  int line = 1;        // physical line, 1-based
  int column = 1;      // 1-based, in bytes
  bool active = true;  // false inside a branch of #if/#ifdef/#elif/#else the compiler skips
  int macro = -1;      // identifiers: the MacroDef this name means here (index), -1 if none
};

struct MacroDef {
  std::string name;
  bool function_like = false;
  std::vector<std::string> params;
  std::vector<Token> body;  // the replacement list, as tokens of the scanned text
  size_t offset = 0;        // of the #define's '#': where the definition starts to hold
  // The replacement list has more { than } (or fewer), or names a macro that does: code using it
  // has braces the token stream does not show.
  bool unbalanced_braces = false;
};

struct Directive {
  std::string name;  // "define", "if", "line", ... (empty for a lone '#')
  int line = 1;
  size_t offset = 0;  // of the '#'
  bool active = true;
};

struct Scan {
  std::vector<Token> tokens;  // every token outside comments and directives, in order
  std::vector<MacroDef> macros;
  std::vector<Directive> directives;
  bool conditionals_ok = true;  // every #if/#elif condition could be evaluated
  std::string problem;          // why not, when !conditionals_ok
};

// Scans the whole of `text` (a complete shader: the prelude's #defines count). The predefined
// macros of an ES 3.00 fragment shader (GL_ES, __VERSION__, GL_FRAGMENT_PRECISION_HIGH) are known.
Scan scan(std::string_view text);

inline std::string_view token_text(std::string_view text, const Token& t) {
  return text.substr(t.offset, t.length);
}

// Whether `text` declares or defines a function `return_type name(` in code the compiler sees
// (comments and inactive #if branches do not count): how a shader file says it is a Cube A pass
// (void mainCubemap) or a Sound pass (vec2 mainSound).
bool declares_function(std::string_view text, std::string_view return_type, std::string_view name);

// Whether code the compiler sees uses `word` (an identifier or keyword token outside comments
// and inactive #if branches, or in the replacement list of a macro defined there): whether a
// pass can `discard`, for example.
bool uses_word(std::string_view text, std::string_view word);

// GLSL ES 3.00 keywords that name a type: float, vec3, mat2x3, sampler2D, ...
bool is_builtin_type(std::string_view word);
// Opaque types (samplers): their precision is left alone by the rewrite.
bool is_opaque_type(std::string_view word);
// Any GLSL ES 3.00 keyword or reserved word (types included).
bool is_keyword(std::string_view word);

}  // namespace toyrun::glsl
