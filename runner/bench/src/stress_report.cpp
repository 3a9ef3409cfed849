// The stress report as JSON and its files (report.json and one heatmap PNG per check).
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "toyrun/harness/json_number.hpp"
#include "toyrun/harness/stress.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun {
namespace {

nlohmann::json figures_json(const Figures& f) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : f)
    j[k] = json_number_or_null(v);
  return j;
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "pass";
    case Verdict::kWarn:
      return "warn";
    case Verdict::kFail:
      return "fail";
  }
  return "?";
}

std::string heatmap_file_name(const std::string& check) {
  std::string s = check;
  for (char& c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  }
  return s + ".png";
}

std::string stress_json(const StressReport& r, const std::string& heatmap_dir) {
  nlohmann::json checks = nlohmann::json::array();
  for (const StressCheck& c : r.checks) {
    nlohmann::json rows = nlohmann::json::array();
    for (const StressRow& row : c.rows) {
      rows.push_back(
          {{"label", row.label}, {"figures", figures_json(row.figures)}, {"note", row.note}});
    }
    nlohmann::json j = {{"name", c.name},
                        {"verdict", to_string(c.verdict)},
                        {"summary", c.summary},
                        {"figures", figures_json(c.figures)},
                        {"rows", rows}};
    if (!c.classification.empty()) j["class"] = c.classification;
    if (!c.heatmap.empty() && !heatmap_dir.empty()) {
      j["heatmap"] = (std::filesystem::path(heatmap_dir) / heatmap_file_name(c.name)).string();
    }
    checks.push_back(j);
  }
  nlohmann::json usage = {{"animated", r.usage.animated()}, {"uniforms", r.usage.uniforms}};
  nlohmann::json j = {{"ok", r.overall() != Verdict::kFail},
                      {"verdict", to_string(r.overall())},
                      {"shader", r.shader},
                      {"size", {r.width, r.height}},
                      {"device",
                       {{"renderer", r.device.renderer},
                        {"backend", r.device.backend},
                        {"max_size", {r.device.max_width, r.device.max_height}}}},
                      {"usage", usage},
                      {"frames_simulated", r.frames_simulated},
                      {"checks", checks}};
  return j.dump(2) + "\n";
}

Status write_stress_outputs(const StressReport& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const StressCheck& c : r.checks) {
    if (c.heatmap.empty()) continue;
    std::string path = (std::filesystem::path(dir) / heatmap_file_name(c.name)).string();
    if (Status s = write_image(path, c.heatmap); !s) return s;
  }
  return write_file_atomic((std::filesystem::path(dir) / "report.json").string(),
                           stress_json(r, dir));
}

}  // namespace toyrun
