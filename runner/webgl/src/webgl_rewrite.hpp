// Private to the WebGL2 rewrite (webgl_*.cpp): its edit buffer, the zero values of types, the
// facts taken from glslang's AST and the structural reading of the token stream, each in a file
// of its own (webgl_rewrite_text.cpp, webgl_ast.cpp, webgl_structure.cpp), joined by
// webgl_rewriter.cpp.
#pragma once

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "toyrun/glsl_scan.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun::webgl_rewrite {

using glsl::Token;
using glsl::TokenKind;

constexpr size_t kUnknown = static_cast<size_t>(-1);
constexpr int kMaxArrayElements = 1024;  // larger arrays are left alone (constructor text size)

// --- the edit buffer (webgl_rewrite_text.cpp) ---------------------------------------------------

// Line starts of a text, for (line, column) <-> offset.
class Lines {
 public:
  explicit Lines(std::string_view s) {
    starts_.push_back(0);
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\n') starts_.push_back(i + 1);
    }
  }
  int count() const { return static_cast<int>(starts_.size()); }
  // 1-based line and column; kUnknown when the line does not exist.
  size_t offset(int line, int column) const {
    if (line < 1 || line > count() || column < 1) return kUnknown;
    return starts_[line - 1] + (column - 1);
  }
  int line_of(size_t offset) const {
    return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), offset) -
                            starts_.begin());
  }
  int column_of(size_t offset) const {
    return static_cast<int>(offset - starts_[line_of(offset) - 1]) + 1;
  }

 private:
  std::vector<size_t> starts_;
};

struct Edit {
  size_t offset = 0;
  size_t length = 0;
  std::string text;
  int order = 0;  // among edits at the same offset
  RewriteKind kind = RewriteKind::kSkipped;
  std::string message;
};
std::string apply_edits(const std::string& text, const std::vector<Edit>& edits);

// Maps an offset of `text` with `edits` applied back to the offset in `text`.
size_t unapply_offset(const std::vector<Edit>& edits, size_t offset);

// --- zero values (webgl_rewrite_text.cpp) -------------------------------------------------------

// The zero of a type as GLSL text ("vec3(0.0)", "S(0.0, false)", "float[2](0.0, 0.0)"); nullopt
// for what has none (opaque types, unsized or very large arrays, anonymous structs).
std::optional<std::string> zero_of(const glslang::TType& t, int depth = 0);
// The zero of a built-in type named by its keyword ("vec3" -> "vec3(0.0)"); nullopt for void and
// opaque types.
std::optional<std::string> zero_of_keyword(std::string_view w);

// --- what glslang's AST says (webgl_ast.cpp) ----------------------------------------------------

struct Occurrence {
  std::string name;
  long long id = 0;
  const glslang::TType* type = nullptr;
  glslang::TStorageQualifier storage = glslang::EvqTemporary;
  size_t offset = kUnknown;  // in the input text
  int function = -1;         // index into Ast::functions, -1 at global scope
  bool assigned = false;     // the left side of a plain assignment (an initialiser, perhaps)
};

struct OutParam {
  std::string name;  // empty for an unnamed parameter
  const glslang::TType* type = nullptr;
};

struct FunctionFact {
  std::string name;
  const glslang::TType* result = nullptr;
  size_t paren_offset = kUnknown;  // the `)` that ends the prototype (glslang's location)
  std::vector<OutParam> out_params;
  bool ends_with_return = false;
};

struct IndexFact {
  size_t offset = kUnknown;  // the `[`
  int size = 0;
  bool uint_index = false;
};

struct Ast {
  std::vector<FunctionFact> functions;
  std::vector<Occurrence> occurrences;
  std::vector<IndexFact> indices;
  std::map<std::string, const glslang::TType*> structs;
  std::map<std::string, const glslang::TType*> globals;
};

// Maps glslang locations (user lines after `#line 1`) in the analysed text to input offsets.
class LocMap {
 public:
  LocMap(const Lines& analysed, const std::vector<Edit>& precision, const UserStart& user)
      : analysed_(analysed), precision_(precision), user_(user) {}
  size_t offset(const glslang::TSourceLoc& loc) const {
    if (loc.line < 1) return kUnknown;
    size_t a = analysed_.offset(loc.line + user_.line - 1, loc.column);
    if (a == kUnknown) return kUnknown;
    return unapply_offset(precision_, a);
  }

 private:
  const Lines& analysed_;
  const std::vector<Edit>& precision_;
  const UserStart& user_;
};
// The facts of glslang's tree: the user's functions (not the prelude's main), variable uses,
// dynamic indices, struct and global types.
Ast collect_ast(TIntermNode* root, const LocMap& locs);

// --- the structural reading (webgl_structure.cpp) -----------------------------------------------

struct Declarator {
  std::string name;
  size_t offset = 0;      // of the name
  size_t end = 0;         // where an initialiser goes: after the name or its [size]
  std::string base;       // the type's word as written: "vec3", "S", a macro name
  std::string base_type;  // what it means: the word, or a macro's replacement
  bool base_builtin = false;
  std::string array;  // the size text of `float[N] x` or `x[N]`, when there is one
  bool has_array = false;
  bool has_init = false;
  bool excluded = false;  // const, uniform, in, out...: never initialised by the rewrite
  bool name_is_macro = false;
  int body = -1;  // index into Structure::bodies; -1 at global scope
};

struct Body {
  size_t paren_offset = 0;  // the `)` before the `{`
  int open = 0;             // stream indices of the braces
  int close = -1;
  int fact = -1;  // the AST's FunctionFact
};
struct StructureReading {
  std::vector<Body> bodies;
  std::vector<Declarator> declarators;
  std::string problem;  // set when the reading failed: nothing structural can be rewritten
};

// Function bodies and declarations in `stream` (the active tokens of the user's region).
StructureReading read_structure(std::string_view text, const std::vector<const Token*>& stream,
                                const std::vector<glsl::MacroDef>& macros, const Ast& ast);

}  // namespace toyrun::webgl_rewrite
