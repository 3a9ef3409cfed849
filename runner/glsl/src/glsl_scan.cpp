#include "toyrun/glsl_scan.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "glsl_scan_eval.hpp"

namespace toyrun::glsl {
namespace {

constexpr std::array<std::string_view, 37> kBuiltinTypes = {
    "void", "bool", "int", "uint", "float", "vec2", "vec3", "vec4", "bvec2", "bvec3", "bvec4",
    "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4", "mat2", "mat3", "mat4", "mat2x2",
    "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4",
    // opaque, kept apart below
    "sampler2D", "sampler3D", "samplerCube", "sampler2DShadow", "samplerCubeShadow",
    "sampler2DArray", "sampler2DArrayShadow", "isampler2D"};

constexpr std::array<std::string_view, 8> kMoreOpaque = {
    "isampler3D", "isamplerCube", "isampler2DArray", "usampler2D",
    "usampler3D", "usamplerCube", "usampler2DArray", "samplerExternalOES"};

constexpr std::array<std::string_view, 60> kOtherKeywords = {
    "const",     "uniform",       "layout",   "centroid",  "flat",       "smooth",
    "break",     "continue",      "do",       "for",       "while",      "switch",
    "case",      "default",       "if",       "else",      "in",         "out",
    "inout",     "true",          "false",    "invariant", "discard",    "return",
    "lowp",      "mediump",       "highp",    "precision", "struct",     "attribute",
    "varying",   "coherent",      "volatile", "restrict",  "readonly",   "writeonly",
    "resource",  "noperspective", "patch",    "sample",    "subroutine", "common",
    "partition", "active",        "asm",      "class",     "union",      "enum",
    "typedef",   "template",      "this",     "goto",      "inline",     "noinline",
    "public",    "static",        "extern",   "external",  "interface",  "buffer"};

// The length of the token starting at `pos` (a non-space character).
size_t lex_length(std::string_view s, size_t pos, TokenKind* kind) {
  const char c = s[pos];
  size_t end = pos + 1;
  if (is_ident_start(c)) {
    while (end < s.size() && is_ident_char(s[end])) ++end;
    *kind = TokenKind::kIdentifier;
    return end - pos;
  }
  if (is_digit(c) || (c == '.' && pos + 1 < s.size() && is_digit(s[pos + 1]))) {
    const bool hex = c == '0' && end < s.size() && (s[end] == 'x' || s[end] == 'X');
    while (end < s.size()) {
      char d = s[end];
      if (is_ident_char(d) || d == '.') {
        ++end;
      } else if ((d == '+' || d == '-') && !hex && (s[end - 1] == 'e' || s[end - 1] == 'E')) {
        ++end;
      } else {
        break;
      }
    }
    *kind = TokenKind::kNumber;
    return end - pos;
  }
  *kind = TokenKind::kPunct;
  const char n = pos + 1 < s.size() ? s[pos + 1] : '\0';
  switch (c) {
    case '<':
    case '>':  // << <<= <= >> >>= >=
      if (n == c) return pos + 2 < s.size() && s[pos + 2] == '=' ? 3 : 2;
      return n == '=' ? 2 : 1;
    case '+':
    case '-':
    case '&':
    case '|':
    case '^':  // ++ += -- -= && &= || |= ^^ ^=
      return n == c || n == '=' ? 2 : 1;
    case '*':
    case '/':
    case '%':
    case '!':
    case '=':
      return n == '=' ? 2 : 1;
    case '#':
      return n == '#' ? 2 : 1;
    default:
      return 1;
  }
}

// --- the scanner --------------------------------------------------------------------------------

class Scanner {
 public:
  explicit Scanner(std::string_view text) : s_(text) {}

  Scan run() {
    bool line_start = true;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '\n') {
        new_line(pos_ + 1);
        ++pos_;
        line_start = true;
        continue;
      }
      if (skip_space_or_comment()) continue;
      if (c == '#' && line_start) {
        directive();
        line_start = true;
        continue;
      }
      line_start = false;
      Token t = lex();
      t.active = active();
      if (t.kind == TokenKind::kIdentifier) t.macro = lookup(token_text(s_, t));
      out_.tokens.push_back(t);
    }
    mark_unbalanced();
    return std::move(out_);
  }

 private:
  struct Conditional {
    bool parent_active;
    bool taken;   // a branch of this #if was taken
    bool active;  // the current branch
  };

  bool active() const { return conds_.empty() || conds_.back().active; }

