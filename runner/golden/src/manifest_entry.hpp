// The fields of one golden manifest entry (golden_manifest_entry.cpp), for parse_manifest
// (golden_manifest.cpp), which reads the file, its defaults and its flaky and skip lists.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "toyrun/harness/golden_manifest.hpp"

namespace toyrun::manifest {

// A field error inside an entry; `field` names the field.
struct FieldError {
  std::string field, message;
};

// A field of an entry; all but name and golden may also stand in "defaults".
bool is_case_field(const std::string& key);
// A JSON integer within [min, max] (a huge one is unsigned or does not fit int).
bool integer_in(const nlohmann::json& v, int64_t min, int64_t max);

// The entry's name and fields, before its values are read; `names` collects the entries' names.
std::optional<FieldError> check_entry(const nlohmann::json& entry, const std::string& base,
                                      std::set<std::string>& names);
// Fills everything but the expanded dimensions (size, time/frame, backend).
std::optional<FieldError> parse_common(const nlohmann::json& e, const std::filesystem::path& dir,
                                       GoldenCase& c);
// The entry's cases: `proto` for each size, time or frame and backend, at most `cases_left`.
std::optional<FieldError> expand(const nlohmann::json& e, const GoldenCase& proto,
                                 size_t cases_left, std::vector<GoldenCase>& out);

}  // namespace toyrun::manifest
