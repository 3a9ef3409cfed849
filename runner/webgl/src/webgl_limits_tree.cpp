// WebGL's limits measured on the expanded tokens (toyrun/webgl_limits.hpp): a lower bound of
// ANGLE's syntax tree depth, the static call graph's depth, and private variable sizes. Each is
// one or two linear walks; nothing recurses.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "webgl_limits_internal.hpp"

namespace toyrun::webgl_limits {

size_t matching(const Stream& s, size_t open) {
  const std::string_view o = s.at(open);
  const std::string_view c = o == "(" ? ")" : o == "[" ? "]" : "}";
  int depth = 0;
  for (size_t i = open; i < s.size(); ++i) {
    depth += s.at(i) == o ? 1 : s.at(i) == c ? -1 : 0;
    if (depth == 0) return i;
  }
  return s.size();
}

namespace {

bool is_keyword(std::string_view t) { return glsl::is_keyword(t); }
bool is_type(std::string_view t) { return glsl::is_builtin_type(t); }

struct FunctionDef {
  std::string_view name;
  size_t name_at, body_begin, body_end;  // the '{' and the '}' of the body
};

struct Names {
  std::unordered_set<std::string_view> functions, structs, consts;
  std::vector<FunctionDef> defs;
};

// User functions (declared at global scope), struct names, and names declared `const` (ANGLE
// folds what they are part of into constants).
Names collect_names(const Stream& s) {
  Names n;
  int braces = 0, parens = 0;
  bool in_const = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const std::string_view t = s.at(i);
    if (t == "struct" && s.ident(i + 1)) n.structs.insert(s.at(i + 1));
    braces += t == "{" ? 1 : t == "}" ? -1 : 0;
    parens += t == "(" ? 1 : t == ")" ? -1 : 0;
    if (parens != 0 || !s.ident(i) || is_keyword(t)) {
      in_const = t == "const" ? parens == 0 : in_const && t != ";";
      continue;
    }
    const std::string_view next = s.at(i + 1);
    if (in_const && (next == "=" || next == "[")) n.consts.insert(t);
    const std::string_view prev = i > 0 ? s.at(i - 1) : "";
    if (braces == 0 && next == "(" && (is_type(prev) || n.structs.count(prev) || prev == "]")) {
      n.functions.insert(t);
      const size_t close = matching(s, i + 1);
      if (s.at(close + 1) == "{") n.defs.push_back({t, i, close + 1, matching(s, close + 1)});
    }
  }
  return n;
}

// --- the syntax tree's depth ------------------------------------------------------------------

int binary_level(std::string_view op) {
  static const std::unordered_map<std::string_view, int> kLevels = {
      {"||", 4},  {"^^", 5}, {"&&", 6}, {"|", 7},   {"^", 8},   {"&", 9},   {"==", 10},
      {"!=", 10}, {"<", 11}, {">", 11}, {"<=", 11}, {">=", 11}, {"<<", 12}, {">>", 12},
      {"+", 13},  {"-", 13}, {"*", 14}, {"/", 14},  {"%", 14}};
  auto it = kLevels.find(op);
  return it == kLevels.end() ? 0 : it->second;
}

bool is_assignment(std::string_view op) {
  return op == "=" || op == "+=" || op == "-=" || op == "*=" || op == "/=" || op == "%=" ||
         op == "<<=" || op == ">>=" || op == "&=" || op == "^=" || op == "|=";
}

// One operand list (a statement, an argument) as the operators come: cnt[p] counts the
// operators of level p (2 assignment, 3 `?`, 4 `||` ... 14 `*`) in the chain now open at that
// level. A chain of left-associative operators of one level is that many nested nodes; what
// follows an assignment or a `?` is inside it (prefix()). An operator whose left side is all
// constant is folded by ANGLE and not counted (nc: a non-constant operand was seen).
struct Run {
  static constexpr int kLevels = 15;
  std::array<int, kLevels> cnt{};
  std::array<int, kLevels> raw{};  // the same, constants counted (what the driver sees)
  std::array<bool, kLevels> nc{};
  int best = 0;   // the deepest chain closed so far
  int unary = 0;  // prefix operators waiting for their operand

