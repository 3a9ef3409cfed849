// WebGL's private variable limits (toyrun/webgl_limits.hpp) on the expanded tokens: sizes as
// ANGLE's CalculateVariableSize gives them (4 bytes a component, matrices columns x rows, arrays
// element x count, structs the sum of their fields), for locals, globals, consts and the
// parameters of function definitions; uniforms, interface blocks, ins and outs are not private.
// A size that cannot be known from the text (an array size toyrun cannot evaluate) is skipped.
#include <cctype>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "webgl_limits_internal.hpp"

namespace toyrun::webgl_limits {
namespace {

constexpr uint64_t kUnknown = std::numeric_limits<uint64_t>::max();
constexpr uint64_t kHuge = uint64_t{1} << 50;  // sizes saturate here: refused all the same

uint64_t times(uint64_t a, uint64_t b) {
  if (a == kUnknown || b == kUnknown) return kUnknown;
  if (b != 0 && a > kHuge / b) return kHuge;
  return a * b;
}

// Bytes of a builtin type's value; kUnknown for opaque types and non-types.
uint64_t builtin_size(std::string_view t) {
  if (t == "float" || t == "int" || t == "uint" || t == "bool") return 4;
  const size_t n = t.size();
  if (n >= 4 && t.substr(n - 4, 3) == "vec" && std::isdigit(static_cast<unsigned char>(t[n - 1]))) {
    return 4 * static_cast<uint64_t>(t[n - 1] - '0');  // vecN, ivecN, uvecN, bvecN
  }
  if (t.substr(0, 3) == "mat" && n >= 4) {
    const int c = t[3] - '0';
    const int r = n == 6 && t[4] == 'x' ? t[5] - '0' : c;
    if (c >= 2 && c <= 4 && r >= 2 && r <= 4 && (n == 4 || n == 6)) return 4u * c * r;
  }
  return kUnknown;
}

class Sizes {
 public:
  Sizes(const Stream& s, const std::unordered_set<std::string_view>& structs, const WebglLimits& l)
      : s_(s), structs_(structs), l_(l) {}

  std::vector<Violation> run(const std::vector<std::pair<size_t, size_t>>& parameter_lists) {
    int parens = 0;
    bool start = true;
    for (size_t i = 0; i < s_.size(); ++i) {
      const std::string_view t = s_.at(i);
      if (start && parens == 0) {
        start = false;
        const size_t end = declaration(i, true);
        if (end > i) {
          i = end - 1;  // its ';' comes next
          continue;
        }
      }
      if (t == "(" && i > 0 && s_.at(i - 1) == "for") declaration(i + 1, false);
      parens += t == "(" ? 1 : t == ")" ? -1 : 0;
      start = parens == 0 && (t == ";" || t == "{" || t == "}");
    }
    for (const auto& [open, close] : parameter_lists) parameters(open, close);
    return std::move(out_);
  }

 private:
  // The declaration starting at i, if it is one: each declarator recorded. Returns where it
  // stopped (its ';' or the token it could not read; i when it is not a declaration).
  size_t declaration(size_t i, bool may_skip) {
    size_t j = i;
    bool is_const = false;
    for (;; ++j) {
      const std::string_view q = s_.at(j);
      if (q == "const") is_const = true;
      if (q == "layout" && s_.at(j + 1) == "(") j = matching(s_, j + 1);
      if (q != "const" && q != "highp" && q != "mediump" && q != "lowp" && q != "flat" &&
          q != "smooth" && q != "centroid" && q != "invariant" && q != "precise" && q != "layout" &&
          q != "noperspective") {
        break;
      }
    }
    const std::string_view t = s_.at(j);
    if (t == "uniform" || t == "in" || t == "out" || t == "buffer" || t == "inout" ||
        t == "attribute" || t == "varying") {
      return may_skip ? skip_statement(j) : i;  // not private (uniform blocks included)
    }
    uint64_t element = kUnknown;
    size_t k = type(j, element);
    if (k == j || s_.at(k) == "(") return i;  // not a type; a constructor or a call
    uint64_t type_count = 1;
    k = dims(k, type_count, nullptr);
    for (;;) {
      if (!s_.ident(k) || glsl::is_keyword(s_.at(k))) return k;  // `struct S {...};`
      const size_t name = k++;
      if (s_.at(k) == "(") return i;  // a function
      uint64_t count = type_count;
      bool unsized = false;
      k = dims(k, count, &unsized);
      if (s_.at(k) == "=") {
        const size_t end = initializer_end(k + 1);
        if (unsized) count = times(count, constructed_count(k + 1, end));
        if (is_const && count == 1 && (t == "int" || t == "uint")) {
          if (auto v = evaluate(k + 1, end)) const_ints_[s_.at(name)] = *v;
        }
        k = end;
      } else if (unsized) {
        count = kUnknown;
      }
      record(name, times(element, count));
      if (s_.at(k) != ",") return k;
      ++k;
    }
  }

