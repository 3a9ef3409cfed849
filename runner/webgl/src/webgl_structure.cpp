// The structural reading of the WebGL2 rewrite: function bodies and their braces, declarations
// and their declarators, from the active tokens of the user's region (the AST has no node for
// `float x;`).
#include <set>

#include "webgl_rewrite.hpp"

namespace toyrun::webgl_rewrite {
namespace {

class Structure : public StructureReading {
 public:
  Structure(std::string_view text, const std::vector<const Token*>& s,
            const std::vector<glsl::MacroDef>& macros, const Ast& ast)
      : text_(text), s_(s), macros_(macros), ast_(ast) {}

  void run() {
    const int n = static_cast<int>(s_.size());
    std::vector<char> stack;  // 'f' function body, 'b' block, 'o' struct or interface block
    bool statement_start = true;
    int paren = 0;
    int body = -1;
    std::string_view first;    // the statement's first token
    int statement_after = -1;  // a statement starts after this token (a macro's closing paren)
    for (int i = 0; i < n;) {
      const std::string_view t = tx(i);
      const bool code = stack.empty() || stack.back() != 'o';
      if (const Token* tok = s_[i]; tok->macro >= 0 && macros_[tok->macro].unbalanced_braces) {
        problem = "the macro " + macros_[tok->macro].name + " has unbalanced braces";
        return;
      }
      if (statement_start && paren == 0 && code) {
        first = t;
        int next = 0;
        if (declaration(i, body, &next)) {
          i = next;
          continue;
        }
      }
      statement_start = false;
      if (i == statement_after) statement_start = true;  // after SWAP(a, b) ending in } or ;
      if (const Token* tok = s_[i]; tok->macro >= 0 && ends_statement(macros_[tok->macro])) {
        if (!macros_[tok->macro].function_like) {
          statement_start = paren == 0;
        } else if (tx(i + 1) == "(") {
          statement_after = match(i + 1);
        }
      }
      if (t == "(") {
        ++paren;
        if (paren == 1 && i > 0 && tx(i - 1) == "for") {
          int next = 0;
          if (declaration(i + 1, body, &next)) {
            i = next;
            continue;
          }
        }
      } else if (t == ")") {
        if (--paren < 0) return fail(i, "unbalanced parentheses");
      } else if (t == "{") {
        char kind = 'b';
        if (stack.empty()) {
          kind = i > 0 && tx(i - 1) == ")" ? 'f' : 'o';
          if (kind == 'f') {
            bodies.push_back({s_[i - 1]->offset, i, -1, -1});
            body = static_cast<int>(bodies.size() - 1);
          }
        } else if (stack.back() == 'o') {
          kind = 'o';
        }
        stack.push_back(kind);
        paren = 0;
        statement_start = true;
      } else if (t == "}") {
        if (stack.empty()) return fail(i, "unbalanced braces");
        if (stack.back() == 'f') {
          bodies[body].close = i;
          body = -1;
        }
        stack.pop_back();
        statement_start = true;
      } else if (t == ";" && paren == 0) {
        statement_start = true;
      } else if (t == ":" && paren == 0 && (first == "case" || first == "default")) {
        statement_start = true;
      }
      ++i;
    }
    if (!stack.empty()) problem = "unbalanced braces at the end";
  }

 private:
  std::string_view tx(int i) const {
    return i < static_cast<int>(s_.size()) ? glsl::token_text(text_, *s_[i]) : std::string_view();
  }
  bool identifier(int i) const {
    return i < static_cast<int>(s_.size()) && s_[i]->kind == TokenKind::kIdentifier &&
           !glsl::is_keyword(tx(i));
  }
  // A macro whose replacement ends a statement: `{ ... }` or `...;`.
  bool ends_statement(const glsl::MacroDef& m) const {
    if (m.body.empty()) return false;
    std::string_view last = glsl::token_text(text_, m.body.back());
    return last == "}" || last == ";";
  }
  void fail(int i, const std::string& why) {
    problem = why + " at line " + std::to_string(s_[i]->line);
  }

  // The index of the bracket closing the one at `i`, or -1.
  int match(int i) const {
    const std::string_view open = tx(i);
    const std::string_view close = open == "(" ? ")" : open == "[" ? "]" : "}";
    int depth = 0;
    for (int j = i; j < static_cast<int>(s_.size()); ++j) {
      if (tx(j) == open) ++depth;
      if (tx(j) == close && --depth == 0) return j;
    }
    return -1;
  }

  std::string between(int open, int close) const {
    if (close <= open + 1) return "";
    size_t b = s_[open + 1]->offset, e = s_[close - 1]->offset + s_[close - 1]->length;
    return std::string(text_.substr(b, e - b));
  }

  // What a macro used as a type means: the type word its replacement ends in, when the
  // replacement is nothing but precision qualifiers and one type (following object-like macros).
  std::optional<std::string> macro_type(int macro, int depth = 0) const {
    if (macro < 0 || depth > 16) return std::nullopt;
    const glsl::MacroDef& m = macros_[macro];
    if (m.function_like) return std::nullopt;
    std::optional<std::string> type;
    for (const Token& b : m.body) {
      std::string_view w = glsl::token_text(text_, b);
      if (w == "highp" || w == "mediump" || w == "lowp") continue;
      if (type) return std::nullopt;
      if (b.macro >= 0) {
        type = macro_type(b.macro, depth + 1);
        if (!type) return std::nullopt;
      } else if (glsl::is_builtin_type(w) || ast_.structs.count(std::string(w))) {
        type = std::string(w);
      } else {
        return std::nullopt;
      }
    }
    return type;
  }