  int prefix() const { return cnt[2] + cnt[3]; }
  void close_above(int p) {
    for (int q = kLevels - 1; q >= 4 && q > p; --q) {
      if (cnt[q] > 0) best = std::max(best, prefix() + cnt[q]);
      cnt[q] = raw[q] = 0;
      nc[q] = false;
    }
    if (p < 3) {  // an assignment ends the `?:` before it, a separator everything
      best = std::max(best, prefix());
      cnt[3] = 0;
      nc[3] = false;
    }
    if (p < 2) cnt[2] = 0;
    unary = 0;
  }
  int binary(int p) {  // the chain's length, constants counted
    close_above(p);
    if (nc[p]) ++cnt[p];
    return ++raw[p];
  }
  void ternary(bool question) {
    close_above(3);
    if (question && nc[3]) ++cnt[3];
    nc[3] = false;  // the next `?`'s condition starts here
  }
  void assignment() {
    close_above(2);
    ++cnt[2];
  }
  void operand(bool nonconst, int depth) {
    if (nonconst) {
      nc.fill(true);
      depth += unary;  // a unary operator on a constant is folded
    }
    best = std::max(best, prefix() + depth);
    unary = 0;
  }
  int finish() {
    close_above(1);
    return best;
  }
};

struct Group {
  char kind = 's';  // 's' the statement, '(' parentheses, 'c' a call or constructor, '[' index
  bool user_call = false, control = false, nonconst = false;
  int best = 0;
  Run run;
  void separate() {
    best = std::max(best, run.finish());
    run = Run{};
  }
  int value() {
    separate();
    return best;
  }
};

// Statement depths: the root block is 0, a function definition 1, its body 2, the body's
// statements 3; a bare block is a statement and holds statements one deeper; if/for/while/
// switch/do bodies are two deeper (the control node and its block), without braces as well (ANGLE
// makes the block); an `else` branch is two below its `if`. A declaration or return adds its node.
class DepthWalk {
 public:
  DepthWalk(const Stream& s, const Names& n, const WebglLimits& l) : s_(s), n_(n), l_(l) {}

  std::optional<Violation> run() {
    for (size_t i = 0; i < s_.size() && !v_; ++i) {
      const std::string_view t = s_.at(i);
      if (struct_skip_ > 0) {  // struct and interface block members: no expressions
        struct_skip_ += t == "{" ? 1 : t == "}" ? -1 : 0;
        continue;
      }
      if (t == "{") {
        open_brace(i);
      } else if (t == "}") {
        close_brace();
      } else {
        if (at_start_) start_statement(i);
        if (t == ";") {
          if (groups_.size() > 1) groups_.back().separate();  // a for (;;) header
          if (groups_.size() == 1) end_statement();
        } else if (t == "(" || t == "[") {
          open_group(i);
        } else if (t == ")" || t == "]") {
          close_group(i);
        } else if (t == ",") {
          groups_.back().separate();
          after_operand_ = false;
        } else {
          token(i);
        }
      }
    }
    return v_;
  }

 private:
  struct Brace {
    int inner;         // the depth of the statements inside
    int last_if = -1;  // the depth of the last `if` statement here, for an `else`
  };

  void check(int depth, size_t at) {
    if (v_) return;
    if (depth <= l_.max_tree_depth) {
      if (chain_over_) {
        v_ = Violation{s_.where(stmt_first_),
                       cat({"expression too long for the GL driver here: more than ",
                            std::to_string(l_.max_constant_chain),
                            " operators in a chain (toyrun's limit, not WebGL's: ANGLE folds a "
                            "chain of constants, Mesa's GLSL compiler recurses once per operator "
                            "and crashes near 20000)"})};
      }
      return;
    }
    v_ = Violation{s_.where(at),
                   // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one message in two literals
                   cat({"Expression too complex. (WebGL: ANGLE refuses a shader whose syntax "
                        "tree is deeper than ",
                        std::to_string(l_.max_tree_depth), " levels; here it is at least ",
                        std::to_string(depth), ")"})};
  }

  bool declaration_start(size_t i) const {
    static const std::unordered_set<std::string_view> kQualifiers = {
        "const",     "highp",   "mediump", "lowp", "flat",  "smooth", "centroid",
        "invariant", "uniform", "in",      "out",  "inout", "layout", "precise"};
    if (kQualifiers.count(s_.at(i))) return true;
    const std::string_view t = s_.at(i), next = s_.at(i + 1);
    if (t == "struct") return true;
    return (is_type(t) || n_.structs.count(t)) && (s_.ident(i + 1) || next == "[");
  }

