// The WebGL2 rewrite's options, kinds and results (the rewrite itself: webgl_rewriter.cpp).
#include "toyrun/webgl_semantics.hpp"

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

}  // namespace toyrun
