// The WebGL2 (ANGLE) rewrite. Three sources of knowledge are joined:
//   - glsl::scan: the tokens as written, where they are, which are in skipped #if branches and
//     which identifiers are macros;
//   - a small structural reading of the active tokens: function bodies and their braces,
//     declarations and their declarators (the AST has no node for `float x;`);
//   - glslang's AST: types (array sizes, struct members, what a macro type means), function
//     signatures, dynamic index nodes, and every use of every variable.
// Edits are made only where the three agree; anything else is left alone with a note.
#include "toyrun/webgl_semantics.hpp"

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include "toyrun/glsl_scan.hpp"
#include "toyrun/glslang_parse.hpp"

namespace toyrun {

const char* to_string(PrecisionMode mode) {
  return mode == PrecisionMode::kDriver ? "driver" : "webgl";
}

Result<PrecisionMode> parse_precision_mode(const std::string& text) {
  if (text == "webgl") return PrecisionMode::kWebgl;
  if (text == "driver") return PrecisionMode::kDriver;
  return make_error(ErrorKind::kUsage, text +
                                           ": expected 'webgl' (mediump and lowp compute at 32 "
                                           "bits, as WebGL2 on desktop GPUs) or 'driver'");
}

std::string WebglOptions::key() const {
  std::string k;
  k += zero_init ? 'z' : '-';
  k += clamp_indices ? 'c' : '-';
  k += implicit_return ? 'r' : '-';
  k += '-';
  k += to_string(precision);
  return k;
}

const char* to_string(RewriteKind kind) {
  switch (kind) {
    case RewriteKind::kZeroInit:
      return "zero-init";
    case RewriteKind::kOutParam:
      return "out-param";
    case RewriteKind::kIndexClamp:
      return "index-clamp";
    case RewriteKind::kImplicitReturn:
      return "implicit-return";
    case RewriteKind::kPrecision:
      return "precision";
    case RewriteKind::kSkipped:
      return "skipped";
  }
  return "skipped";
}

int Rewrite::original_column(int line, int column) const {
  int delta = 0;
  for (const TextEdit& e : edits) {
    if (e.line != line) continue;
    const int start = e.column + delta;
    const int size = static_cast<int>(e.text.size());
    if (column >= start + size) {
      delta += size - static_cast<int>(e.length);
    } else if (column >= start) {
      return e.column;
    } else {
      break;
    }
  }
  return column - delta;
}

int Rewrite::count(RewriteKind kind) const {
  int n = 0;
  for (const RewriteNote& note : notes) n += note.kind == kind;
  return n;
}

std::string Rewrite::summary() const {
  std::string s;
  auto part = [&](RewriteKind kind, const char* one, const char* many) {
    int n = count(kind);
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + (n == 1 ? one : many);
  };
  part(RewriteKind::kZeroInit, "zero-initialised", "zero-initialised");
  part(RewriteKind::kOutParam, "out parameter", "out parameters");
  part(RewriteKind::kIndexClamp, "index clamp", "index clamps");
  part(RewriteKind::kImplicitReturn, "return", "returns");
  part(RewriteKind::kPrecision, "precision", "precision");
  part(RewriteKind::kSkipped, "left alone", "left alone");
  return s.empty() ? "unchanged" : s;
}

namespace {

using glsl::Token;
using glsl::TokenKind;

constexpr size_t kUnknown = static_cast<size_t>(-1);
constexpr int kMaxArrayElements = 1024;  // larger arrays are left alone (constructor text size)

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

std::string apply_edits(const std::string& text, const std::vector<Edit>& edits) {
  std::string out;
  out.reserve(text.size() + 64 * edits.size());
  size_t pos = 0;
  for (const Edit& e : edits) {
    out.append(text, pos, e.offset - pos);
    out += e.text;
    pos = e.offset + e.length;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

// Maps an offset of `text` with `edits` applied back to the offset in `text`.
size_t unapply_offset(const std::vector<Edit>& edits, size_t offset) {
  long delta = 0;
  for (const Edit& e : edits) {
    const size_t start = e.offset + delta;
    if (offset >= start + e.text.size()) {
      delta += static_cast<long>(e.text.size()) - static_cast<long>(e.length);
    } else if (offset >= start) {
      return e.offset;
    } else {
      break;
    }
  }
  return offset - delta;
}

struct UserRegion {
  size_t begin = 0;    // offset of the user's first character
  int first_line = 1;  // physical line of user line 1
};

UserRegion find_user_region(std::string_view text) {
  UserRegion r;
  // wrap_source emits `#line 1` once, right before the user's code; user code is after it, so
  // the first occurrence is the prelude's.
  size_t pos = text.find("\n#line 1\n");
  if (pos == std::string_view::npos) return r;
  r.begin = pos + 9;
  r.first_line = static_cast<int>(std::count(text.begin(), text.begin() + r.begin, '\n')) + 1;
  return r;
}

// --- zero values --------------------------------------------------------------------------------

std::string scalar_zero(glslang::TBasicType t) {
  switch (t) {
    case glslang::EbtFloat:
      return "0.0";
    case glslang::EbtInt:
      return "0";
    case glslang::EbtUint:
      return "0u";
    case glslang::EbtBool:
      return "false";
    default:
      return "";
  }
}

std::optional<std::string> type_name(const glslang::TType& t) {
  if (t.isArray()) return std::nullopt;
  if (t.getBasicType() == glslang::EbtStruct) {
    std::string n = t.getTypeName().c_str();
    if (n.empty() || n.find('@') != std::string::npos) return std::nullopt;  // anonymous
    return n;
  }
  std::string prefix;
  switch (t.getBasicType()) {
    case glslang::EbtFloat:
      break;
    case glslang::EbtInt:
      prefix = "i";
      break;
    case glslang::EbtUint:
      prefix = "u";
      break;
    case glslang::EbtBool:
      prefix = "b";
      break;
    default:
      return std::nullopt;
  }
  if (t.isMatrix()) {
    if (t.getBasicType() != glslang::EbtFloat) return std::nullopt;
    const int c = t.getMatrixCols(), r = t.getMatrixRows();
    return c == r ? "mat" + std::to_string(c) : "mat" + std::to_string(c) + "x" + std::to_string(r);
  }
  if (t.isVector()) return prefix + "vec" + std::to_string(t.getVectorSize());
  switch (t.getBasicType()) {
    case glslang::EbtFloat:
      return "float";
    case glslang::EbtInt:
      return "int";
    case glslang::EbtUint:
      return "uint";
    default:
      return "bool";
  }
}

std::optional<std::string> zero_of(const glslang::TType& t, int depth = 0) {
  if (depth > 16) return std::nullopt;
  if (t.isArray()) {
    if (t.isUnsizedArray() || t.getArraySizes()->getNumDims() != 1) return std::nullopt;
    const int n = t.getOuterArraySize();
    if (n < 1 || n > kMaxArrayElements) return std::nullopt;
    glslang::TType element(t, 0);
    auto name = type_name(element);
    auto zero = zero_of(element, depth + 1);
    if (!name || !zero) return std::nullopt;
    std::string s = *name + "[" + std::to_string(n) + "](";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + *zero;
    return s + ")";
  }
  if (t.getBasicType() == glslang::EbtStruct) {
    auto name = type_name(t);
    if (!name) return std::nullopt;
    std::string s = *name + "(";
    bool first = true;
    for (const glslang::TTypeLoc& member : *t.getStruct()) {
      auto z = zero_of(*member.type, depth + 1);
      if (!z) return std::nullopt;
      s += (first ? "" : ", ") + *z;
      first = false;
    }
    return s + ")";
  }
  std::string scalar = scalar_zero(t.getBasicType());
  auto name = type_name(t);
  if (scalar.empty() || !name) return std::nullopt;
  if (t.isMatrix() || t.isVector()) return *name + "(" + scalar + ")";
  return scalar;
}

// The zero of a built-in type named by its keyword ("vec3" -> "vec3(0.0)"); nullopt for void and
// opaque types.
std::optional<std::string> zero_of_keyword(std::string_view w) {
  if (w == "float") return "0.0";
  if (w == "int") return "0";
  if (w == "uint") return "0u";
  if (w == "bool") return "false";
  if (w.size() == 4 && w.substr(0, 3) == "vec") return std::string(w) + "(0.0)";
  if (w.size() == 5 && w.substr(1, 3) == "vec") {
    if (w[0] == 'i') return std::string(w) + "(0)";
    if (w[0] == 'u') return std::string(w) + "(0u)";
    if (w[0] == 'b') return std::string(w) + "(false)";
  }
  if (w.substr(0, 3) == "mat" && glsl::is_builtin_type(w)) return std::string(w) + "(0.0)";
  return std::nullopt;
}

// --- what glslang's AST says --------------------------------------------------------------------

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
  LocMap(const Lines& analysed, const std::vector<Edit>& precision, const UserRegion& user)
      : analysed_(analysed), precision_(precision), user_(user) {}
  size_t offset(const glslang::TSourceLoc& loc) const {
    if (loc.line < 1) return kUnknown;
    size_t a = analysed_.offset(loc.line + user_.first_line - 1, loc.column);
    if (a == kUnknown) return kUnknown;
    return unapply_offset(precision_, a);
  }

 private:
  const Lines& analysed_;
  const std::vector<Edit>& precision_;
  const UserRegion& user_;
};

class AstCollector : public glslang::TIntermTraverser {
 public:
  AstCollector(const LocMap& locs, Ast& ast) : locs_(locs), ast_(ast) {}

  void collect(TIntermNode* root) {
    glslang::TIntermAggregate* seq = root ? root->getAsAggregate() : nullptr;
    if (seq == nullptr) return;
    for (TIntermNode* child : seq->getSequence()) {
      glslang::TIntermAggregate* agg = child->getAsAggregate();
      if (agg != nullptr && agg->getOp() == glslang::EOpFunction) {
        std::string mangled = agg->getName().c_str();
        std::string name = mangled.substr(0, mangled.find('('));
        if (name == "main") continue;  // the prelude's
        function(agg, name);
        continue;
      }
      function_ = -1;
      child->traverse(this);
    }
  }

  void visitSymbol(glslang::TIntermSymbol* s) override {
    Occurrence o;
    o.name = s->getName().c_str();
    o.id = s->getId();
    o.type = &s->getType();
    o.storage = s->getQualifier().storage;
    o.offset = locs_.offset(s->getLoc());
    o.function = function_;
    o.assigned = s == assigned_;
    note_structs(s->getType());
    if (function_ < 0 && o.storage == glslang::EvqGlobal) ast_.globals.emplace(o.name, o.type);
    ast_.occurrences.push_back(std::move(o));
  }

  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* b) override {
    if (b->getOp() == glslang::EOpAssign) assigned_ = b->getLeft()->getAsSymbolNode();
    if (b->getOp() != glslang::EOpIndexIndirect) return true;
    const glslang::TType& base = b->getLeft()->getType();
    IndexFact f;
    f.offset = locs_.offset(b->getLoc());
    if (base.isArray()) {
      if (!base.isUnsizedArray()) f.size = base.getOuterArraySize();
    } else if (base.isMatrix()) {
      f.size = base.getMatrixCols();
    } else if (base.isVector()) {
      f.size = base.getVectorSize();
    }
    if (base.isOpaque() || base.containsOpaque() || base.getBasicType() == glslang::EbtBlock) {
      f.size = 0;
    }
    f.uint_index = b->getRight()->getType().getBasicType() == glslang::EbtUint;
    if (f.size > 0) ast_.indices.push_back(f);
    return true;
  }

 private:
  void function(glslang::TIntermAggregate* agg, const std::string& name) {
    FunctionFact f;
    f.name = name;
    f.result = &agg->getType();
    f.paren_offset = locs_.offset(agg->getLoc());
    note_structs(agg->getType());
    glslang::TIntermSequence& seq = agg->getSequence();
    if (!seq.empty() && seq[0]->getAsAggregate() != nullptr) {
      for (TIntermNode* p : seq[0]->getAsAggregate()->getSequence()) {
        glslang::TIntermSymbol* s = p->getAsSymbolNode();
        if (s == nullptr) continue;
        note_structs(s->getType());
        if (s->getQualifier().storage != glslang::EvqOut) continue;
        f.out_params.push_back({s->getName().c_str(), &s->getType()});
      }
    }
    if (seq.size() > 1 && seq.back()->getAsAggregate() != nullptr) {
      glslang::TIntermSequence& body = seq.back()->getAsAggregate()->getSequence();
      if (!body.empty() && body.back()->getAsBranchNode() != nullptr &&
          body.back()->getAsBranchNode()->getFlowOp() == glslang::EOpReturn) {
        f.ends_with_return = true;
      }
    }
    ast_.functions.push_back(std::move(f));
    function_ = static_cast<int>(ast_.functions.size() - 1);
    for (size_t i = 1; i < seq.size(); ++i) seq[i]->traverse(this);
    function_ = -1;
  }

  void note_structs(const glslang::TType& t, int depth = 0) {
    if (depth > 16 || t.getBasicType() != glslang::EbtStruct) return;
    std::string n = t.getTypeName().c_str();
    if (!ast_.structs.emplace(n, &t).second) return;
    for (const glslang::TTypeLoc& m : *t.getStruct()) note_structs(*m.type, depth + 1);
  }

  const LocMap& locs_;
  Ast& ast_;
  int function_ = -1;
  glslang::TIntermSymbol* assigned_ = nullptr;
};

// --- the structural reading ---------------------------------------------------------------------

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

class Structure {
 public:
  Structure(std::string_view text, const std::vector<const Token*>& s,
            const std::vector<glsl::MacroDef>& macros, const Ast& ast)
      : text_(text), s_(s), macros_(macros), ast_(ast) {}

