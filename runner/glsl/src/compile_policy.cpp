#include "toyrun/compile_policy.hpp"

#include <cctype>
#include <set>
#include <sstream>
#include <string>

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

bool is_qualifier(const std::string& s) {
  static const std::set<std::string> kQualifiers = {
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
    const char* zero = type == "float"  ? "float(toyrun_Zero)"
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
