// The viewer's machine-readable output (--event-log): one JSON object per line, flushed as
// written, so a test (or a tool) can follow what the viewer does while it runs.
#pragma once

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "toyrun/result.hpp"

namespace toyrun::viewer {

class EventLog {
 public:
  // An empty path gives a log that writes nothing.
  static Result<std::unique_ptr<EventLog>> open(const std::string& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  bool enabled() const { return file_ != nullptr; }
  // Adds "event": name and "wall": seconds since the log was opened.
  void write(const std::string& name, nlohmann::json fields = nlohmann::json::object());

 private:
  explicit EventLog(std::FILE* file) : file_(file) {}
  std::FILE* file_ = nullptr;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

nlohmann::json diagnostics_json(const std::vector<Diagnostic>& diagnostics);

}  // namespace toyrun::viewer
