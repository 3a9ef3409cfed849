#include "toyrun/compile_policy.hpp"

#include <cctype>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "toyrun/glsl_scan.hpp"

namespace toyrun {

Result<OptRequest> parse_opt_request(const std::string& text) {
  if (text == "auto") return OptRequest::kAuto;
  if (text == "full") return OptRequest::kFull;
  if (text == "fast") return OptRequest::kFast;
  if (text == "nounroll") return OptRequest::kNoUnroll;
  return make_error(ErrorKind::kUsage, text + ": expected auto, full, fast or nounroll");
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
namespace {

bool is_qualifier(std::string_view s) {
  static const std::set<std::string_view> kQualifiers = {
      "const", "uniform", "in",     "out",      "inout",     "highp",     "mediump",
      "lowp",  "flat",    "smooth", "centroid", "invariant", "precision", "layout"};
  return kQualifiers.count(s) != 0;
}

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

}  // namespace

namespace {

// The initialiser of a loop counter declared in a `for`: `for ( [qualifiers] TYPE NAME = E`
// with TYPE int, uint or float, E ending at a ',' or ';' outside brackets. Tokens are glsl_scan's
// (comments and directives are not among them), `f` the index of the `for`.
struct LoopInit {
  std::string_view type;
  size_t begin = 0;  // offset of E's first character
  size_t end = 0;    // after E's last character before the ',' or ';' (blanks dropped)
};

std::optional<LoopInit> loop_init(std::string_view code, const std::vector<glsl::Token>& t,
                                  size_t f) {
  auto text = [&](size_t i) {
    return i < t.size() ? glsl::token_text(code, t[i]) : std::string_view();
  };
  size_t k = f + 1;
  if (text(k) != "(") return std::nullopt;
  ++k;
  while (k < t.size() && t[k].kind == glsl::TokenKind::kIdentifier && is_qualifier(text(k))) ++k;
  LoopInit init;
  init.type = text(k);
  if (init.type != "int" && init.type != "uint" && init.type != "float") return std::nullopt;
  if (k + 1 >= t.size() || t[k + 1].kind != glsl::TokenKind::kIdentifier) return std::nullopt;
  if (text(k + 2) != "=" || k + 3 >= t.size()) return std::nullopt;
  const size_t first = k + 3;
  int depth = 0;
  size_t j = first;
  for (; j < t.size(); ++j) {
    const std::string_view q = text(j);
    if (q == "(" || q == "[") ++depth;
    if (q == ")" || q == "]") --depth;
    if (depth < 0 || (depth == 0 && (q == "," || q == ";"))) break;
  }
  if (j >= t.size() || depth != 0 || j == first) return std::nullopt;
  init.begin = t[first].offset;
  init.end = t[j].offset;
  while (init.end > init.begin && std::isspace(static_cast<unsigned char>(code[init.end - 1]))) {
    --init.end;
  }
  return init;
}

}  // namespace

UnrollDefeat defeat_unrolling(const std::string& code) {
  UnrollDefeat r;
  r.code.reserve(code.size() + 64);
  // Every token, in #if branches taken or not: the rewrite keeps the values the same either way.
  const std::vector<glsl::Token> tokens = glsl::scan(code).tokens;
  size_t from = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].kind != glsl::TokenKind::kIdentifier ||
        glsl::token_text(code, tokens[i]) != "for")
      continue;
    const std::optional<LoopInit> init = loop_init(code, tokens, i);
    if (!init) continue;
    const char* zero = init->type == "float"  ? "float(toyrun_Zero)"
                       : init->type == "uint" ? "uint(toyrun_Zero)"
                                              : "toyrun_Zero";
    r.code.append(code, from, init->begin - from);
    r.code += '(';
    r.code.append(code, init->begin, init->end - init->begin);
    r.code += ") + ";
    r.code += zero;
    from = init->end;
    ++r.loops;
  }
  r.code.append(code, from, std::string::npos);
  return r;
}

CompileDecision decide_compile_policy(OptRequest request, const Workload& workload,
                                      const std::string& user_gallivm_perf) {
  CompileDecision d;
  if (!user_gallivm_perf.empty()) {
    d.mode.llvm = llvm_opt_of(user_gallivm_perf);
    d.reason = "GALLIVM_PERF=" + user_gallivm_perf + " set by the user";
    return d;
  }
  switch (request) {
    case OptRequest::kFull:
      d.reason = "OptRequest full";
      return d;
    case OptRequest::kFast:
      d.mode.llvm = LlvmOpt::kFast;
      d.reason = "OptRequest fast";
      return d;
    case OptRequest::kNoUnroll:
      d.mode.no_unroll = true;
      d.reason = "OptRequest nounroll";
      return d;
    case OptRequest::kAuto:
      break;
  }
  const std::string frames =
      workload.times_frames ? std::string("frame times measured")
      : workload.frames >= kUnboundedFrames
          ? std::string("an open-ended run")
          : std::to_string(workload.frames) + (workload.frames == 1 ? " frame" : " frames");
  if (workload.frames < kFullOptFromFrames && !workload.times_frames) {
    d.mode.llvm = LlvmOpt::kFast;
    d.reason = "auto: " + frames + ", fewer than the " + std::to_string(kFullOptFromFrames) +
               " from which full optimisation pays: nopt";
    return d;
  }
  d.probe_full = true;
  d.reason = "auto: " + frames + ", full optimisation if it compiles within the budget";
  return d;
}

LlvmOpt llvm_opt_of(const std::string& gallivm_perf) {
  return has_flag(gallivm_perf, "nopt") ? LlvmOpt::kFast : LlvmOpt::kFull;
}

std::string gallivm_perf_value(const std::string& existing, bool existing_set, LlvmOpt opt) {
  if (existing_set) return existing;
  return opt == LlvmOpt::kFast ? "nopt" : "";
}

}  // namespace toyrun
