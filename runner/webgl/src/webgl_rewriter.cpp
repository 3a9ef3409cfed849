// The WebGL2 (ANGLE) rewrite. Three sources of knowledge are joined:
//   - glsl::scan: the tokens as written, where they are, which are in skipped #if branches and
//     which identifiers are macros;
//   - a small structural reading of the active tokens: function bodies and their braces,
//     declarations and their declarators (the AST has no node for `float x;`);
//   - glslang's AST: types (array sizes, struct members, what a macro type means), function
//     signatures, dynamic index nodes, and every use of every variable.
// Edits are made only where the three agree; anything else is left alone with a note.
#include <glslang/Public/ShaderLang.h>

#include <set>

#include "toyrun/glslang_parse.hpp"
#include "webgl_rewrite.hpp"

namespace toyrun {
namespace {

using namespace webgl_rewrite;

class Rewriter {
 public:
  Rewriter(const std::string& text, const UserStart& user, const WebglOptions& options)
      : text_(text), options_(options), lines_(text), user_(user) {
    scan_ = glsl::scan(text_);
    for (const Token& t : scan_.tokens) {
      if (t.active && t.offset >= user_.offset) stream_.push_back(&t);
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
    r.user_first_line = user_.line;
    r.user_offset = user_.offset;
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
  int user_line(size_t offset) const { return lines_.line_of(offset) - user_.line + 1; }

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
        if (m.body[i].offset < user_.offset) continue;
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
      if (d.active && d.name == "line" && d.offset >= user_.offset) {
        return whole_note(
            "the code has its own #line directives: only the precision rewrite "
            "applies");
      }
    }
    Lines analysed_lines(analysed_);
    LocMap locs(analysed_lines, precision_, user_);
    const Ast ast = collect_ast(shader.getIntermediate()->getTreeRoot(), locs);
    StructureReading structure = read_structure(text_, stream_, scan_.macros, ast);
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
        if (at != kUnknown && at >= user_.offset) {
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

  void zero_init(const Ast& ast, const StructureReading& st, std::vector<Edit>& edits) {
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
      if (o.offset != kUnknown && o.offset >= user_.offset) {
        note(o.offset, RewriteKind::kSkipped,
             o.name + " is declared where toyrun cannot see it (a macro?): not zero-initialised");
      }
    }
  }

  void out_params(const Ast& ast, const StructureReading& st, std::vector<Edit>& edits) {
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

  void returns(const Ast& ast, const StructureReading& st, std::vector<Edit>& edits) {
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
      if (x.offset == kUnknown || x.offset < user_.offset || !done.insert(x.offset).second)
        continue;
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
  UserStart user_;
  glsl::Scan scan_;
  std::vector<const Token*> stream_;  // active tokens of the user's region
  std::vector<Edit> precision_;
  std::string analysed_;
  std::vector<RewriteNote> notes_;
};
}  // namespace

Rewrite apply_webgl_semantics(const std::string& wrapped_text, const UserStart& user,
                              const WebglOptions& options) {
  Rewriter rewriter(wrapped_text, user, options);
  if (!rewriter.structural_wanted()) return rewriter.finish(nullptr);
  ensure_glslang_initialised();
  glslang::TShader shader(EShLangFragment);
  const bool parsed = parse_fragment(shader, rewriter.analysed());
  return rewriter.finish(parsed ? &shader : nullptr);
}

FrontEnd rewrite_and_validate(const std::string& wrapped_text, const UserStart& user,
                              const WebglOptions& options,
                              const std::function<void(const Rewrite&)>& on_rewrite) {
  Rewriter rewriter(wrapped_text, user, options);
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
