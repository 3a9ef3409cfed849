// The #if/#elif conditions of glsl_scan: `defined`, macro expansion (bounded), integer
// arithmetic with C's precedence.
#include "glsl_scan_eval.hpp"

#include <algorithm>
#include <set>

namespace toyrun::glsl {
namespace {

// Arithmetic wraps around in 64 bits (unsigned, then two's complement): an overflow in a
// condition, or a literal too large for 64 bits, is not undefined behaviour here. The loader only
// follows conditions to find the #includes; the compiler judges the shader's text itself.
using Bits = unsigned long long;
long long wrapped(Bits v) { return static_cast<long long>(v); }

// `a op b` as the preprocessor computes it; nullopt for a division by zero.
std::optional<long long> apply_binary(const std::string& op, long long a, long long b) {
  if (op == "||") return (a || b) ? 1 : 0;
  if (op == "&&") return (a && b) ? 1 : 0;
  if (op == "|") return a | b;
  if (op == "^") return a ^ b;
  if (op == "&") return a & b;
  if (op == "==") return a == b;
  if (op == "!=") return a != b;
  if (op == "<") return a < b;
  if (op == ">") return a > b;
  if (op == "<=") return a <= b;
  if (op == ">=") return a >= b;
  if (op == "<<") return (b < 0 || b > 62) ? 0 : wrapped(Bits(a) << b);
  if (op == ">>") return (b < 0 || b > 62) ? 0 : a >> b;
  if (op == "+") return wrapped(Bits(a) + Bits(b));
  if (op == "-") return wrapped(Bits(a) - Bits(b));
  if (op == "*") return wrapped(Bits(a) * Bits(b));
  if (b == 0) return std::nullopt;
  if (b == -1) return op == "/" ? wrapped(Bits{0} - Bits(a)) : 0;  // LLONG_MIN / -1 wraps
  if (op == "/") return a / b;
  return a % b;
}


// --- #if expressions --------------------------------------------------------------------------

class Evaluator {
 public:
  Evaluator(const std::map<std::string, int, std::less<>>& defined,
            const std::vector<MacroDef>& macros, std::string_view text, int line)
      : defined_(defined), macros_(macros), text_(text), line_(line) {}

  std::optional<long long> evaluate(const std::vector<Token>& tokens) {
    std::vector<std::string> in;
    in.reserve(tokens.size());
    for (const Token& t : tokens) in.emplace_back(token_text(text_, t));
    // `defined X` and `defined ( X )` first: their operand is not expanded.
    std::vector<std::string> resolved;
    for (size_t i = 0; i < in.size(); ++i) {
      if (in[i] != "defined") {
        resolved.push_back(in[i]);
        continue;
      }
      std::string name;
      if (i + 1 < in.size() && in[i + 1] == "(") {
        if (i + 3 >= in.size() || in[i + 3] != ")") return fail();
        name = in[i + 2];
        i += 3;
      } else {
        if (i + 1 >= in.size()) return fail();
        name = in[i + 1];
        i += 1;
      }
      resolved.push_back(is_defined(name) ? "1" : "0");
    }
    std::vector<std::string> expanded;
    if (!expand(resolved, {}, 0, expanded)) return fail();
    tokens_ = std::move(expanded);
    pos_ = 0;
    auto v = parse_binary(0);
    if (!v || pos_ != tokens_.size()) return fail();
    return v;
  }

 private:
  bool is_defined(const std::string& name) const {
    if (defined_.count(name)) return true;
    return name == "GL_ES" || name == "__VERSION__" || name == "GL_FRAGMENT_PRECISION_HIGH" ||
           name == "__LINE__" || name == "__FILE__";
  }

  const MacroDef* find(const std::string& name) const {
    auto it = defined_.find(name);
    return it == defined_.end() ? nullptr : &macros_[it->second];
  }

  bool expand(const std::vector<std::string>& in, std::set<std::string> hide, int depth,
              std::vector<std::string>& out) {
    if (depth > 64) return false;
    // Macros doubling each other reach 2^64 tokens within the depth: give up long before.
    expanded_ += in.size();
    if (expanded_ > kMaxExpandedTokens) return false;
    for (size_t i = 0; i < in.size(); ++i) {
      const std::string& t = in[i];
      const MacroDef* m = hide.count(t) ? nullptr : find(t);
      if (m == nullptr) {
        if (!hide.count(t) && !defined_.count(t)) {
          if (t == "GL_ES" || t == "GL_FRAGMENT_PRECISION_HIGH") {
            out.emplace_back("1");
            continue;
          }
          if (t == "__VERSION__") {
            out.emplace_back("300");
            continue;
          }
          if (t == "__LINE__") {
            out.emplace_back(std::to_string(line_));
            continue;
          }
          if (t == "__FILE__") {
            out.emplace_back("0");
            continue;
          }
        }
        out.push_back(t);
        continue;
      }
      std::vector<std::string> body;
      for (const Token& b : m->body) body.emplace_back(token_text(text_, b));
      std::vector<std::string> replaced;
      if (m->function_like) {
        if (i + 1 >= in.size() || in[i + 1] != "(") {
          out.push_back(t);  // a function-like macro's name alone is not expanded
          continue;
        }
        std::vector<std::vector<std::string>> args(1);
        int nest = 0;
        size_t j = i + 2;
        for (; j < in.size(); ++j) {
          if (in[j] == "(") ++nest;
          if (in[j] == ")") {
            if (nest == 0) break;
            --nest;
          }
          if (in[j] == "," && nest == 0) {
            args.emplace_back();
            continue;
          }
          args.back().push_back(in[j]);
        }
        if (j >= in.size()) return false;
        if (m->params.empty() && args.size() == 1 && args[0].empty()) args.clear();
        if (args.size() != m->params.size()) return false;
        std::vector<std::vector<std::string>> expanded_args;
        for (const auto& a : args) {
          std::vector<std::string> e;
          if (!expand(a, hide, depth + 1, e)) return false;
          expanded_args.push_back(std::move(e));
        }
        for (const std::string& b : body) {
          auto p = std::find(m->params.begin(), m->params.end(), b);
          if (p == m->params.end()) {
            replaced.push_back(b);
          } else {
            const auto& a = expanded_args[p - m->params.begin()];
            replaced.insert(replaced.end(), a.begin(), a.end());
          }
        }
        i = j;
      } else {
        replaced = std::move(body);
      }
      std::set<std::string> inner = hide;
      inner.insert(t);
      if (!expand(replaced, inner, depth + 1, out)) return false;
    }
    return true;
  }

