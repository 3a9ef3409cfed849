// Diagnostics as JSON, one shape for every report that lists them (render --json, the batch
// report, info): {"severity", "file", "line", "column", "message", "origin"}.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "toyrun/result.hpp"

namespace toyrun {

nlohmann::json diagnostic_json(const Diagnostic& d);
nlohmann::json diagnostics_json(const std::vector<Diagnostic>& ds);

}  // namespace toyrun
