#include "toyrun/harness/batch.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "toyrun/harness/diagnostics_json.hpp"

namespace toyrun::harness {
namespace {

std::string trim(const std::string& s) {
  const char* blanks = " \t\r\n";
  size_t a = s.find_first_not_of(blanks);
  if (a == std::string::npos) return {};
  size_t b = s.find_last_not_of(blanks);
  return s.substr(a, b - a + 1);
}

Severity severity_from(const std::string& s) {
  if (s == "warning") return Severity::kWarning;
  if (s == "note") return Severity::kNote;
  return Severity::kError;
}

std::vector<Diagnostic> diags_from(const nlohmann::json& j) {
  std::vector<Diagnostic> out;
  for (const auto& e : j) {
    Diagnostic d;
    d.severity = severity_from(e.value("severity", "error"));
    d.file = e.value("file", "");
    d.line = e.value("line", 0);
    d.column = e.value("column", 0);
    d.message = e.value("message", "");
    d.origin = e.value("origin", "");
    out.push_back(std::move(d));
  }
  return out;
}

nlohmann::json result_json(const BatchResult& r) {
  nlohmann::json j = {{"shader", r.shader},
                      {"output", r.output},
                      {"status", to_string(r.status)},
                      {"exit_code", r.exit_code}};
  if (r.status != BatchStatus::kRendered) {
    j["kind"] = r.kind;
    j["error"] = r.message;
    j["diagnostics"] = diagnostics_json(r.diagnostics);
  }
  if (r.status == BatchStatus::kTimedOut) j["stage"] = r.stage;
  j["warnings"] = diagnostics_json(r.warnings);
  j["times_ms"] = {{"context", r.context_ms},       {"load", r.load_ms}, {"compile", r.compile_ms},
                   {"first_draw", r.first_draw_ms}, {"draw", r.draw_ms}, {"encode", r.encode_ms},
                   {"total", r.total_ms},           {"wall", r.wall_ms}};
  j["frames_written"] = r.frames_written;
  j["compile_mode"] = r.compile_mode;
  return j;
}

std::optional<BatchStatus> status_from(const std::string& s) {
  for (BatchStatus st : {BatchStatus::kRendered, BatchStatus::kFailed, BatchStatus::kTimedOut,
                         BatchStatus::kCrashed}) {
    if (s == to_string(st)) return st;
  }
  return std::nullopt;
}

std::string fmt_ms(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", ms);
  return buf;
}

}  // namespace

Result<std::vector<std::string>> parse_batch_list(const std::string& text,
                                                  const std::string& origin) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = trim(text.substr(start, end - start));
    if (!line.empty() && line[0] != '#') out.push_back(line);
    start = end + 1;
  }
  if (out.empty()) return make_error(ErrorKind::kUsage, origin + ": the list names no shader");
  return out;
}

bool has_name_conversion(const std::string& pattern) {
  for (size_t i = 0; i + 1 < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (pattern[i + 1] == 's') return true;
    if (pattern[i + 1] == '%') ++i;
  }
  return false;
}

std::string expand_output_name(const std::string& pattern, const std::string& shader) {
  std::string stem = std::filesystem::path(shader).stem().string();
  std::string escaped;  // format_frame_path reads the result: a '%' of the name stays literal
  for (char c : stem) {
    escaped += c;
    if (c == '%') escaped += '%';
  }
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '%' && i + 1 < pattern.size()) {
      if (pattern[i + 1] == 's') {
        out += escaped;
        ++i;
        continue;
      }
      if (pattern[i + 1] == '%') {
        out += "%%";
        ++i;
        continue;
      }
    }
    out += pattern[i];
  }
  return out;
}

Result<std::vector<std::string>> batch_outputs(const std::string& pattern,
                                               const std::vector<std::string>& shaders) {
  if (shaders.size() > 1 && !has_name_conversion(pattern)) {
    return make_error(ErrorKind::kUsage,
                      "RenderJob.output " + pattern +
                          ": several shaders need a name pattern such as out/%s.png (%s: the "
                          "shader's file name without its extension)");
  }
  std::vector<std::string> outputs;
  std::map<std::string, size_t> seen;  // lexically normal output -> shader index
  for (size_t i = 0; i < shaders.size(); ++i) {
    outputs.push_back(expand_output_name(pattern, shaders[i]));
    std::string key = std::filesystem::path(outputs.back()).lexically_normal().string();
    auto [it, fresh] = seen.emplace(key, i);
    if (!fresh) {
      return make_error(ErrorKind::kUsage, "RenderJob.output " + pattern + ": " +
                                               shaders[it->second] + " and " + shaders[i] +
                                               " would both write " + outputs.back() +
                                               "; each shader needs its own file name");
    }
  }
  return outputs;
}