  // Skips the qualifiers from stream index `j`: the index of the first other token, or -1 (an
  // unmatched layout parenthesis). *excluded: one of them keeps the rewrite away.
  int skip_qualifiers(int j, bool* excluded) const {
    const int n = static_cast<int>(s_.size());
    static const std::set<std::string_view> kExcluding = {
        "const",  "uniform", "in",       "out",      "inout",    "attribute", "varying",
        "buffer", "shared",  "centroid", "flat",     "smooth",   "invariant", "precise",
        "patch",  "sample",  "coherent", "volatile", "restrict", "readonly",  "writeonly"};
    while (j < n) {
      std::string_view t = tx(j);
      if (t == "layout") {
        *excluded = true;
        if (tx(j + 1) == "(") {
          j = match(j + 1);
          if (j < 0) return -1;
        }
        ++j;
      } else if (kExcluding.count(t)) {
        *excluded = true;
        ++j;
      } else if (t == "highp" || t == "mediump" || t == "lowp") {
        ++j;
      } else {
        break;
      }
    }
    return j;
  }

  // The type at stream index `j` (a struct definition, a type word or a macro meaning one) into
  // `proto`: the index after it, or -1 when there is no type there.
  int base_type(int j, Declarator& proto, bool* struct_definition) const {
    if (tx(j) == "struct") {
      *struct_definition = true;
      ++j;
      if (identifier(j) && tx(j + 1) == "{") {
        proto.base = proto.base_type = std::string(tx(j));
        ++j;
      } else if (tx(j) != "{") {
        return -1;
      }
      j = match(j);
      return j < 0 ? -1 : j + 1;
    }
    if (s_[j]->kind != TokenKind::kIdentifier ||
        !(glsl::is_builtin_type(tx(j)) || !glsl::is_keyword(tx(j)))) {
      return -1;
    }
    proto.base = std::string(tx(j));
    proto.base_builtin = glsl::is_builtin_type(proto.base);
    if (s_[j]->macro >= 0) {
      // A macro in the type's place must mean a type, or this is no declaration.
      auto type = macro_type(s_[j]->macro);
      if (!type) return -1;
      proto.base_type = *type;
      proto.base_builtin = glsl::is_builtin_type(*type);
    } else {
      proto.base_type = proto.base;
    }
    return j + 1;
  }

  // One declarator at stream index `j` (`name [\[n\]] [= init]`) into `d`: the index of the ','
  // or ';' after it (or of whatever else is there), or -1.
  int declarator(int j, Declarator& d) const {
    if (!identifier(j)) return -1;
    d.name = std::string(tx(j));
    d.offset = s_[j]->offset;
    d.end = d.offset + s_[j]->length;
    d.name_is_macro = s_[j]->macro >= 0;
    ++j;
    if (tx(j) == "[") {
      int close = match(j);
      if (close < 0) return -1;
      if (d.has_array) d.array.clear();  // float[2] x[3]: arrays of arrays are not ES 3.00
      d.has_array = true;
      d.array = between(j, close);
      d.end = s_[close]->offset + 1;
      j = close + 1;
    }
    if (tx(j) != "=") return j;
    d.has_init = true;
    int depth = 0;
    const int n = static_cast<int>(s_.size());
    for (++j; j < n; ++j) {
      std::string_view t = tx(j);
      if (t == "(" || t == "[" || t == "{") ++depth;
      if (t == ")" || t == "]" || t == "}") --depth;
      if (depth < 0) return -1;
      if (depth == 0 && (t == "," || t == ";")) break;
    }
    return j;
  }

  // A declaration starting at stream index `i`: `[qualifiers] type [\[n\]] name [\[n\]] [= init]
  // {, name ...} ;`. On success records its declarators and sets *next past the `;`.
  bool declaration(int i, int body, int* next) {
    Declarator proto;
    proto.body = body;
    int j = skip_qualifiers(i, &proto.excluded);
    if (j < 0 || j >= static_cast<int>(s_.size())) return false;
    bool struct_definition = false;
    j = base_type(j, proto, &struct_definition);
    if (j < 0) return false;
    if (tx(j) == "[") {
      int close = match(j);
      if (close < 0) return false;
      proto.has_array = true;
      proto.array = between(j, close);
      j = close + 1;
    }
    if (!identifier(j)) {
      if (struct_definition && tx(j) == ";") {
        *next = j + 1;
        return true;
      }
      return false;
    }
    if (tx(j + 1) == "(") return false;  // a function
    std::vector<Declarator> found;
    while (true) {
      Declarator d = proto;
      j = declarator(j, d);
      if (j < 0) return false;
      found.push_back(std::move(d));
      if (tx(j) == ",") {
        ++j;
        continue;
      }
      if (tx(j) == ";") break;
      return false;
    }
    declarators.insert(declarators.end(), found.begin(), found.end());
    *next = j + 1;
    return true;
  }

  std::string_view text_;
  const std::vector<const Token*>& s_;
  const std::vector<glsl::MacroDef>& macros_;
  const Ast& ast_;
};

}  // namespace

StructureReading read_structure(std::string_view text, const std::vector<const Token*>& stream,
                                const std::vector<glsl::MacroDef>& macros, const Ast& ast) {
  Structure structure(text, stream, macros, ast);
  structure.run();
  return std::move(static_cast<StructureReading&>(structure));
}

}  // namespace toyrun::webgl_rewrite