  std::optional<long long> fail() { return std::nullopt; }

  bool at(std::string_view s) const { return pos_ < tokens_.size() && tokens_[pos_] == s; }

  std::optional<long long> parse_primary() {
    if (pos_ >= tokens_.size() || ++nesting_ > kMaxNesting) return std::nullopt;
    struct Leave {
      int& n;
      ~Leave() { --n; }
    } leave{nesting_};
    const std::string t = tokens_[pos_++];
    if (t == "(") {
      auto v = parse_binary(0);
      if (!v || !at(")")) return std::nullopt;
      ++pos_;
      return v;
    }
    if (t == "-" || t == "+" || t == "!" || t == "~") {
      auto v = parse_primary();
      if (!v) return std::nullopt;
      if (t == "-") return wrapped(Bits{0} - Bits(*v));
      if (t == "!") return *v == 0 ? 1 : 0;
      if (t == "~") return ~*v;
      return v;
    }
    if (is_digit(t[0])) {
      std::string digits = t;
      while (!digits.empty() && (digits.back() == 'u' || digits.back() == 'U')) digits.pop_back();
      int base = 10;
      size_t start = 0;
      if (digits.size() > 1 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
        base = 16;
        start = 2;
      } else if (digits.size() > 1 && digits[0] == '0') {
        base = 8;
        start = 1;
      }
      Bits v = 0;
      if (start >= digits.size()) return base == 8 ? std::optional<long long>(0) : std::nullopt;
      for (size_t k = start; k < digits.size(); ++k) {
        char c = static_cast<char>(std::tolower(static_cast<unsigned char>(digits[k])));
        int d = is_digit(c) ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : 99;
        if (d >= base) return std::nullopt;
        v = v * static_cast<Bits>(base) + static_cast<Bits>(d);
      }
      return wrapped(v);
    }
    if (is_ident_start(t[0])) return 0;  // an undefined name counts as 0
    return std::nullopt;
  }

  static int precedence(std::string_view op) {
    static const std::map<std::string_view, int> kOps = {
        {"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4},  {"&", 5},  {"==", 6},
        {"!=", 6}, {"<", 7},  {">", 7}, {"<=", 7}, {">=", 7}, {"<<", 8},
        {">>", 8}, {"+", 9},  {"-", 9}, {"*", 10}, {"/", 10}, {"%", 10}};
    auto it = kOps.find(op);
    return it == kOps.end() ? -1 : it->second;
  }

  std::optional<long long> parse_binary(int min_prec) {
    auto lhs = parse_primary();
    if (!lhs) return std::nullopt;
    while (pos_ < tokens_.size()) {
      const std::string op = tokens_[pos_];
      int prec = precedence(op);
      if (prec < 0 || prec < min_prec) break;
      ++pos_;
      auto rhs = parse_binary(prec + 1);
      if (!rhs) return std::nullopt;
      auto value = apply_binary(op, *lhs, *rhs);
      if (!value) return std::nullopt;
      lhs = *value;
    }
    return lhs;
  }

  const std::map<std::string, int, std::less<>>& defined_;
  const std::vector<MacroDef>& macros_;
  std::string_view text_;
  int line_;
  std::vector<std::string> tokens_;
  size_t pos_ = 0;
  // Bounds for hostile conditions: tokens made by expansion, and nested parentheses and unary
  // operators (each a level of recursion).
  static constexpr size_t kMaxExpandedTokens = 1 << 16;
  static constexpr int kMaxNesting = 256;
  size_t expanded_ = 0;
  int nesting_ = 0;
};

}  // namespace

std::optional<long long> evaluate_condition(const std::map<std::string, int, std::less<>>& defined,
                                            const std::vector<MacroDef>& macros,
                                            std::string_view text, int line,
                                            const std::vector<Token>& tokens) {
  return Evaluator(defined, macros, text, line).evaluate(tokens);
}

}  // namespace toyrun::glsl
