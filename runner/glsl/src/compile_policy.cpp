#include "toyrun/compile_policy.hpp"

#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include <glslang/Public/ResourceLimits.h>

namespace toyrun {

Result<OptRequest> parse_opt_request(const std::string& text) {
  if (text == "auto") return OptRequest::kAuto;
  if (text == "full") return OptRequest::kFull;
  if (text == "fast") return OptRequest::kFast;
  if (text == "nounroll") return OptRequest::kNoUnroll;
  return make_error(ErrorKind::kUsage,
                    text + ": expected auto, full, fast or nounroll");
}

const char* to_string(OptRequest request) {
  switch (request) {
    case OptRequest::kAuto:
      return "auto";
    case OptRequest::kFull:
      return "full";
    case OptRequest::kFast:
      return "fast";
    case OptRequest::kNoUnroll:
      return "nounroll";
  }
  return "?";
}

const char* to_string(LlvmOpt opt) { return opt == LlvmOpt::kFast ? "fast" : "full"; }

std::string to_string(const CompileMode& mode) {
  if (!mode.no_unroll) return to_string(mode.llvm);
  return mode.llvm == LlvmOpt::kFast ? "nounroll+fast" : "nounroll";
}

// =============================================================================================
// The estimator: a tokenizer and a statement-level parser of (preprocessed) GLSL, enough to see
// functions, loops, ifs, switches, array declarations and calls.
namespace {

enum class Tok { kIdent, kNumber, kPunct, kEnd };

struct Token {
  Tok kind;
  std::string text;
};

std::vector<Token> tokenize(const std::string& src) {
  std::vector<Token> out;
  size_t i = 0, n = src.size();
  bool line_start = true;
  while (i < n) {
    char c = src[i];
    if (c == '\n') {
      line_start = true;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (line_start && c == '#') {  // a directive left by the preprocessor (#version, #line...)
      while (i < n && src[i] != '\n') ++i;
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < n && src[i + 1] == '/') {
      while (i < n && src[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && src[i + 1] == '*') {
      size_t e = src.find("*/", i + 2);
      i = e == std::string::npos ? n : e + 2;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t s = i;
      while (i < n && (std::isalnum(static_cast<unsigned char>(src[i])) || src[i] == '_')) ++i;
      out.push_back({Tok::kIdent, src.substr(s, i - s)});
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(src[i + 1])))) {
      size_t s = i;
      while (i < n && (std::isalnum(static_cast<unsigned char>(src[i])) || src[i] == '.' ||
                       ((src[i] == '+' || src[i] == '-') &&
                        (src[i - 1] == 'e' || src[i - 1] == 'E'))))
        ++i;
      out.push_back({Tok::kNumber, src.substr(s, i - s)});
      continue;
    }
    static const char* const kMulti[] = {"<<=", ">>=", "++", "--", "<=", ">=", "==", "!=", "&&",
                                         "||", "^^", "+=", "-=", "*=", "/=", "%=", "&=", "|=",
                                         "^=", "<<", ">>"};
    bool matched = false;
    for (const char* m : kMulti) {
      size_t len = std::char_traits<char>::length(m);
      if (src.compare(i, len, m) == 0) {
        out.push_back({Tok::kPunct, m});
        i += len;
        matched = true;
        break;
      }
    }
    if (!matched) out.push_back({Tok::kPunct, std::string(1, c)}), ++i;
  }
  out.push_back({Tok::kEnd, ""});
  return out;
}

bool is_type_name(const std::string& s) {
  static const std::set<std::string> kTypes = {
      "void",   "bool",   "int",    "uint",   "float",  "vec2",   "vec3",   "vec4",
      "bvec2",  "bvec3",  "bvec4",  "ivec2",  "ivec3",  "ivec4",  "uvec2",  "uvec3",
      "uvec4",  "mat2",   "mat3",   "mat4",   "mat2x2", "mat2x3", "mat2x4", "mat3x2",
      "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4", "sampler2D", "samplerCube",
      "sampler3D", "sampler2DArray", "isampler2D", "usampler2D", "sampler2DShadow"};
  return kTypes.count(s) != 0;
}

bool is_qualifier(const std::string& s) {
  static const std::set<std::string> kQualifiers = {
      "const",   "uniform", "in",     "out",      "inout",       "highp", "mediump", "lowp",
      "flat",    "smooth",  "centroid", "invariant", "precision", "layout"};
  return kQualifiers.count(s) != 0;
}

// Cost in ops of a built-in function call (the arguments are counted separately).
double builtin_cost(const std::string& name) {
  static const std::map<std::string, double> kCost = {
      {"abs", 1},       {"sign", 1},        {"floor", 1},     {"ceil", 1},     {"fract", 1},
      {"trunc", 1},     {"round", 1},       {"min", 1},       {"max", 1},      {"clamp", 2},
      {"mix", 2},       {"step", 1},        {"smoothstep", 4}, {"mod", 2},     {"sqrt", 2},
      {"inversesqrt", 2}, {"dot", 2},       {"length", 3},    {"distance", 4}, {"normalize", 4},
      {"cross", 3},     {"reflect", 4},     {"refract", 8},   {"faceforward", 3},
      {"sin", 8},       {"cos", 8},         {"tan", 10},      {"asin", 10},    {"acos", 10},
      {"atan", 12},     {"sinh", 10},       {"cosh", 10},     {"tanh", 10},    {"exp", 6},
      {"exp2", 5},      {"log", 6},         {"log2", 5},      {"pow", 10},     {"texture", 24},
      {"textureLod", 24}, {"textureGrad", 30}, {"texelFetch", 12}, {"textureSize", 1},
      {"dFdx", 2},      {"dFdy", 2},        {"fwidth", 4},    {"all", 1},      {"any", 1},
      {"not", 1},       {"lessThan", 1},    {"greaterThan", 1}, {"equal", 1},  {"notEqual", 1},
      {"lessThanEqual", 1}, {"greaterThanEqual", 1}, {"transpose", 1}, {"inverse", 20},
      {"determinant", 6}, {"outerProduct", 3}, {"matrixCompMult", 1}, {"floatBitsToInt", 0},
      {"intBitsToFloat", 0}, {"floatBitsToUint", 0}, {"uintBitsToFloat", 0},
      {"packHalf2x16", 4}, {"unpackHalf2x16", 4}, {"isnan", 1}, {"isinf", 1}};
  auto it = kCost.find(name);
  return it == kCost.end() ? -1 : it->second;
}

// A straight-line-region summary: `size` ops of code, of which the largest basic block is what
// matters for LLVM's back end. A kept loop splits the code into separate blocks.
struct Seg {
  double size = 0;
  bool split = false;
  double head = 0, tail = 0, inner = 0;  // when split: open block before, after, largest inside
};

Seg straight(double ops) { return Seg{ops, false, 0, 0, 0}; }

double largest(const Seg& s) { return s.split ? std::max({s.head, s.tail, s.inner}) : s.size; }

Seg concat(const Seg& a, const Seg& b) {
  if (!a.split && !b.split) return straight(a.size + b.size);
  Seg r;
  r.size = a.size + b.size;
  r.split = true;
  if (!a.split) {
    r.head = a.size + b.head;
    r.tail = b.tail;
    r.inner = b.inner;
  } else if (!b.split) {
    r.head = a.head;
    r.tail = a.tail + b.size;
    r.inner = a.inner;
  } else {
    r.head = a.head;
    r.tail = b.tail;
    r.inner = std::max({a.inner, b.inner, a.tail + b.head});
  }
  return r;
}

// A loop that stays a loop: its body is a block of its own.
Seg kept_loop(const Seg& body) {
  Seg r;
  r.size = body.size;
  r.split = true;
  r.inner = largest(body);
  return r;
}

struct Counts {
  int unrolled = 0, forced = 0, kept = 0;
  void add(const Counts& o, int times = 1) {
    unrolled += o.unrolled * times;
    forced += o.forced * times;
    kept += o.kept * times;
  }
};

struct Analysis {
  Seg seg;
  double exec = 0;  // ops executed per pixel
  Counts counts;
  bool exits = false;      // break / continue / return / discard reaching the enclosing loop
  std::set<std::string> indexed;  // arrays indexed as name[ident]: "name#ident"
};

struct ArrayInfo {
  int size = -1;
  bool constant = false;  // const or uniform: becomes a uniform, not a temporary
  bool parameter = false;  // a function's array parameter: a copy, a temporary once inlined
};

struct Function {
  size_t body_begin = 0, body_end = 0;  // token range of the body, braces excluded
  std::map<std::string, ArrayInfo> arrays;  // local arrays and array parameters
};

// Integer constant expression (literals, + - * / %, parentheses, unary minus).
class ConstEval {
 public:
  ConstEval(const std::vector<Token>& t, size_t b, size_t e) : t_(t), p_(b), e_(e) {}
  std::optional<long> eval() {
    auto v = sum();
    if (!v || p_ != e_) return std::nullopt;
    return v;
  }

 private:
  std::optional<long> sum() {
    auto v = product();
    while (v && p_ < e_ && (t_[p_].text == "+" || t_[p_].text == "-")) {
      bool plus = t_[p_++].text == "+";
      auto r = product();
      if (!r) return std::nullopt;
      v = plus ? *v + *r : *v - *r;
    }
    return v;
  }
  std::optional<long> product() {
    auto v = unary();
    while (v && p_ < e_ && (t_[p_].text == "*" || t_[p_].text == "/" || t_[p_].text == "%")) {
      std::string op = t_[p_++].text;
      auto r = unary();
      if (!r || ((op == "/" || op == "%") && *r == 0)) return std::nullopt;
      v = op == "*" ? *v * *r : op == "/" ? *v / *r : *v % *r;
    }
    return v;
  }
  std::optional<long> unary() {
    if (p_ >= e_) return std::nullopt;
    if (t_[p_].text == "-") {
      ++p_;
      auto v = unary();
      return v ? std::optional<long>(-*v) : std::nullopt;
    }
    if (t_[p_].text == "+") return ++p_, unary();
    if (t_[p_].text == "(") {
      ++p_;
      auto v = sum();
      if (!v || p_ >= e_ || t_[p_].text != ")") return std::nullopt;
      ++p_;
      return v;
    }
    if (t_[p_].kind == Tok::kNumber) {
      const std::string& s = t_[p_].text;
      if (s.find_first_of(".eE") != std::string::npos && s.find("0x") != 0) return std::nullopt;
      ++p_;
      try {
        std::string digits = s;
        if (!digits.empty() && (digits.back() == 'u' || digits.back() == 'U')) digits.pop_back();
        return std::stol(digits, nullptr, 0);
      } catch (...) {
        return std::nullopt;
      }
    }
    return std::nullopt;
  }
  const std::vector<Token>& t_;
  size_t p_, e_;
};

class Estimator {
 public:
  Estimator(const std::string& src, bool no_unroll) : t_(tokenize(src)), no_unroll_(no_unroll) {}

  CompileWeight run() {
    scan_top_level();
    find_writes();
    CompileWeight w;
    w.functions = static_cast<int>(functions_.size());
    std::string entry = functions_.count("main") ? "main" : "mainImage";
    if (!functions_.count(entry)) return w;
    Analysis a = call(entry);
    w.code_ops = a.seg.size;
    w.largest_block = largest(a.seg);
    w.executed_ops = a.exec;
    w.loops_unrolled = a.counts.unrolled;
    w.loops_forced = a.counts.forced;
    w.loops_kept = a.counts.kept;
    return w;
  }

 private:
  const std::string& text(size_t i) const { return t_[std::min(i, t_.size() - 1)].text; }
  bool is(size_t i, const char* s) const { return text(i) == s; }

  // Index just past the bracket matching the one at `i` ("(", "[" or "{").
  size_t match(size_t i) const {
    const std::string open = text(i);
    const std::string close = open == "(" ? ")" : open == "[" ? "]" : "}";
    int depth = 0;
    for (size_t k = i; k < t_.size(); ++k) {
      if (t_[k].text == open) ++depth;
      if (t_[k].text == close && --depth == 0) return k + 1;
    }
    return t_.size() - 1;
  }

  // Declarations `[qualifiers] TYPE name [ [N] ] [= ...] (, name [ [N] ] ...)* ;` starting at
  // `i` (the type or first qualifier); records arrays into `arrays`. Returns the index after
  // the statement's ';' (or `i` if this is not a declaration).
  size_t parse_declaration(size_t i, size_t end, std::map<std::string, ArrayInfo>& arrays,
                           bool* is_decl) {
    size_t k = i;
    bool constant = false;
    while (k < end && is_qualifier(text(k))) {
      if (is(k, "const") || is(k, "uniform")) constant = true;
      ++k;
    }
    *is_decl = false;
    if (k >= end || !(is_type_name(text(k)) || struct_names_.count(text(k)))) return i;
    ++k;
    int type_size = -1;  // `float[4] name` form
    if (is(k, "[")) {
      size_t e = match(k);
      if (auto v = ConstEval(t_, k + 1, e - 1).eval()) type_size = static_cast<int>(*v);
      k = e;
    }
    if (t_[k].kind != Tok::kIdent) return i;
    *is_decl = true;
    while (k < end) {
      std::string name = text(k++);
      int size = type_size;
      if (is(k, "[")) {
        size_t e = match(k);
        if (auto v = ConstEval(t_, k + 1, e - 1).eval()) size = static_cast<int>(*v);
        k = e;
      }
      if (size > 0) arrays[name] = ArrayInfo{size, constant};
      // skip an initializer
      int depth = 0;
      while (k < end) {
        const std::string& s = text(k);
        if (s == "(" || s == "[" || s == "{") ++depth;
        if (s == ")" || s == "]" || s == "}") --depth;
        if (depth == 0 && (s == "," || s == ";")) break;
        ++k;
      }
      if (k < end && is(k, ",") && t_[k + 1].kind == Tok::kIdent) {
        ++k;
        continue;
      }
      break;
    }
    while (k < end && !is(k, ";")) ++k;
    return k + 1;
  }

  void scan_top_level() {
    size_t i = 0, n = t_.size() - 1;
    while (i < n) {
      if (is(i, "struct")) {
        if (t_[i + 1].kind == Tok::kIdent) struct_names_.insert(text(i + 1));
        size_t b = i;
        while (b < n && !is(b, "{")) ++b;
        i = match(b);
        while (i < n && !is(i, ";")) ++i;
        ++i;
        continue;
      }
      if (is(i, "precision")) {
        while (i < n && !is(i, ";")) ++i;
        ++i;
        continue;
      }
      // function definition or prototype: [qualifiers] TYPE NAME ( ... ) { ... } | ;
      size_t k = i;
      while (k < n && is_qualifier(text(k))) ++k;
      if ((is_type_name(text(k)) || struct_names_.count(text(k))) &&
          t_[k + 1].kind == Tok::kIdent && is(k + 2, "(")) {
        std::string name = text(k + 1);
        size_t params_end = match(k + 2);
        if (is(params_end, "{")) {
          Function f;
          f.body_begin = params_end + 1;
          f.body_end = match(params_end) - 1;
          // array parameters: TYPE name [N]
          for (size_t p = k + 3; p + 1 < params_end; ++p) {
            if (t_[p].kind == Tok::kIdent && is(p + 1, "[") &&
                (is_type_name(text(p - 1)) || struct_names_.count(text(p - 1)))) {
              size_t e = match(p + 1);
              if (auto v = ConstEval(t_, p + 2, e - 1).eval())
                f.arrays[text(p)] = ArrayInfo{static_cast<int>(*v), false, true};
            }
          }
          scan_local_arrays(f);
          functions_[name] = f;
          i = f.body_end + 1;
        } else {
          i = params_end + 1;
        }
        continue;
      }
      bool decl = false;
      size_t next = parse_declaration(i, n, globals_, &decl);
      i = decl ? next : i + 1;
    }
  }

  void scan_local_arrays(Function& f) {
    for (size_t k = f.body_begin; k < f.body_end; ++k) {
      bool at_statement_start = k == f.body_begin || is(k - 1, ";") || is(k - 1, "{") ||
                                is(k - 1, "}") || is(k - 1, "(");
      if (!at_statement_start) continue;
      if (!(is_qualifier(text(k)) || is_type_name(text(k)) || struct_names_.count(text(k))))
        continue;
      bool decl = false;
      size_t next = parse_declaration(k, f.body_end, f.arrays, &decl);
      if (decl) k = next - 1;
    }
  }

  // Arrays written anywhere (name[...] op= or name = or ++/--): the others are constant.
  void find_writes() {
    for (size_t k = 0; k + 1 < t_.size(); ++k) {
      if (t_[k].kind != Tok::kIdent) continue;
      size_t e = k + 1;
      if (is(e, "[")) e = match(e);
      while (is(e, ".") && t_[e + 1].kind == Tok::kIdent) e += 2;
      const std::string& op = text(e);
      bool assign = op == "=" || op == "+=" || op == "-=" || op == "*=" || op == "/=" ||
                    op == "%=" || op == "++" || op == "--";
      bool pre = k > 0 && (is(k - 1, "++") || is(k - 1, "--"));
      if ((assign && e != k + 1) || (assign && op != "=") || pre) written_.insert(text(k));
      if (assign && op == "=" && e == k + 1) {
        // `name = ...`: a write unless this is the declaration's own initializer
        bool decl = k > 0 && (is_type_name(text(k - 1)) || struct_names_.count(text(k - 1)) ||
                              is(k - 1, ","));
        if (!decl) written_.insert(text(k));
      }
    }
  }

  // An array that is a temporary when NIR unrolls: a local or non-const global that is written
  // somewhere (Mesa turns never-written ones into uniforms), or an array parameter.
  bool runtime_array(const Function& f, const std::string& name, int* size) const {
    const ArrayInfo* info = nullptr;
    if (auto it = f.arrays.find(name); it != f.arrays.end()) {
      info = &it->second;
    } else if (auto g = globals_.find(name); g != globals_.end()) {
      info = &g->second;
    }
    if (info == nullptr || info->constant) return false;
    *size = info->size;
    return info->parameter || written_.count(name) != 0;
  }

  Analysis call(const std::string& name) {
    if (auto it = memo_.find(name); it != memo_.end()) return it->second;
    if (active_.count(name)) return Analysis{};  // recursion is not GLSL; be safe
    active_.insert(name);
    const Function& f = functions_.at(name);
    Analysis a = block(f, f.body_begin, f.body_end);
    a.exits = false;  // a return ends the function, not an enclosing loop of the caller
    active_.erase(name);
    memo_[name] = a;
    return a;
  }

  // Cost of an expression (token range): operators, built-ins, inlined user calls.
  Analysis expression(const Function& f, size_t b, size_t e) {
    Analysis a;
    double ops = 0;
    for (size_t k = b; k < e; ++k) {
      const Token& t = t_[k];
      if (t.kind == Tok::kIdent && is(k + 1, "(")) {
        if (functions_.count(t.text)) {
          Analysis c = call(t.text);
          a.seg = concat(a.seg, straight(ops));
          a.exec += ops;
          ops = 0;
          a.seg = concat(a.seg, c.seg);
          a.exec += c.exec;
          a.counts.add(c.counts);
          continue;
        }
        double bc = builtin_cost(t.text);
        ops += bc >= 0 ? bc : 0.5;  // constructors (vec3(...)) and unknown names
        continue;
      }
      if (t.kind == Tok::kIdent && is(k + 1, "[") && k + 3 < e && t_[k + 2].kind == Tok::kIdent &&
          is(k + 3, "]")) {
        a.indexed.insert(t.text + "#" + text(k + 2));
      }
      if (t.kind != Tok::kPunct) continue;
      const std::string& s = t.text;
      if (s == "+" || s == "-" || s == "*" || s == "/" || s == "%" || s == "<" || s == ">" ||
          s == "<=" || s == ">=" || s == "==" || s == "!=" || s == "&&" || s == "||" ||
          s == "?" || s == "!" || s == "+=" || s == "-=" || s == "*=" || s == "/=" ||
          s == "%=" || s == "++" || s == "--" || s == "&" || s == "|" || s == "^" ||
          s == "<<" || s == ">>") {
        ops += 1;
      } else if (s == "[") {
        ops += 0.5;
      }
    }
    a.seg = concat(a.seg, straight(ops));
    a.exec += ops;
    (void)f;
    return a;
  }

  static void merge_into(Analysis& into, const Analysis& a) {
    into.seg = concat(into.seg, a.seg);
    into.exec += a.exec;
    into.counts.add(a.counts);
    into.exits |= a.exits;
    into.indexed.insert(a.indexed.begin(), a.indexed.end());
  }

  Analysis block(const Function& f, size_t b, size_t e) {
    Analysis a;
    size_t k = b;
    while (k < e) {
      size_t next = k;
      Analysis s = statement(f, k, e, &next);
      merge_into(a, s);
      k = std::max(next, k + 1);
    }
    return a;
  }

  // One statement starting at `k`; sets *next past it.
  Analysis statement(const Function& f, size_t k, size_t e, size_t* next) {
    const std::string& s = text(k);
    if (s == "{") {
      size_t close = match(k);
      *next = close;
      return block(f, k + 1, close - 1);
    }
    if (s == ";") {
      *next = k + 1;
      return Analysis{};
    }
    if (s == "for" && is(k + 1, "(")) return for_loop(f, k, e, next);
    if (s == "while" && is(k + 1, "(")) {
      size_t ce = match(k + 1);
      Analysis cond = expression(f, k + 2, ce - 1);
      Analysis body = statement(f, ce, e, next);
      merge_into(cond, body);
      return kept(cond, kKeptLoopTripsGuess);
    }
    if (s == "do") {
      Analysis body = statement(f, k + 1, e, next);
      size_t w = *next;  // "while" "(" ... ")" ";"
      if (is(w, "while") && is(w + 1, "(")) {
        size_t ce = match(w + 1);
        merge_into(body, expression(f, w + 2, ce - 1));
        *next = ce + (is(ce, ";") ? 1 : 0);
      }
      return kept(body, kKeptLoopTripsGuess);
    }
    if (s == "if" && is(k + 1, "(")) {
      size_t ce = match(k + 1);
      Analysis a = expression(f, k + 2, ce - 1);
      a.seg = concat(a.seg, straight(1));
      a.exec += 1;
      merge_into(a, statement(f, ce, e, next));
      if (is(*next, "else")) merge_into(a, statement(f, *next + 1, e, next));
      return a;
    }
    if (s == "switch" && is(k + 1, "(")) {
      size_t ce = match(k + 1);
      Analysis a = expression(f, k + 2, ce - 1);
      if (!is(ce, "{")) {
        *next = ce;
        return a;
      }
      size_t close = match(ce);
      *next = close;
      // cases: each label costs a compare; the bodies all count (masked execution); a `break`
      // inside a switch ends the case, not a loop
      Analysis body;
      size_t p = ce + 1;
      while (p < close - 1) {
        if (is(p, "case") || is(p, "default")) {
          while (p < close - 1 && !is(p, ":")) ++p;
          body.seg = concat(body.seg, straight(2));
          body.exec += 2;
          ++p;
          continue;
        }
        if (is(p, "break") && is(p + 1, ";")) {
          p += 2;
          continue;
        }
        size_t n2 = p;
        merge_into(body, statement(f, p, close - 1, &n2));
        p = std::max(n2, p + 1);
      }
      merge_into(a, body);
      return a;
    }
    if (s == "break" || s == "continue" || s == "discard") {
      *next = k + 1;
      while (*next < e && !is(*next, ";")) ++*next;
      ++*next;
      Analysis a;
      a.exits = true;
      return a;
    }
    if (s == "return") {
      size_t p = k + 1;
      while (p < e && !is(p, ";")) ++p;
      Analysis a = expression(f, k + 1, p);
      a.exits = true;
      *next = p + 1;
      return a;
    }
    // declaration or expression statement, up to ';' at depth 0
    size_t p = k;
    int depth = 0;
    while (p < e) {
      const std::string& q = text(p);
      if (q == "(" || q == "[" || q == "{") ++depth;
      if (q == ")" || q == "]" || q == "}") --depth;
      if (depth <= 0 && q == ";") break;
      ++p;
    }
    *next = p + 1;
    return expression(f, k, p);
  }

  Analysis kept(Analysis body, long trips) {
    Analysis a;
    a.seg = kept_loop(body.seg);
    a.exec = body.exec * static_cast<double>(trips);
    a.counts = body.counts;
    a.counts.kept += 1;
    a.indexed = std::move(body.indexed);
    return a;
  }

  Analysis for_loop(const Function& f, size_t k, size_t e, size_t* next) {
    size_t open = k + 1, close = match(open);
    // split the header at depth-0 ';'
    std::vector<size_t> semis;
    int depth = 0;
    for (size_t p = open + 1; p < close - 1; ++p) {
      if (is(p, "(") || is(p, "[")) ++depth;
      if (is(p, ")") || is(p, "]")) --depth;
      if (depth == 0 && is(p, ";")) semis.push_back(p);
    }
    Analysis body = statement(f, close, e, next);
    if (semis.size() != 2) return kept(body, kKeptLoopTripsGuess);
    size_t init_b = open + 1, init_e = semis[0], cond_b = semis[0] + 1, cond_e = semis[1],
           inc_b = semis[1] + 1, inc_e = close - 1;
    Analysis header = expression(f, cond_b, cond_e);
    merge_into(header, expression(f, inc_b, inc_e));

    // induction variable and start: [int] i = A [, ...]
    std::string var;
    std::optional<long> start;
    size_t p = init_b;
    while (p < init_e && (is_qualifier(text(p)) || is_type_name(text(p)))) ++p;
    if (p < init_e && t_[p].kind == Tok::kIdent && is(p + 1, "=")) {
      var = text(p);
      size_t ve = p + 2;
      int d = 0;
      while (ve < init_e && !(d == 0 && is(ve, ","))) {
        if (is(ve, "(")) ++d;
        if (is(ve, ")")) --d;
        ++ve;
      }
      start = ConstEval(t_, p + 2, ve).eval();
    }
    // condition: var OP B, nothing else
    std::optional<long> bound;
    std::string cmp;
    if (!var.empty() && cond_e > cond_b + 2 && text(cond_b) == var) {
      cmp = text(cond_b + 1);
      if (cmp == "<" || cmp == "<=" || cmp == ">" || cmp == ">=" || cmp == "!=")
        bound = ConstEval(t_, cond_b + 2, cond_e).eval();
    }
    // increment: var++ / ++var / var += c / var-- / var -= c (possibly among comma parts)
    std::optional<long> step;
    for (size_t q = inc_b; q < inc_e; ++q) {
      if (text(q) != var) continue;
      if (is(q + 1, "++") || (q > inc_b && is(q - 1, "++"))) step = 1;
      if (is(q + 1, "--") || (q > inc_b && is(q - 1, "--"))) step = -1;
      if (is(q + 1, "+=") || is(q + 1, "-=")) {
        size_t ve = q + 2;
        while (ve < inc_e && !is(ve, ",")) ++ve;
        if (auto c = ConstEval(t_, q + 2, ve).eval()) step = is(q + 1, "+=") ? *c : -*c;
      }
    }
    long trips = -1;
    if (start && bound && step && *step != 0) {
      long a = *start, b = *bound, s = *step;
      if (cmp == "<" && s > 0) trips = b > a ? (b - a + s - 1) / s : 0;
      if (cmp == "<=" && s > 0) trips = b >= a ? (b - a) / s + 1 : 0;
      if (cmp == ">" && s < 0) trips = a > b ? (a - b + (-s) - 1) / (-s) : 0;
      if (cmp == ">=" && s < 0) trips = a >= b ? (a - b) / (-s) + 1 : 0;
      if (cmp == "!=" && s != 0 && (b - a) % s == 0 && (b - a) / s >= 0) trips = (b - a) / s;
    }
    Analysis whole = header;
    merge_into(whole, body);
    whole.seg = body.seg.split ? whole.seg : straight(header.seg.size + body.seg.size);
    bool unrollable = !no_unroll_ && trips >= 0 && trips <= kMaxUnrollIterations &&
                      !body.exits && !whole.seg.split;
    // how often a kept loop's body runs: its trip count if known and nothing leaves early
    long kept_trips = trips >= 0 && !body.exits ? trips
                      : trips >= 0              ? std::min<long>(trips, kKeptLoopTripsGuess)
                                                : kKeptLoopTripsGuess;
    if (!unrollable) {
      Analysis a = kept(whole, kept_trips);
      a.exits = false;
      return a;
    }
    bool forced = false;
    for (const std::string& key : whole.indexed) {
      size_t hash = key.find('#');
      if (key.substr(hash + 1) != var) continue;
      int size = -1;
      if (runtime_array(f, key.substr(0, hash), &size) && size == trips) forced = true;
    }
    bool small = whole.seg.size * kNirInstrPerOp * static_cast<double>(trips) <=
                 kMaxUnrollIterations * kUnrollCostLimit;
    if (!forced && !small) {
      Analysis a = kept(whole, kept_trips);
      a.exits = false;
      return a;
    }
    Analysis a;
    a.seg = straight(whole.seg.size * static_cast<double>(trips) +
                     (init_e > init_b ? 1 : 0));
    a.exec = whole.exec * static_cast<double>(trips);
    a.counts.add(whole.counts, static_cast<int>(trips));
    a.counts.unrolled += 1;
    if (forced) a.counts.forced += 1;
    // indices by this counter become constants; others stay visible to enclosing loops
    for (const std::string& key : whole.indexed)
      if (key.substr(key.find('#') + 1) != var) a.indexed.insert(key);
    return a;
  }

  // NIR's loop analysis counts (vector) instructions; an op here is about one of them. (Checked
  // on gaussian_fbm.glsl: its 5-octave fbm loop unrolls, ~50 ops an iteration.)
  static constexpr double kNirInstrPerOp = 1.0;

  std::vector<Token> t_;
  std::set<std::string> struct_names_;
  std::map<std::string, ArrayInfo> globals_;
  std::map<std::string, Function> functions_;
  std::set<std::string> written_;
  std::map<std::string, Analysis> memo_;
  std::set<std::string> active_;
  bool no_unroll_ = false;
};

}  // namespace

CompileWeight estimate_compile_weight(const std::string& preprocessed) {
  CompileWeight w = Estimator(preprocessed, false).run();
  w.rolled_block = Estimator(preprocessed, true).run().largest_block;
  return w;
}

Result<std::string> preprocess_for_estimate(const std::string& wrapped) {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
  glslang::TShader shader(EShLangFragment);
  const char* text = wrapped.c_str();
  shader.setStrings(&text, 1);
  std::string out;
  glslang::TShader::ForbidIncluder includer;
  if (!shader.preprocess(GetDefaultResources(), 300, EEsProfile, false, false,
                         EShMsgDefault, &out, includer)) {
    return make_error(ErrorKind::kCompile, std::string("preprocessing failed: ") +
                                               shader.getInfoLog());
  }
  return out;
}

// =============================================================================================
UnrollDefeat defeat_unrolling(const std::string& code) {
  UnrollDefeat r;
  std::string& out = r.code;
  out.reserve(code.size() + 64);
  size_t i = 0, n = code.size();
  bool line_start = true;
  auto ident_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  auto skip_space_and_comments = [&](size_t k) {
    while (k < n) {
      if (std::isspace(static_cast<unsigned char>(code[k]))) {
        ++k;
      } else if (code.compare(k, 2, "//") == 0) {
        while (k < n && code[k] != '\n') ++k;
      } else if (code.compare(k, 2, "/*") == 0) {
        size_t e = code.find("*/", k + 2);
        k = e == std::string::npos ? n : e + 2;
      } else {
        break;
      }
    }
    return k;
  };
  auto read_ident = [&](size_t k, std::string* id) {
    size_t s = k;
    while (k < n && ident_char(code[k])) ++k;
    *id = code.substr(s, k - s);
    return k;
  };
  while (i < n) {
    char c = code[i];
    if (c == '\n') {
      line_start = true;
      out += c;
      ++i;
      continue;
    }
    if (line_start && std::isspace(static_cast<unsigned char>(c))) {
      out += c;
      ++i;
      continue;
    }
    if (line_start && c == '#') {  // a directive, with its continuation lines
      while (i < n && code[i] != '\n') {
        if (code[i] == '\\' && i + 1 < n && code[i + 1] == '\n') out += code[i++];
        out += code[i++];
      }
      continue;
    }
    line_start = false;
    if (code.compare(i, 2, "//") == 0) {
      while (i < n && code[i] != '\n') out += code[i++];
      continue;
    }
    if (code.compare(i, 2, "/*") == 0) {
      size_t e = code.find("*/", i + 2);
      e = e == std::string::npos ? n : e + 2;
      out.append(code, i, e - i);
      i = e;
      continue;
    }
    if (!ident_char(c)) {
      out += c;
      ++i;
      continue;
    }
    std::string word;
    size_t after = read_ident(i, &word);
    bool is_for = word == "for" && (i == 0 || !ident_char(code[i - 1]));
    size_t paren = is_for ? skip_space_and_comments(after) : n;
    if (!is_for || paren >= n || code[paren] != '(') {
      out.append(code, i, after - i);
      i = after;
      continue;
    }
    // for ( [qualifiers] TYPE NAME = E [, ...] ; ...
    size_t k = skip_space_and_comments(paren + 1);
    std::string type, name;
    for (;;) {
      std::string w;
      size_t e = read_ident(k, &w);
      if (w.empty() || !(is_qualifier(w))) break;
      k = skip_space_and_comments(e);
    }
    size_t type_end = read_ident(k, &type);
    size_t name_at = skip_space_and_comments(type_end);
    size_t name_end = read_ident(name_at, &name);
    size_t eq = skip_space_and_comments(name_end);
    bool ok = (type == "int" || type == "uint" || type == "float") && !name.empty() && eq < n &&
              code[eq] == '=' && (eq + 1 >= n || code[eq + 1] != '=');
    size_t expr_begin = ok ? skip_space_and_comments(eq + 1) : n;
    size_t expr_end = expr_begin;
    if (ok) {  // up to ',' or ';' at depth 0
      int depth = 0;
      while (expr_end < n) {
        char q = code[expr_end];
        if (q == '(' || q == '[') ++depth;
        if (q == ')' || q == ']') --depth;
        if (depth < 0 || (depth == 0 && (q == ',' || q == ';'))) break;
        ++expr_end;
      }
      while (expr_end > expr_begin && std::isspace(static_cast<unsigned char>(code[expr_end - 1])))
        --expr_end;
      ok = expr_end > expr_begin && expr_end < n && depth == 0;
    }
    if (!ok) {
      out.append(code, i, after - i);
      i = after;
      continue;
    }
    const char* zero = type == "float" ? "float(toyrun_Zero)"
                       : type == "uint" ? "uint(toyrun_Zero)"
                                        : "toyrun_Zero";
    out.append(code, i, expr_begin - i);
    out += '(';
    out.append(code, expr_begin, expr_end - expr_begin);
    out += ") + ";
    out += zero;
    i = expr_end;
    ++r.loops;
  }
  return r;
}

CompilePrediction predict_compile(const CompileWeight& w, const CompileCostModel& m,
                                  double pixels) {
  auto kops = [](double ops) { return std::max(0.0, ops) / 1000.0; };
  CompilePrediction p;
  p.full_s = m.full_base_s + m.full_coef_s * std::pow(kops(w.largest_block), m.full_exp);
  p.fast_s = m.fast_base_s + m.fast_coef_s * std::pow(kops(w.largest_block), m.fast_exp);
  p.nounroll_s = m.full_base_s + m.full_coef_s * std::pow(kops(w.rolled_block), m.full_exp);
  p.frame_full_s = m.frame_s_per_op_pixel * std::max(0.0, w.executed_ops) * pixels;
  return p;
}

namespace {

bool has_flag(const std::string& list, const std::string& flag) {
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item == flag) return true;
  }
  return false;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, s < 10 ? "%.2f s" : "%.0f s", s);
  return b;
}

}  // namespace

