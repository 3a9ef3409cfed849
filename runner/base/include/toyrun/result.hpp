// Errors are values: every fallible core function returns Result<T> (or Status), never throws
// across the core's API. An Error carries a kind (which picks the process exit code) and the
// collected diagnostics, each with its file, line and column where known.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace toyrun {

// Process exit codes, documented in the README. kTestFailed is only used by `toyrun test`,
// `compare` and `stress` when a check did not hold.
enum class ExitCode : int {
  kOk = 0,
  kTestFailed = 1,
  kUsage = 2,
  kInput = 3,
  kCompile = 4,
  kRender = 5,
  kTimeout = 6,
  kBatch = 7,  // a batch render (several shaders) where at least one did not render
};

enum class ErrorKind {
  kUsage,    // a bad flag or option value
  kInput,    // a file that is missing, unreadable or malformed
  kCompile,  // the shader did not compile or link
  kRender,   // GL context, driver or framebuffer failure
  kTimeout,  // the shader ran past the time limit
};

ExitCode exit_code_for(ErrorKind kind);
const char* to_string(ErrorKind kind);

enum class Severity { kError, kWarning, kNote };
const char* to_string(Severity severity);

// One message about one place. line/column are 1-based; 0 means unknown.
struct Diagnostic {
  Severity severity = Severity::kError;
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;
  std::string origin;  // "glslang", "driver", "toyrun", ...

  // "file:line:col: error: message" (parts that are unknown are left out).
  std::string format() const;
};

struct Error {
  ErrorKind kind = ErrorKind::kInput;
  std::string message;                  // one line summary
  std::vector<Diagnostic> diagnostics;  // details, e.g. every compile error

  // The summary followed by one line per diagnostic.
  std::string format() const;
};

inline Error make_error(ErrorKind kind, std::string message) {
  return Error{kind, std::move(message), {}};
}

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(v_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const& {
    assert(!ok());
    return std::get<1>(v_);
  }
  Error&& error() && {
    assert(!ok());
    return std::get<1>(std::move(v_));
  }

 private:
  std::variant<T, Error> v_;
};

// Result<void>.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  static Status success() { return Status(); }

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const& {
    assert(!ok());
    return *error_;
  }
  Error&& error() && {
    assert(!ok());
    return std::move(*error_);
  }

 private:
  std::optional<Error> error_;
};

}  // namespace toyrun