  // Function parameters between the '(' at `open` and the ')' at `close`.
  void parameters(size_t open, size_t close) {
    for (size_t i = open + 1; i < close;) {
      size_t j = i;
      while (j < close &&
             (s_.at(j) == "in" || s_.at(j) == "out" || s_.at(j) == "inout" || s_.at(j) == "const" ||
              s_.at(j) == "highp" || s_.at(j) == "mediump" || s_.at(j) == "lowp")) {
        ++j;
      }
      uint64_t element = kUnknown;
      size_t k = type(j, element);
      uint64_t count = 1;
      if (k > j) {
        k = dims(k, count, nullptr);
        if (s_.ident(k) && k < close) {
          const size_t name = k;
          k = dims(k + 1, count, nullptr);
          record(name, times(element, count));
        }
      }
      while (k < close && s_.at(k) != ",") ++k;
      i = k + 1;
    }
  }

  // The type at i: its size in `element`; the index after it (i when there is none).
  size_t type(size_t i, uint64_t& element) {
    const std::string_view t = s_.at(i);
    if (t == "struct") return struct_definition(i, element);
    if (glsl::is_builtin_type(t)) {
      element = builtin_size(t);
      return i + 1;
    }
    if (structs_.count(t) && (s_.ident(i + 1) || s_.at(i + 1) == "[")) {
      auto it = struct_sizes_.find(t);
      element = it == struct_sizes_.end() ? kUnknown : it->second;
      return i + 1;
    }
    return i;
  }

  // `struct NAME { fields }` at i: its size (kUnknown if a field's is); the index after '}'.
  size_t struct_definition(size_t i, uint64_t& size) {
    size_t k = i + 1;
    const std::string_view name = s_.ident(k) && s_.at(k + 1) == "{" ? s_.at(k++) : "";
    if (s_.at(k) != "{") return i;
    const size_t close = matching(s_, k);
    size = 0;
    for (++k; k < close;) {
      while (s_.at(k) == "highp" || s_.at(k) == "mediump" || s_.at(k) == "lowp") ++k;
      uint64_t element = kUnknown;
      const size_t after = s_.at(k) == "struct" ? k : type(k, element);
      if (after == k) {  // a nested struct definition or something unreadable
        size = kUnknown;
        break;
      }
      uint64_t type_count = 1;
      k = dims(after, type_count, nullptr);
      while (k < close && s_.ident(k)) {
        uint64_t count = type_count;
        k = dims(k + 1, count, nullptr);
        size = size == kUnknown ? kUnknown : size + times(element, count);
        if (size != kUnknown && size > kHuge) size = kHuge;
        if (s_.at(k) == ",") ++k;
      }
      if (s_.at(k) != ";") {
        size = kUnknown;
        break;
      }
      ++k;
    }
    if (!name.empty()) struct_sizes_[name] = size;
    return close + 1;
  }

  // Array dimensions `[N][M]` at i, multiplied into `count`; `[]` sets *unsized (or makes the
  // count unknown). Returns the index after them.
  size_t dims(size_t i, uint64_t& count, bool* unsized) {
    while (s_.at(i) == "[") {
      const size_t close = matching(s_, i);
      if (close == i + 1) {
        if (unsized) {
          *unsized = true;
        } else {
          count = kUnknown;
        }
      } else {
        std::optional<long long> n = evaluate(i + 1, close);
        count = times(count, n && *n > 0 ? static_cast<uint64_t>(*n) : kUnknown);
      }
      i = close + 1;
    }
    return i;
  }

  size_t initializer_end(size_t i) const {
    int depth = 0;
    for (; i < s_.size(); ++i) {
      const std::string_view t = s_.at(i);
      if (depth == 0 && (t == "," || t == ";")) return i;
      depth += t == "(" || t == "[" ? 1 : t == ")" || t == "]" ? -1 : 0;
      if (t == "{" || t == "}") return i;
    }
    return i;
  }

  // The element count an unsized array gets from `T[N](...)` or `T[](a, b, ...)`.
  uint64_t constructed_count(size_t i, size_t end) {
    uint64_t element = kUnknown;
    const size_t k = type(i, element);
    if (k == i || s_.at(k) != "[") return kUnknown;
    const size_t close = matching(s_, k);
    if (close + 1 >= end || s_.at(close + 1) != "(") return kUnknown;
    if (close > k + 1) {
      std::optional<long long> n = evaluate(k + 1, close);
      return n && *n > 0 ? static_cast<uint64_t>(*n) : kUnknown;
    }
    uint64_t args = 1;
    int depth = 0;
    for (size_t j = close + 2; j < end; ++j) {
      const std::string_view t = s_.at(j);
      depth += t == "(" || t == "[" ? 1 : t == ")" || t == "]" ? -1 : 0;
      if (depth == 0 && t == ",") ++args;
    }
    return args;
  }

  size_t skip_statement(size_t i) const {
    int depth = 0;
    for (; i < s_.size(); ++i) {
      const std::string_view t = s_.at(i);
      depth += t == "{" ? 1 : t == "}" ? -1 : 0;
      if (depth == 0 && t == ";") return i;
      if (depth < 0) return i;
    }
    return i;
  }