CompileDecision decide_compile_policy(OptRequest request, const Workload& workload,
                                      const std::optional<CompileWeight>& weight,
                                      const std::string& user_gallivm_perf,
                                      const CompileCostModel& model) {
  CompileDecision d;
  if (weight) d.predicted = predict_compile(*weight, model, workload.pixels);
  const CompilePrediction& p = d.predicted;
  double frame = workload.frame_s > 0 ? workload.frame_s : p.frame_full_s;
  double frame_loss = frame * (model.nounroll_frame_factor - 1.0);
  d.break_even_frames = frame_loss > 0 ? std::max(0.0, p.full_s - p.nounroll_s) / frame_loss : 0;

  if (!user_gallivm_perf.empty()) {
    d.mode.llvm = has_flag(user_gallivm_perf, "nopt") ? LlvmOpt::kFast : LlvmOpt::kFull;
    d.reason = "GALLIVM_PERF=" + user_gallivm_perf + " set by the user";
    return d;
  }
  switch (request) {
    case OptRequest::kFull:
      d.reason = "--opt full";
      return d;
    case OptRequest::kFast:
      d.mode.llvm = LlvmOpt::kFast;
      d.reason = "--opt fast";
      return d;
    case OptRequest::kNoUnroll:
      d.mode.no_unroll = true;
      d.reason = "--opt nounroll";
      return d;
    case OptRequest::kAuto:
      break;
  }
  if (!weight) {
    d.reason = "auto: shader not known before the context; Mesa's default";
    return d;
  }
  std::string predicted = "predicted compile " + seconds(p.full_s) + " full, " +
                          seconds(p.fast_s) + " fast, " + seconds(p.nounroll_s) + " nounroll";
  if (p.full_s < model.negligible_compile_s) {
    d.reason = "auto: light shader (" + predicted + ")";
    return d;
  }
  if (workload.command == Command::kBench) {
    // bench measures frame time: it must measure the code users get (Mesa's default)
    d.reason = "auto: bench times Mesa's default code (" + predicted + ")";
    return d;
  }
  if (workload.exact_pixels) {
    // golden tests: only nopt is known to leave every pixel as it is
    d.mode.llvm = LlvmOpt::kFast;
    d.reason = "auto: exact pixels needed, nopt (" + predicted + ")";
    return d;
  }
  if (workload.command == Command::kView) {
    // interactive: the first picture matters most
    d.mode.no_unroll = true;
    d.precompile_full_in_child = true;
    d.reason = "auto: interactive view of a heavy shader (" + predicted + ")";
    return d;
  }
  // Total time of the run under each mode: compile + frames x frame time.
  double n = static_cast<double>(workload.frames);
  double total_full = p.full_s + n * frame;
  double total_nounroll = p.nounroll_s + n * frame * model.nounroll_frame_factor;
  double total_fast = p.fast_s + n * frame * model.fast_frame_factor_heavy;
  char b[200];
  if (total_nounroll <= total_full && total_nounroll <= total_fast) {
    d.mode.no_unroll = true;
    std::snprintf(b, sizeof b, "auto: %ld frame%s, below the break-even %.0f (", workload.frames,
                  workload.frames == 1 ? "" : "s", d.break_even_frames);
  } else if (total_fast < total_full) {
    d.mode.llvm = LlvmOpt::kFast;
    std::snprintf(b, sizeof b, "auto: %ld frames, nopt cheapest in total (", workload.frames);
  } else {
    std::snprintf(b, sizeof b, "auto: %ld frames, above the break-even %.0f (", workload.frames,
                  d.break_even_frames);
    // A long run that would first wait a long time: start rewritten, precompile kFull beside.
    if (workload.can_switch && p.full_s > model.precompile_above_s) {
      d.mode.no_unroll = true;
      d.precompile_full_in_child = true;
    }
  }
  d.reason = b + predicted + ")";
  return d;
}

std::string gallivm_perf_value(const std::string& existing, bool existing_set, LlvmOpt opt) {
  if (existing_set) return existing;
  return opt == LlvmOpt::kFast ? "nopt" : "";
}

}  // namespace toyrun