const char* to_string(BatchStatus status) {
  switch (status) {
    case BatchStatus::kRendered:
      return "rendered";
    case BatchStatus::kFailed:
      return "failed";
    case BatchStatus::kTimedOut:
      return "timed_out";
    case BatchStatus::kCrashed:
      return "crashed";
  }
  return "failed";
}

std::string encode_result(const BatchResult& r) { return result_json(r).dump(); }

Result<BatchResult> decode_result(const std::string& line) {
  auto j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return make_error(ErrorKind::kRender, "a worker's answer is not JSON: " + line.substr(0, 80));
  }
  BatchResult r;
  auto status = status_from(j.value("status", ""));
  if (!status) return make_error(ErrorKind::kRender, "a worker's answer has no valid status");
  r.status = *status;
  r.shader = j.value("shader", "");
  r.output = j.value("output", "");
  r.exit_code = j.value("exit_code", 0);
  r.kind = j.value("kind", "");
  r.message = j.value("error", "");
  r.stage = j.value("stage", "");
  if (j.contains("diagnostics")) r.diagnostics = diags_from(j["diagnostics"]);
  if (j.contains("warnings")) r.warnings = diags_from(j["warnings"]);
  const nlohmann::json t = j.value("times_ms", nlohmann::json::object());
  r.context_ms = t.value("context", 0.0);
  r.load_ms = t.value("load", 0.0);
  r.compile_ms = t.value("compile", 0.0);
  r.first_draw_ms = t.value("first_draw", 0.0);
  r.draw_ms = t.value("draw", 0.0);
  r.encode_ms = t.value("encode", 0.0);
  r.total_ms = t.value("total", 0.0);
  r.wall_ms = t.value("wall", 0.0);
  r.frames_written = j.value("frames_written", 0);
  r.compile_mode = j.value("compile_mode", "");
  return r;
}

BatchSummary summarize(const std::vector<BatchResult>& results, int workers, double wall_ms) {
  BatchSummary s;
  s.workers = workers;
  s.wall_ms = wall_ms;
  for (const BatchResult& r : results) {
    switch (r.status) {
      case BatchStatus::kRendered:
        ++s.rendered;
        break;
      case BatchStatus::kFailed:
        ++s.failed;
        break;
      case BatchStatus::kTimedOut:
        ++s.timed_out;
        break;
      case BatchStatus::kCrashed:
        ++s.crashed;
        break;
    }
  }
  return s;
}

int batch_exit_code(const BatchSummary& s) {
  return s.failed + s.timed_out + s.crashed == 0 ? 0 : static_cast<int>(ExitCode::kBatch);
}

std::string batch_summary_text(const std::vector<BatchResult>& results, const BatchSummary& s) {
  std::string out;
  for (const BatchResult& r : results) {
    char status[16];
    std::snprintf(status, sizeof status, "%-10s",
                  r.status == BatchStatus::kTimedOut ? "timed out" : to_string(r.status));
    out += status;
    out += r.shader;
    if (r.status == BatchStatus::kRendered) {
      out += " -> " + r.output + "  compile " + fmt_ms(r.compile_ms) + ", first draw " +
             fmt_ms(r.first_draw_ms) + ", total " + fmt_ms(r.total_ms) + "\n";
    } else {
      out += "  (" + (r.kind.empty() ? std::string("error") : r.kind) + ", exit " +
             std::to_string(r.exit_code) + ")\n";
      for (const Diagnostic& d : r.diagnostics) out += "    " + d.format() + "\n";
      if (!r.message.empty()) out += "    " + r.message + "\n";
    }
    for (const Diagnostic& d : r.warnings) out += "    " + d.format() + "\n";
  }
  char totals[256];
  std::snprintf(totals, sizeof totals,
                "%zu shader%s in %.2f s (%d worker%s): %d rendered, %d failed, %d timed out, %d "
                "crashed\n",
                results.size(), results.size() == 1 ? "" : "s", s.wall_ms / 1000.0, s.workers,
                s.workers == 1 ? "" : "s", s.rendered, s.failed, s.timed_out, s.crashed);
  out += totals;
  return out;
}

std::string batch_report_json(const std::vector<BatchResult>& results, const BatchSummary& s) {
  nlohmann::json shaders = nlohmann::json::array();
  for (const BatchResult& r : results) shaders.push_back(result_json(r));
  nlohmann::json j = {{"ok", batch_exit_code(s) == 0},
                      {"exit_code", batch_exit_code(s)},
                      {"counts",
                       {{"shaders", results.size()},
                        {"rendered", s.rendered},
                        {"failed", s.failed},
                        {"timed_out", s.timed_out},
                        {"crashed", s.crashed}}},
                      {"wall_ms", s.wall_ms},
                      {"workers", s.workers},
                      {"shaders", shaders}};
  return j.dump(2);
}

}  // namespace toyrun::harness
