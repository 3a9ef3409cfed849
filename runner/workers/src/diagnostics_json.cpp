#include "toyrun/harness/diagnostics_json.hpp"

namespace toyrun {

nlohmann::json diagnostic_json(const Diagnostic& d) {
  return {{"severity", to_string(d.severity)},
          {"file", d.file},
          {"line", d.line},
          {"column", d.column},
          {"message", d.message},
          {"origin", d.origin}};
}

nlohmann::json diagnostics_json(const std::vector<Diagnostic>& ds) {
  nlohmann::json out = nlohmann::json::array();
  for (const Diagnostic& d : ds) out.push_back(diagnostic_json(d));
  return out;
}

}  // namespace toyrun
