// Shared by webgl_limits.cpp (token lengths, macro expansion) and webgl_limits_tree.cpp (what
// is measured on the expanded tokens): not part of the library's interface.
#pragma once

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "toyrun/glsl_scan.hpp"
#include "toyrun/webgl_limits.hpp"

namespace toyrun::webgl_limits {

// A token of the expanded text: where its text is, and which active token of the user's text it
// came from (the macro call, for a token a macro made), for messages.
struct XTok {
  const glsl::Token* tok = nullptr;
  uint32_t origin = 0;     // index into the active tokens (Expanded::active)
  bool no_expand = false;  // met while its macro was being expanded: never expanded again
};

struct Violation {
  const glsl::Token* at = nullptr;  // a token of the scanned text
  std::string message;
};

struct Expanded {
  std::vector<const glsl::Token*> active;  // the active tokens of the scan, in order
  std::vector<XTok> tokens;                // after macro expansion
};

// The expanded text's tokens as a sequence to walk.
class Stream {
 public:
  Stream(std::string_view text, const Expanded& e) : text_(text), e_(e) {}
  size_t size() const { return e_.tokens.size(); }
  std::string_view at(size_t i) const {
    if (i >= e_.tokens.size()) return {};
    const glsl::Token& t = *e_.tokens[i].tok;
    return text_.substr(t.offset, t.length);
  }
  bool ident(size_t i) const {
    return i < e_.tokens.size() && e_.tokens[i].tok->kind == glsl::TokenKind::kIdentifier;
  }
  bool number(size_t i) const {
    return i < e_.tokens.size() && e_.tokens[i].tok->kind == glsl::TokenKind::kNumber;
  }
  // The user's token a message about token i points at.
  const glsl::Token* where(size_t i) const {
    return e_.active[e_.tokens[std::min(i, e_.tokens.size() - 1)].origin];
  }

 private:
  std::string_view text_;
  const Expanded& e_;
};

// Concatenation by appending (GCC 12 warns, falsely, on "literal" + std::string&&: bug 105329).
inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}

// The index of the token closing the bracket (`(`, `[` or `{`) at `open`, or s.size().
size_t matching(const Stream& s, size_t open);

// The measures on the expanded tokens (webgl_limits_tree.cpp): tree depth and call depth, each
// violation once, then check_sizes's.
std::vector<Violation> check_tree(const Stream& s, const WebglLimits& limits);

// Private variable sizes (webgl_limits_sizes.cpp): every declaration of a local, global or const
// variable, and the parameters of each function definition (`parameter_lists`: the '(' and ')'
// of each), against ANGLE's per-variable and total limits. `structs`: the struct names.
std::vector<Violation> check_sizes(const Stream& s,
                                   const std::unordered_set<std::string_view>& structs,
                                   const std::vector<std::pair<size_t, size_t>>& parameter_lists,
                                   const WebglLimits& limits);

}  // namespace toyrun::webgl_limits