  void start_statement(size_t i) {
    at_start_ = false;
    stmt_first_ = i;
    stmt_extra_ = 0;
    Brace& b = braces_.back();
    if (!sub_) stmt_depth_ = b.inner;
    size_t k = i;
    const bool is_else = s_.at(i) == "else";
    if (is_else) {
      if (b.last_if >= 0) stmt_depth_ = std::max(stmt_depth_, b.last_if + 2);
      ++k;
    }
    const std::string_view t = s_.at(k);
    if (t == "if") {
      b.last_if = stmt_depth_;
    } else if (!sub_ && !is_else) {
      b.last_if = -1;
    }
    stmt_control_ = t == "if" || t == "for" || t == "while" || t == "switch";
    if (t == "return" || declaration_start(k)) stmt_extra_ = 1;
    sub_ = false;
  }

  void end_statement() {
    check(stmt_depth_ + stmt_extra_ + groups_[0].value(), stmt_first_);
    groups_.assign(1, Group{});
    at_start_ = true;
    after_operand_ = false;
  }

  void open_brace(size_t i) {
    const std::string_view prev = i > 0 ? s_.at(i - 1) : "";
    if ((s_.ident(i - 1) && !is_keyword(prev)) || prev == "struct") {
      struct_skip_ = 1;  // struct S {, uniform Block {
      return;
    }
    if (at_start_) start_statement(i);  // a bare block
    groups_.resize(1);
    check(stmt_depth_ + stmt_extra_ + groups_[0].value(), stmt_first_);  // the header
    Brace inner;
    int node;
    if (braces_.size() == 1) {  // a function body
      node = 2;
      inner.inner = 3;
    } else if (prev == "else") {
      node = stmt_depth_ - 1;
      inner.inner = stmt_depth_;
    } else if (prev == "do" || (prev == ")" && stmt_control_)) {
      node = stmt_depth_ + 1;
      inner.inner = stmt_depth_ + 2;
    } else {
      node = stmt_depth_;
      inner.inner = stmt_depth_ + 1;
    }
    check(node, i);
    braces_.push_back(inner);
    groups_.assign(1, Group{});
    at_start_ = true;
    after_operand_ = false;
  }

  void close_brace() {
    if (!at_start_) end_statement();  // a statement without its ';'
    if (braces_.size() > 1) braces_.pop_back();
    groups_.assign(1, Group{});
    at_start_ = true;
    sub_ = false;
  }

  void open_group(size_t i) {
    Group g;
    const std::string_view prev = i > 0 ? s_.at(i - 1) : "";
    if (s_.at(i) == "[") {
      g.kind = '[';
    } else if (s_.ident(i - 1) && (is_type(prev) || !is_keyword(prev))) {
      g.kind = 'c';
      g.user_call = n_.functions.count(prev) && !(i > 1 && s_.at(i - 2) == ".");
    } else if (prev == "]") {
      g.kind = 'c';  // float[3](...)
    } else {
      g.kind = '(';
      g.control = prev == "if" || prev == "for" || prev == "while" || prev == "switch";
    }
    groups_.push_back(g);
    after_operand_ = false;
  }

  void close_group(size_t i) {
    if (groups_.size() == 1) return;
    Group g = groups_.back();
    groups_.pop_back();
    int depth = g.value();
    const bool nonconst = g.nonconst || g.user_call;
    if (g.kind == 'c' && nonconst) ++depth;  // the call or constructor node
    operand(nonconst, depth);
    if (g.control && groups_.size() == 1 && s_.at(i + 1) != "{" && s_.at(i + 1) != ";") {
      // A body without braces: the header ends here, the body is a statement two deeper.
      check(stmt_depth_ + stmt_extra_ + groups_[0].value(), stmt_first_);
      groups_.assign(1, Group{});
      stmt_depth_ += 2;
      sub_ = true;
      at_start_ = true;
      after_operand_ = false;
    }
  }

  void operand(bool nonconst, int depth) {
    groups_.back().run.operand(nonconst, depth);
    if (nonconst) groups_.back().nonconst = true;
    after_operand_ = true;
  }

  void token(size_t i) {
    const std::string_view t = s_.at(i);
    Run& run = groups_.back().run;
    if (s_.ident(i)) {
      if (i > 0 && s_.at(i - 1) == ".") return;  // a field or swizzle: folded or one node
      if (t == "true" || t == "false") return operand(false, 0);
      if (is_keyword(t) || s_.at(i + 1) == "(") {  // a call's group is its operand
        after_operand_ = false;
        return;
      }
      return operand(!n_.consts.count(t), 0);
    }
    if (s_.number(i)) return operand(false, 0);
    if (t == ".") return;
    const bool prefix = !after_operand_;
    after_operand_ = false;
    if (t == "++" || t == "--" || t == "-" || t == "!" || t == "~") {
      if (prefix) {
        ++run.unary;
        return;
      }
      if (t == "++" || t == "--") {  // postfix
        after_operand_ = true;
        return;
      }
    }
    if (t == "+" && prefix) return;
    if (t == "?" || t == ":") return run.ternary(t == "?");
    if (is_assignment(t)) return run.assignment();
    if (const int p = binary_level(t); p != 0 && run.binary(p) > l_.max_constant_chain) {
      chain_over_ = true;  // said at the statement's end, unless ANGLE's own limit is passed
    }
  }

