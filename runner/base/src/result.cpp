#include "toyrun/result.hpp"

namespace toyrun {

ExitCode exit_code_for(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kUsage:
      return ExitCode::kUsage;
    case ErrorKind::kInput:
      return ExitCode::kInput;
    case ErrorKind::kCompile:
      return ExitCode::kCompile;
    case ErrorKind::kRender:
      return ExitCode::kRender;
    case ErrorKind::kTimeout:
      return ExitCode::kTimeout;
  }
  return ExitCode::kRender;
}

const char* to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kUsage:
      return "usage error";
    case ErrorKind::kInput:
      return "input error";
    case ErrorKind::kCompile:
      return "compile error";
    case ErrorKind::kRender:
      return "render error";
    case ErrorKind::kTimeout:
      return "timeout";
  }
  return "error";
}

const char* to_string(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

std::string Diagnostic::format() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      // Appended piece by piece: `":" + std::to_string(n)` makes GCC 12 report a false
      // -Wrestrict in libstdc++'s insert (GCC bug 105329).
      out += ':';
      out += std::to_string(line);
      if (column > 0) {
        out += ':';
        out += std::to_string(column);
      }
    }
    out += ": ";
  }
  out += to_string(severity);
  out += ": ";
  out += message;
  return out;
}

std::string Error::format() const {
  std::string out = message;
  for (const Diagnostic& d : diagnostics) {
    if (!out.empty()) out += "\n";
    out += d.format();
  }
  return out;
}

}  // namespace toyrun