  std::vector<Body> bodies;
  std::vector<Declarator> declarators;
  std::string problem;  // set when the reading failed: nothing structural can be rewritten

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

  // A declaration starting at stream index `i`: `[qualifiers] type [\[n\]] name [\[n\]] [= init]
  // {, name ...} ;`. On success records its declarators and sets *next past the `;`.
  bool declaration(int i, int body, int* next) {
    const int n = static_cast<int>(s_.size());
    static const std::set<std::string_view> kExcluding = {
        "const",  "uniform", "in",       "out",      "inout",    "attribute", "varying",
        "buffer", "shared",  "centroid", "flat",     "smooth",   "invariant", "precise",
        "patch",  "sample",  "coherent", "volatile", "restrict", "readonly",  "writeonly"};
    int j = i;
    bool excluded = false;
    while (j < n) {
      std::string_view t = tx(j);
      if (t == "layout") {
        excluded = true;
        if (tx(j + 1) == "(") {
          j = match(j + 1);
          if (j < 0) return false;
        }
        ++j;
      } else if (kExcluding.count(t)) {
        excluded = true;
        ++j;
      } else if (t == "highp" || t == "mediump" || t == "lowp") {
        ++j;
      } else {
        break;
      }
    }
    if (j >= n) return false;
    Declarator proto;
    proto.body = body;
    proto.excluded = excluded;
    bool struct_definition = false;
    if (tx(j) == "struct") {
      struct_definition = true;
      ++j;
      if (identifier(j) && tx(j + 1) == "{") {
        proto.base = proto.base_type = std::string(tx(j));
        ++j;
      } else if (tx(j) != "{") {
        return false;
      }
      j = match(j);
      if (j < 0) return false;
      ++j;
    } else if (s_[j]->kind == TokenKind::kIdentifier &&
               (glsl::is_builtin_type(tx(j)) || !glsl::is_keyword(tx(j)))) {
      proto.base = std::string(tx(j));
      proto.base_builtin = glsl::is_builtin_type(proto.base);
      if (s_[j]->macro >= 0) {
        // A macro in the type's place must mean a type, or this is no declaration.
        auto type = macro_type(s_[j]->macro);
        if (!type) return false;
        proto.base_type = *type;
        proto.base_builtin = glsl::is_builtin_type(*type);
      } else {
        proto.base_type = proto.base;
      }
      ++j;
    } else {
      return false;
    }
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
      if (!identifier(j)) return false;
      Declarator d = proto;
      d.name = std::string(tx(j));
      d.offset = s_[j]->offset;
      d.end = d.offset + s_[j]->length;
      d.name_is_macro = s_[j]->macro >= 0;
      ++j;
      if (tx(j) == "[") {
        int close = match(j);
        if (close < 0) return false;
        if (d.has_array) d.array.clear();  // float[2] x[3]: arrays of arrays are not ES 3.00
        d.has_array = true;
        d.array = between(j, close);
        d.end = s_[close]->offset + 1;
        j = close + 1;
      }
      if (tx(j) == "=") {
        d.has_init = true;
        int depth = 0;
        for (++j; j < n; ++j) {
          std::string_view t = tx(j);
          if (t == "(" || t == "[" || t == "{") ++depth;
          if (t == ")" || t == "]" || t == "}") --depth;
          if (depth < 0) return false;
          if (depth == 0 && (t == "," || t == ";")) break;
        }
      }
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

// --- putting it together ------------------------------------------------------------------------

class Rewriter {
 public:
  Rewriter(const std::string& text, const WebglOptions& options)
      : text_(text), options_(options), lines_(text), user_(find_user_region(text)) {
    scan_ = glsl::scan(text_);
    for (const Token& t : scan_.tokens) {
      if (t.active && t.offset >= user_.begin) stream_.push_back(&t);
    }
    precision_edits();
    analysed_ = apply_edits(text_, precision_);
  }

  // The text glslang parses: the input with mediump and lowp made highp.
  const std::string& analysed() const { return analysed_; }

  bool structural_wanted() const {
    return options_.zero_init || options_.clamp_indices || options_.implicit_return;
  }

  // With glslang's parse of analysed() (null when it did not parse).
  Rewrite finish(glslang::TShader* parsed) {
    std::vector<Edit> edits;
    if (options_.precision == PrecisionMode::kWebgl) edits = precision_;
    if (structural_wanted()) {
      if (parsed == nullptr) {
        whole_note("glslang could not parse the shader: only the precision rewrite applies");
      } else {
        structural(*parsed, edits);
      }
    }
    std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
      return a.offset != b.offset ? a.offset < b.offset : a.order < b.order;
    });
    // Drop anything overlapping an earlier edit (never expected: a guard against corruption).
    std::vector<Edit> kept;
    size_t end = 0;
    for (Edit& e : edits) {
      if (!kept.empty() && e.offset < end) {
        note(e.offset, RewriteKind::kSkipped, "overlapping rewrite dropped: " + e.message);
        continue;
      }
      end = e.offset + e.length;
      kept.push_back(std::move(e));
    }
    Rewrite r;
    r.user_first_line = user_.first_line;
    r.text = apply_edits(text_, kept);
    for (const Edit& e : kept) {
      TextEdit te;
      te.offset = e.offset;
      te.length = e.length;
      te.text = e.text;
      te.line = user_line(e.offset);
      te.column = lines_.column_of(e.offset);
      r.edits.push_back(te);
      // An index clamp's closing half has no message: the opening half has the note.
      if (!e.message.empty()) r.notes.push_back({e.kind, te.line, te.column, e.message});
    }
    for (RewriteNote& n : notes_) r.notes.push_back(std::move(n));
    std::stable_sort(r.notes.begin(), r.notes.end(),
                     [](const RewriteNote& a, const RewriteNote& b) {
                       return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    return r;
  }

 private:
  int user_line(size_t offset) const { return lines_.line_of(offset) - user_.first_line + 1; }

  void note(size_t offset, RewriteKind kind, std::string message) {
    notes_.push_back({kind, user_line(offset), lines_.column_of(offset), std::move(message)});
  }
  void whole_note(std::string message) {
    notes_.push_back({RewriteKind::kSkipped, 0, 0, std::move(message)});
  }

  std::string_view tx(const Token& t) const { return glsl::token_text(text_, t); }

  // mediump/lowp -> highp in the user's region, in active code and in the user's macros, except
  // where the qualifier is a sampler's.
  void precision_edits() {
    auto consider = [&](const Token& t, const Token* next) {
      std::string_view w = tx(t);
      if (w != "mediump" && w != "lowp") return;
      if (next != nullptr && glsl::is_opaque_type(tx(*next))) return;
      Edit e;
      e.offset = t.offset;
      e.kind = RewriteKind::kPrecision;
      e.message = std::string(w) + " -> highp";
      if (w == "mediump") {
        e.length = 7;
        e.text = "highp  ";
      } else if (t.offset + 5 < text_.size() && text_[t.offset + 4] == ' ' &&
                 (text_[t.offset + 5] == ' ' || text_[t.offset + 5] == '\t')) {
        e.length = 5;  // "lowp  " -> "highp ": columns stay
        e.text = "highp";
      } else {
        e.length = 4;
        e.text = "highp";
      }
      precision_.push_back(std::move(e));
    };
    for (size_t i = 0; i < stream_.size(); ++i) {
      consider(*stream_[i], i + 1 < stream_.size() ? stream_[i + 1] : nullptr);
    }
    for (const glsl::MacroDef& m : scan_.macros) {
      for (size_t i = 0; i < m.body.size(); ++i) {
        if (m.body[i].offset < user_.begin) continue;
        consider(m.body[i], i + 1 < m.body.size() ? &m.body[i + 1] : nullptr);
      }
    }
    std::sort(precision_.begin(), precision_.end(),
              [](const Edit& a, const Edit& b) { return a.offset < b.offset; });
  }

  int stream_index(size_t offset) const {
    auto it = std::lower_bound(stream_.begin(), stream_.end(), offset,
                               [](const Token* t, size_t o) { return t->offset < o; });
    if (it == stream_.end() || (*it)->offset != offset) return -1;
    return static_cast<int>(it - stream_.begin());
  }

  void structural(glslang::TShader& shader, std::vector<Edit>& edits) {
    if (!scan_.conditionals_ok) {
      return whole_note("the preprocessor conditions could not be followed (" + scan_.problem +
                        "): only the precision rewrite applies");
    }
    for (const glsl::Directive& d : scan_.directives) {
      if (d.active && d.name == "line" && d.offset >= user_.begin) {
        return whole_note(
            "the code has its own #line directives: only the precision rewrite "
            "applies");
      }
    }
    Lines analysed_lines(analysed_);
    LocMap locs(analysed_lines, precision_, user_);
    Ast ast;
    AstCollector collector(locs, ast);
    collector.collect(shader.getIntermediate()->getTreeRoot());

    Structure structure(text_, stream_, scan_.macros, ast);
    structure.run();
    if (!structure.problem.empty()) {
      return whole_note("toyrun could not follow the code's structure (" + structure.problem +
                        "): only the precision rewrite applies");
    }
    // Every function body seen in the text must be one glslang saw, at the same `)`.
    for (Body& b : structure.bodies) {
      for (size_t f = 0; f < ast.functions.size(); ++f) {
        if (ast.functions[f].paren_offset == b.paren_offset) b.fact = static_cast<int>(f);
      }
      if (b.fact < 0 || b.close < 0) {
        return whole_note("toyrun's reading of the code differs from glslang's at line " +
                          std::to_string(user_line(b.paren_offset)) +
                          ": only the precision rewrite applies");
      }
    }
    std::vector<int> body_of_fact(ast.functions.size(), -1);
    for (size_t b = 0; b < structure.bodies.size(); ++b) {
      body_of_fact[structure.bodies[b].fact] = static_cast<int>(b);
    }
    for (size_t f = 0; f < ast.functions.size(); ++f) {
      if (body_of_fact[f] < 0) {
        size_t at = ast.functions[f].paren_offset;
        const int k = at == kUnknown ? -1 : stream_index(at);
        if (k >= 0 && k + 1 < static_cast<int>(stream_.size()) && tx(*stream_[k]) == ")" &&
            tx(*stream_[k + 1]) == "{") {
          // glslang's function is right there in the text, but the reading missed its body.
          return whole_note("toyrun's reading of the code differs from glslang's at line " +
                            std::to_string(user_line(at)) + ": only the precision rewrite applies");
        }
        if (at != kUnknown && at >= user_.begin) {
          note(at, RewriteKind::kSkipped,
               "function " + ast.functions[f].name + " is not where glslang puts it (a macro?)");
        } else {
          whole_note("function " + ast.functions[f].name + " comes from a macro: left alone");
        }
      }
    }
    if (options_.zero_init) zero_init(ast, structure, edits);
    if (options_.zero_init) out_params(ast, structure, edits);
    if (options_.implicit_return) returns(ast, structure, edits);
    if (options_.clamp_indices) clamps(ast, edits);
  }

  // The zero for a declarator: from the text when the type is a plain built-in one, else from
  // glslang's type of the variable.
  std::optional<std::string> declarator_zero(const Declarator& d, const Ast& ast, int fact,
                                             std::string* why) const {
    if (d.base_builtin && !d.has_array) {
      auto z = zero_of_keyword(d.base_type);
      if (!z) *why = "type " + d.base_type + " has no zero";
      return z;
    }
    const glslang::TType* type = nullptr;
    bool ambiguous = false;
    if (d.body < 0) {
      auto it = ast.globals.find(d.name);
      if (it != ast.globals.end()) type = it->second;
    } else {
      std::map<long long, const Occurrence*> candidates;
      std::set<long long> earlier;
      for (const Occurrence& o : ast.occurrences) {
        if (o.function != fact || o.name != d.name || o.storage != glslang::EvqTemporary) continue;
        if (o.offset != kUnknown && o.offset < d.offset) earlier.insert(o.id);
        candidates.emplace(o.id, &o);
      }
      for (auto& [id, o] : candidates) {
        if (earlier.count(id)) continue;
        if (type != nullptr && !(*type == *o->type)) ambiguous = true;
        type = o->type;
      }
    }
    if (ambiguous) {
      *why = "more than one variable " + d.name + " of different types";
      return std::nullopt;
    }
    if (type != nullptr) {
      auto z = zero_of(*type);
      if (!z) *why = "no zero constructor for its type";
      return z;
    }
    // Unused (glslang has no use of it): the text alone.
    if (d.has_array) {
      const std::string& a = d.array;
      if (a.empty() ||
          !std::all_of(a.begin(), a.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        *why = "array size not known";
        return std::nullopt;
      }
      const int n = std::stoi(a);
      std::optional<std::string> element;
      if (d.base_builtin) {
        element = zero_of_keyword(d.base_type);
      } else if (auto it = ast.structs.find(d.base_type); it != ast.structs.end()) {
        element = zero_of(*it->second);
      }
      if (!element || n < 1 || n > kMaxArrayElements) {
        *why = "array type not known";
        return std::nullopt;
      }
      std::string s = d.base_type + "[" + a + "](";
      for (int k = 0; k < n; ++k) s += (k ? ", " : "") + *element;
      return s + ")";
    }
    if (auto it = ast.structs.find(d.base_type); it != ast.structs.end())
      return zero_of(*it->second);
    *why = "type " + d.base + " not known";
    return std::nullopt;
  }

  void zero_init(const Ast& ast, const Structure& st, std::vector<Edit>& edits) {
    // Declared names per body (global: -1), for the check below.
    std::map<int, std::set<std::string>> declared;
    for (const Declarator& d : st.declarators) declared[d.body].insert(d.name);
    for (const Declarator& d : st.declarators) {
      if (d.has_init || d.excluded) continue;
      if (d.name_is_macro) {
        note(d.offset, RewriteKind::kSkipped, d.name + " is a macro: not zero-initialised");
        continue;
      }
      const int fact = d.body < 0 ? -1 : st.bodies[d.body].fact;
      std::string why;
      auto zero = declarator_zero(d, ast, fact, &why);
      if (!zero) {
        note(d.offset, RewriteKind::kSkipped, d.name + " not zero-initialised: " + why);
        continue;
      }
      Edit e;
      e.offset = d.end;
      e.text = " = " + *zero;
      e.kind = RewriteKind::kZeroInit;
      e.message = d.name + " = " + *zero;
      edits.push_back(std::move(e));
    }
    // Variables glslang knows that no declaration in the text accounts for: declared by a macro.
    std::vector<int> body_of_fact(ast.functions.size(), -1);
    for (size_t b = 0; b < st.bodies.size(); ++b) body_of_fact[st.bodies[b].fact] = b;
    std::set<long long> seen;
    for (const Occurrence& o : ast.occurrences) {
      const bool local = o.storage == glslang::EvqTemporary && o.function >= 0;
      const bool global = o.storage == glslang::EvqGlobal;
      if ((!local && !global) || !seen.insert(o.id).second) continue;
      if (o.name.empty() || o.name.rfind("gl_", 0) == 0) continue;
      int body = global ? -1 : body_of_fact[o.function];
      if (local && body < 0) continue;  // a function the rewrite leaves alone
      if (declared[body].count(o.name) || o.assigned) continue;
      if (global && o.offset == kUnknown) continue;  // the linker's list of unused globals
      if (o.offset != kUnknown && o.offset >= user_.begin) {
        note(o.offset, RewriteKind::kSkipped,
             o.name + " is declared where toyrun cannot see it (a macro?): not zero-initialised");
      }
    }
  }

  void out_params(const Ast& ast, const Structure& st, std::vector<Edit>& edits) {
    for (const Body& b : st.bodies) {
      const FunctionFact& f = ast.functions[b.fact];
      std::string text;
      std::string names;
      for (const OutParam& p : f.out_params) {
        if (p.name.empty()) {
          note(stream_[b.open]->offset, RewriteKind::kSkipped,
               "an unnamed out parameter of " + f.name + " cannot be zeroed");
          continue;
        }
        auto zero = zero_of(*p.type);
        if (!zero) {
          note(stream_[b.open]->offset, RewriteKind::kSkipped,
               "out parameter " + p.name + " of " + f.name + ": no zero for its type");
          continue;
        }
        text += " " + p.name + " = " + *zero + ";";
        names += (names.empty() ? "" : ", ") + p.name;
      }
      if (text.empty()) continue;
      Edit e;
      e.offset = stream_[b.open]->offset + 1;
      e.text = std::move(text);
      e.order = 0;
      e.kind = RewriteKind::kOutParam;
      e.message = "out parameter" + std::string(f.out_params.size() > 1 ? "s " : " ") + names +
                  " of " + f.name + " zeroed";
      edits.push_back(std::move(e));
    }
  }

  void returns(const Ast& ast, const Structure& st, std::vector<Edit>& edits) {
    for (const Body& b : st.bodies) {
      const FunctionFact& f = ast.functions[b.fact];
      if (f.result->getBasicType() == glslang::EbtVoid || f.ends_with_return) continue;
      const size_t at = stream_[b.close]->offset;
      auto zero = zero_of(*f.result);
      if (!zero) {
        note(at, RewriteKind::kSkipped, f.name + ": no zero for its return type");
        continue;
      }
      Edit e;
      e.offset = at;
      e.text = "return " + *zero + "; ";
      e.order = 1;
      e.kind = RewriteKind::kImplicitReturn;
      e.message = f.name + " returns " + *zero + " at its end";
      edits.push_back(std::move(e));
    }
  }

  void clamps(const Ast& ast, std::vector<Edit>& edits) {
    std::set<size_t> done;
    for (const IndexFact& x : ast.indices) {
      if (x.offset == kUnknown || x.offset < user_.begin || !done.insert(x.offset).second) continue;
      const int i = stream_index(x.offset);
      if (i < 0 || tx(*stream_[i]) != "[") {
        note(x.offset, RewriteKind::kSkipped, "a dynamic index inside a macro is not clamped");
        continue;
      }
      int depth = 0, close = -1;
      bool comma = false;
      for (int j = i; j < static_cast<int>(stream_.size()); ++j) {
        std::string_view t = tx(*stream_[j]);
        if (t == "[" || t == "(") ++depth;
        if (t == "]" || t == ")") --depth;
        if (t == "," && depth == 1) comma = true;
        if (depth == 0) {
          close = t == "]" ? j : -1;
          break;
        }
      }
      if (close < 0 || close == i + 1 || comma) {
        note(x.offset, RewriteKind::kSkipped, "this dynamic index is not clamped (unusual form)");
        continue;
      }
      const std::string last = std::to_string(x.size - 1);
      Edit open;
      open.offset = x.offset + 1;
      open.text = x.uint_index ? "min(" : "clamp(";
      open.order = 1;
      open.kind = RewriteKind::kIndexClamp;
      open.message = "index clamped to [0, " + last + "]";
      Edit end;
      end.offset = stream_[close]->offset;
      end.text = x.uint_index ? ", " + last + "u)" : ", 0, " + last + ")";
      end.order = 0;
      end.kind = RewriteKind::kIndexClamp;
      edits.push_back(std::move(open));
      edits.push_back(std::move(end));
    }
  }

  const std::string& text_;
  WebglOptions options_;
  Lines lines_;
  UserRegion user_;
  glsl::Scan scan_;
  std::vector<const Token*> stream_;  // active tokens of the user's region
  std::vector<Edit> precision_;
  std::string analysed_;
  std::vector<RewriteNote> notes_;
};

}  // namespace

Rewrite apply_webgl_semantics(const std::string& wrapped_text, const WebglOptions& options) {
  Rewriter rewriter(wrapped_text, options);
  if (!rewriter.structural_wanted()) return rewriter.finish(nullptr);
  ensure_glslang_initialised();
  glslang::TShader shader(EShLangFragment);
  const bool parsed = parse_fragment(shader, rewriter.analysed());
  return rewriter.finish(parsed ? &shader : nullptr);
}

FrontEnd rewrite_and_validate(const std::string& wrapped_text, const WebglOptions& options,
                              const std::function<void(const Rewrite&)>& on_rewrite) {
  Rewriter rewriter(wrapped_text, options);
  FrontEnd out;
  if (!rewriter.structural_wanted()) {
    // The precision rewrite needs no parse: hand it over first.
    out.rewrite = rewriter.finish(nullptr);
    if (on_rewrite) on_rewrite(out.rewrite);
    out.validation = validate_fragment(rewriter.analysed());
    return out;
  }
  out.validation = validate_fragment(rewriter.analysed(), [&](glslang::TShader& shader, bool ok) {
    out.rewrite = rewriter.finish(ok ? &shader : nullptr);
    if (on_rewrite) on_rewrite(out.rewrite);
  });
  return out;
}

}  // namespace toyrun