  int lookup(std::string_view name) const {
    auto it = defined_.find(name);
    return it == defined_.end() ? -1 : it->second;
  }

  void new_line(size_t start) {
    ++line_;
    line_begin_ = start;
  }

  // Whitespace other than a newline, a backslash-newline, or a comment. Returns whether it
  // skipped anything.
  bool skip_space_or_comment() {
    const char c = s_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
      return true;
    }
    if (c == '\\' && pos_ + 1 < s_.size() &&
        (s_[pos_ + 1] == '\n' ||
         (s_[pos_ + 1] == '\r' && pos_ + 2 < s_.size() && s_[pos_ + 2] == '\n'))) {
      pos_ += s_[pos_ + 1] == '\n' ? 2 : 3;
      new_line(pos_);
      return true;
    }
    if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
      while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      return true;
    }
    if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {
      pos_ += 2;
      while (pos_ < s_.size() &&
             !(s_[pos_] == '*' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/')) {
        if (s_[pos_] == '\n') new_line(pos_ + 1);
        ++pos_;
      }
      pos_ = std::min(s_.size(), pos_ + 2);
      return true;
    }
    return false;
  }

  Token lex() {
    Token t;
    t.offset = pos_;
    t.line = line_;
    t.column = static_cast<int>(pos_ - line_begin_) + 1;
    t.length = lex_length(s_, pos_, &t.kind);
    pos_ += t.length;
    return t;
  }

  void directive() {
    Directive d;
    d.offset = pos_;
    d.line = line_;
    d.active = active();
    ++pos_;  // '#'
    std::vector<Token> tokens;
    while (pos_ < s_.size() && s_[pos_] != '\n') {
      if (skip_space_or_comment()) continue;
      tokens.push_back(lex());
    }
    if (!tokens.empty()) d.name = std::string(token_text(s_, tokens[0]));
    out_.directives.push_back(d);
    std::vector<Token> rest(tokens.begin() + (tokens.empty() ? 0 : 1), tokens.end());
    const std::string& n = d.name;
    if (n == "if" || n == "ifdef" || n == "ifndef") {
      if (!active()) {
        conds_.push_back({false, true, false});
        return;
      }
      bool value = false;
      if (n == "if") {
        value = condition(rest);
      } else if (rest.empty()) {
        fail("#" + n + " without a name");
      } else {
        bool defined = lookup(token_text(s_, rest[0])) >= 0 || predefined(rest[0]);
        value = n == "ifdef" ? defined : !defined;
      }
      conds_.push_back({true, value, value});
    } else if (n == "elif") {
      if (conds_.empty()) return fail("#elif without #if");
      Conditional& c = conds_.back();
      if (c.parent_active && !c.taken) {
        c.active = condition(rest);
        c.taken = c.active;
      } else {
        c.active = false;
      }
    } else if (n == "else") {
      if (conds_.empty()) return fail("#else without #if");
      Conditional& c = conds_.back();
      c.active = c.parent_active && !c.taken;
      c.taken = true;
    } else if (n == "endif") {
      if (conds_.empty()) return fail("#endif without #if");
      conds_.pop_back();
    } else if (n == "define" && active() && !rest.empty()) {
      define(rest, d.offset);
    } else if (n == "undef" && active() && !rest.empty()) {
      auto it = defined_.find(token_text(s_, rest[0]));
      if (it != defined_.end()) defined_.erase(it);
    }
  }

  bool predefined(const Token& t) const {
    std::string_view n = token_text(s_, t);
    return n == "GL_ES" || n == "__VERSION__" || n == "GL_FRAGMENT_PRECISION_HIGH" ||
           n == "__LINE__" || n == "__FILE__";
  }

  void define(const std::vector<Token>& rest, size_t directive_offset) {
    MacroDef m;
    m.name = std::string(token_text(s_, rest[0]));
    m.offset = directive_offset;
    size_t i = 1;
    // Function-like when '(' follows the name with no space.
    if (rest.size() > 1 && token_text(s_, rest[1]) == "(" &&
        rest[1].offset == rest[0].offset + rest[0].length) {
      m.function_like = true;
      for (i = 2; i < rest.size() && token_text(s_, rest[i]) != ")"; ++i) {
        if (token_text(s_, rest[i]) != ",") m.params.emplace_back(token_text(s_, rest[i]));
      }
      ++i;
    }
    for (; i < rest.size(); ++i) {
      Token b = rest[i];
      if (b.kind == TokenKind::kIdentifier) b.macro = lookup(token_text(s_, b));
      m.body.push_back(b);
    }
    out_.macros.push_back(std::move(m));
    defined_[out_.macros.back().name] = static_cast<int>(out_.macros.size() - 1);
  }

  bool condition(const std::vector<Token>& tokens) {
    auto v = evaluate_condition(defined_, out_.macros, s_, line_, tokens);
    if (!v) {
      fail("line " + std::to_string(line_) + ": cannot evaluate the #if condition");
      return false;
    }
    return *v != 0;
  }

  void fail(const std::string& why) {
    if (out_.conditionals_ok) out_.problem = why;
    out_.conditionals_ok = false;
  }

  // MacroDef::unbalanced_braces: a replacement with unbalanced braces makes every macro naming
  // it (any of its definitions) unbalanced too, and so on. Spread backwards from the macros that
  // are unbalanced themselves, each name once: linear in the replacement lists, without
  // recursion (a chain of thousands of macros naming each other must not cost more).
  void mark_unbalanced() {
    std::vector<MacroDef>& ms = out_.macros;
    std::unordered_map<std::string_view, std::vector<int>> named_by;  // name -> macros naming it
    std::vector<std::string_view> todo;                               // names now unbalanced
    for (size_t i = 0; i < ms.size(); ++i) {
      int depth = 0;
      for (const Token& b : ms[i].body) {
        std::string_view t = token_text(s_, b);
        depth += t == "{" ? 1 : t == "}" ? -1 : 0;
        if (b.kind != TokenKind::kIdentifier) continue;
        std::vector<int>& namers = named_by[t];
        if (namers.empty() || namers.back() != static_cast<int>(i)) {
          namers.push_back(static_cast<int>(i));
        }
      }
      if (depth != 0) {
        ms[i].unbalanced_braces = true;
        todo.push_back(ms[i].name);
      }
    }
    std::set<std::string_view> done;
    while (!todo.empty()) {
      std::string_view name = todo.back();
      todo.pop_back();
      if (!done.insert(name).second) continue;
      auto it = named_by.find(name);
      if (it == named_by.end()) continue;
      for (int i : it->second) {
        ms[i].unbalanced_braces = true;
        todo.push_back(ms[i].name);
      }
    }
  }

  std::string_view s_;
  size_t pos_ = 0;
  int line_ = 1;
  size_t line_begin_ = 0;
  std::vector<Conditional> conds_;
  std::map<std::string, int, std::less<>> defined_;
  Scan out_;
};

}  // namespace