  const Stream& s_;
  const Names& n_;
  const WebglLimits& l_;
  std::vector<Brace> braces_{Brace{1}};  // global declarations are at depth 1
  std::vector<Group> groups_{Group{}};
  int stmt_depth_ = 1, stmt_extra_ = 0, struct_skip_ = 0;
  size_t stmt_first_ = 0;
  bool at_start_ = true, sub_ = false, stmt_control_ = false, after_operand_ = false;
  bool chain_over_ = false;  // a chain longer than max_constant_chain in this statement
  std::optional<Violation> v_;
};

// --- the call graph ---------------------------------------------------------------------------

// depth(f) = 1 + the deepest callee (overloads are one name; a cycle, which GLSL refuses
// anyway, is cut).
std::optional<Violation> check_calls(const Stream& s, const Names& n, const WebglLimits& l) {
  std::unordered_map<std::string_view, int> id;
  std::vector<size_t> where;
  for (const FunctionDef& d : n.defs) {
    if (id.emplace(d.name, static_cast<int>(where.size())).second) where.push_back(d.name_at);
  }
  std::vector<std::vector<int>> callees(where.size());
  for (const FunctionDef& d : n.defs) {
    std::vector<int>& out = callees[id[d.name]];
    for (size_t i = d.body_begin; i < d.body_end; ++i) {
      if (!s.ident(i) || s.at(i + 1) != "(" || s.at(i - 1) == ".") continue;
      if (auto it = id.find(s.at(i)); it != id.end()) out.push_back(it->second);
    }
  }
  std::vector<int> depth(where.size(), 0), state(where.size(), 0);  // 0 new, 1 open, 2 done
  for (size_t root = 0; root < where.size(); ++root) {
    if (state[root]) continue;
    std::vector<std::pair<int, size_t>> stack{{static_cast<int>(root), 0}};
    state[root] = 1;
    while (!stack.empty()) {
      auto& [f, next] = stack.back();
      if (next < callees[f].size()) {
        const int g = callees[f][next++];
        if (state[g] == 0) {
          state[g] = 1;
          stack.push_back({g, 0});
        }
        continue;
      }
      int deepest = 0;
      for (int g : callees[f]) {
        if (state[g] == 2) deepest = std::max(deepest, depth[g]);
      }
      depth[f] = deepest + 1;
      state[f] = 2;
      stack.pop_back();
    }
  }
  int found = -1;  // the first function one over the limit (every longer chain passes one)
  for (size_t f = 0; f < where.size(); ++f) {
    if (depth[f] == l.max_call_depth + 1 && (found < 0 || where[f] < where[found])) found = f;
  }
  if (found < 0) return std::nullopt;
  size_t at = where[found];
  if (s.at(at) == "main") {  // the prelude's: point at the user's function it calls
    for (int g : callees[found]) {
      if (depth[g] == l.max_call_depth) at = where[g];
    }
  }
  const std::string limit = std::to_string(l.max_call_depth);
  return Violation{s.where(at), cat({"Call stack too deep (larger than ", limit,
                                     ") in function: ", s.at(where[found]),
                                     " (WebGL: ANGLE refuses chains of more than ", limit,
                                     " nested function calls, the site's main() included)"})};
}

}  // namespace

std::vector<Violation> check_tree(const Stream& s, const WebglLimits& limits) {
  const Names names = collect_names(s);
  std::vector<Violation> out;
  if (auto v = DepthWalk(s, names, limits).run()) out.push_back(std::move(*v));
  if (auto v = check_calls(s, names, limits)) out.push_back(std::move(*v));
  std::vector<std::pair<size_t, size_t>> params;
  for (const FunctionDef& d : names.defs) params.push_back({d.name_at + 1, d.body_begin - 1});
  for (Violation& v : check_sizes(s, names.structs, params, limits)) out.push_back(std::move(v));
  return out;
}

}  // namespace toyrun::webgl_limits
