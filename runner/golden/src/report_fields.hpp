// The types of the fields of a `toyrun test --json` report (golden_report.cpp writes them), for
// its readers: report merge and the review page. A field that is there must have the type the
// writer gives it (a number may be null: JSON has no NaN); a field that is absent is left to the
// reader's default. Errors are ErrorKind::kInput and name the field: `where` is the file, or the
// file and the case ("r.json: case 3 (name)").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "toyrun/result.hpp"

namespace toyrun {

// The report's own fields: "toyrun_version", "exit_code", "summary", "manifest_errors",
// "devices".
Status check_report_fields(const nlohmann::json& report, const std::string& where);

// One entry of "cases" (an object): its strings, numbers, lists, "checks" and
// "artifacts_relative".
Status check_case_fields(const nlohmann::json& entry, const std::string& where);

// What a JSON value is, for messages: "a string", "an array", "null", or a number itself ("300").
std::string json_kind(const nlohmann::json& j);

}  // namespace toyrun