Scan scan(std::string_view text) { return Scanner(text).run(); }

bool declares_function(std::string_view text, std::string_view return_type, std::string_view name) {
  const Scan s = scan(text);
  const std::vector<Token>& t = s.tokens;
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    if (t[i].active && token_text(text, t[i]) == return_type &&
        token_text(text, t[i + 1]) == name && token_text(text, t[i + 2]) == "(") {
      return true;
    }
  }
  return false;
}

bool uses_word(std::string_view text, std::string_view word) {
  const Scan s = scan(text);
  auto is_word = [&](const Token& t) {
    return t.kind == TokenKind::kIdentifier && token_text(text, t) == word;
  };
  for (const Token& t : s.tokens) {
    if (t.active && is_word(t)) return true;
  }
  for (const MacroDef& m : s.macros) {
    for (const Token& t : m.body) {
      if (is_word(t)) return true;
    }
  }
  return false;
}

namespace {

enum WordClass : unsigned char { kType = 1, kOpaque = 2, kKeyword = 4 };

const std::unordered_map<std::string_view, unsigned char>& words() {
  static const auto* table = [] {
    auto* t = new std::unordered_map<std::string_view, unsigned char>();
    for (std::string_view w : kBuiltinTypes) (*t)[w] |= kType | kKeyword;
    for (std::string_view w : kMoreOpaque) (*t)[w] |= kType | kKeyword;
    for (std::string_view w : kOtherKeywords) (*t)[w] |= kKeyword;
    for (auto& [w, c] : *t) {
      if (w.find("sampler") != std::string_view::npos) c |= kOpaque;
    }
    t->erase(std::string_view());
    return t;
  }();
  return *table;
}

unsigned char word_class(std::string_view word) {
  auto it = words().find(word);
  return it == words().end() ? 0 : it->second;
}

}  // namespace

bool is_builtin_type(std::string_view word) { return word_class(word) & kType; }
bool is_opaque_type(std::string_view word) { return word_class(word) & kOpaque; }
bool is_keyword(std::string_view word) { return word_class(word) & kKeyword; }

}  // namespace toyrun::glsl
