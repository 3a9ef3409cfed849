#include "event_log.hpp"

#include <cerrno>
#include <cstring>

namespace toyrun::viewer {

Result<std::unique_ptr<EventLog>> EventLog::open(const std::string& path) {
  if (path.empty()) return std::unique_ptr<EventLog>(new EventLog(nullptr));
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    return make_error(ErrorKind::kInput,
                      "--event-log " + path + ": cannot open for writing: " + std::strerror(errno));
  }
  return std::unique_ptr<EventLog>(new EventLog(f));
}

EventLog::~EventLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void EventLog::write(const std::string& name, nlohmann::json fields) {
  if (file_ == nullptr) return;
  fields["event"] = name;
  fields["wall"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = fields.dump() + "\n";
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fflush(file_);
}

nlohmann::json diagnostics_json(const std::vector<Diagnostic>& diagnostics) {
  nlohmann::json out = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics) {
    out.push_back({{"severity", to_string(d.severity)},
                   {"file", d.file},
                   {"line", d.line},
                   {"column", d.column},
                   {"message", d.message},
                   {"text", d.format()}});
  }
  return out;
}

}  // namespace toyrun::viewer