  std::optional<long long> number(std::string_view t) const {
    while (!t.empty() && (t.back() == 'u' || t.back() == 'U')) t.remove_suffix(1);
    int base = 10;
    if (t.size() > 1 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
      base = 16;
      t.remove_prefix(2);
    } else if (t.size() > 1 && t[0] == '0') {
      base = 8;
    }
    long long v = 0;
    for (char c : t) {
      const int d = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                    : std::isxdigit(static_cast<unsigned char>(c))
                        ? std::tolower(static_cast<unsigned char>(c)) - 'a' + 10
                        : 99;
      if (d >= base || v > (1LL << 40)) return std::nullopt;  // a float, or absurd
      v = v * base + d;
    }
    return t.empty() ? std::nullopt : std::optional<long long>(v);
  }

  // An integer constant expression over [b, e): literals, const ints declared before,
  // + - * / % and parentheses (a stack machine, no recursion).
  std::optional<long long> evaluate(size_t b, size_t e) const {
    std::vector<long long> values;
    std::vector<char> ops;  // '(' , 'n' (negate), + - * / %
    auto prec = [](char op) { return op == 'n' ? 3 : op == '*' || op == '/' || op == '%' ? 2 : 1; };
    auto reduce = [&]() -> bool {
      const char op = ops.back();
      ops.pop_back();
      if (op == 'n') {
        if (values.empty()) return false;
        values.back() = -values.back();
        return true;
      }
      if (values.size() < 2) return false;
      const long long r = values.back(), l = values[values.size() - 2];
      values.pop_back();
      if ((op == '/' || op == '%') && r == 0) return false;
      long long v = op == '+'   ? l + r
                    : op == '-' ? l - r
                    : op == '*' ? l * r
                    : op == '/' ? l / r
                                : l % r;
      if (v > (1LL << 40) || v < -(1LL << 40)) return false;
      values.back() = v;
      return true;
    };
    bool operand = true;  // an operand is expected
    for (size_t i = b; i < e; ++i) {
      const std::string_view t = s_.at(i);
      const char c = t.size() == 1 ? t[0] : '\0';
      if (s_.number(i) || s_.ident(i)) {
        auto it = const_ints_.find(t);
        std::optional<long long> v = s_.number(i) ? number(t)
                                     : it == const_ints_.end()
                                         ? std::nullopt
                                         : std::optional<long long>(it->second);
        if (!v || !operand) return std::nullopt;
        values.push_back(*v);
        operand = false;
      } else if (c == '(') {
        ops.push_back('(');
      } else if (c == ')') {
        while (!ops.empty() && ops.back() != '(') {
          if (!reduce()) return std::nullopt;
        }
        if (ops.empty()) return std::nullopt;
        ops.pop_back();
      } else if ((c == '-' || c == '+') && operand) {
        if (c == '-') ops.push_back('n');
      } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '%') {
        while (!ops.empty() && ops.back() != '(' && prec(ops.back()) >= prec(c)) {
          if (!reduce()) return std::nullopt;
        }
        ops.push_back(c);
        operand = true;
      } else {
        return std::nullopt;
      }
    }
    while (!ops.empty()) {
      if (ops.back() == '(' || !reduce()) return std::nullopt;
    }
    return values.size() == 1 ? std::optional<long long>(values[0]) : std::nullopt;
  }

  void record(size_t name, uint64_t bytes) {
    if (bytes == kUnknown || out_.size() >= 8) return;
    if (bytes >= l_.max_private_bytes) {
      out_.push_back({s_.where(name),
                      cat({"'", s_.at(name),
                           // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one message in two literals
                           "' : Size of declared private variable exceeds implementation-defined "
                           "limit (",
                           std::to_string(bytes),
                           " bytes; WebGL refuses a local, global, const or parameter of ",
                           std::to_string(l_.max_private_bytes), " bytes or more)"})});
      return;
    }
    total_ += bytes;
    if (total_ > l_.max_total_private_bytes && !total_reported_) {
      total_reported_ = true;
      out_.push_back(
          {s_.where(name),
           // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one message in two literals
           cat({"'' : Total size of declared private variables exceeds "
                "implementation-defined limit (",
                std::to_string(total_), " bytes with '", s_.at(name), "'; WebGL refuses more than ",
                std::to_string(l_.max_total_private_bytes), " bytes in all)"})});
    }
  }

  const Stream& s_;
  const std::unordered_set<std::string_view>& structs_;
  const WebglLimits& l_;
  std::unordered_map<std::string_view, uint64_t> struct_sizes_;
  std::unordered_map<std::string_view, long long> const_ints_;
  uint64_t total_ = 0;
  bool total_reported_ = false;
  std::vector<Violation> out_;
};

}  // namespace

std::vector<Violation> check_sizes(const Stream& s,
                                   const std::unordered_set<std::string_view>& structs,
                                   const std::vector<std::pair<size_t, size_t>>& parameter_lists,
                                   const WebglLimits& limits) {
  return Sizes(s, structs, limits).run(parameter_lists);
}

}  // namespace toyrun::webgl_limits
