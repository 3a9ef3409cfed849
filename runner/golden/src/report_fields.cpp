#include "report_fields.hpp"

#include "toyrun/json_type.hpp"

namespace toyrun {
namespace {

using nlohmann::json;

enum class Type {
  kString,
  kNumber,  // or null (NaN and Inf of a double are written as null)
  kMetric,  // a check's figure: a number, null, or "inf", "-inf", "nan"
  kBoolean,
  kExitCode,  // an integer 0-255
  kObject,
  kStrings,      // an array of strings
  kObjects,      // an array of objects
  kStringValues  // an object whose values are strings
};

struct Field {
  const char* key;
  Type type;
};

const char* expected(Type type) {
  switch (type) {
    case Type::kString:
      return "a string";
    case Type::kNumber:
      return "a number";
    case Type::kMetric:
      return "a number, \"inf\", \"-inf\" or \"nan\"";
    case Type::kBoolean:
      return "true or false";
    case Type::kExitCode:
      return "an exit code 0-255";
    case Type::kObject:
    case Type::kStringValues:
      return "an object";
    case Type::kStrings:
    case Type::kObjects:
      return "an array";
  }
  return "";
}

bool has_type(const json& v, Type type) {
  switch (type) {
    case Type::kString:
      return v.is_string();
    case Type::kNumber:
      return v.is_number() || v.is_null();
    case Type::kMetric:
      return v.is_number() || v.is_null() || v == "inf" || v == "-inf" || v == "nan";
    case Type::kBoolean:
      return v.is_boolean();
    case Type::kExitCode:
      return (v.is_number_unsigned() && v.get<uint64_t>() <= 255) ||
             (v.is_number_integer() && v.get<int64_t>() >= 0 && v.get<int64_t>() <= 255);
    case Type::kObject:
    case Type::kStringValues:
      return v.is_object();
    case Type::kStrings:
    case Type::kObjects:
      return v.is_array();
  }
  return false;
}

Status wrong(const std::string& where, const std::string& field, const json& v,
             const char* expected_type) {
  return make_error(ErrorKind::kInput,
                    where + ": " + field + " is " + json_kind(v) + ", not " + expected_type);
}

// Each element of a list, or each value of an object, of the right type.
Status check_elements(const json& v, Type type, const std::string& where,
                      const std::string& field) {
  if (type != Type::kStrings && type != Type::kObjects && type != Type::kStringValues) return {};
  size_t i = 0;
  for (const auto& [key, element] : v.items()) {
    const bool ok = type == Type::kObjects ? element.is_object() : element.is_string();
    if (!ok) {
      std::string at = field;  // appends: GCC 12 warns falsely on "literal" + std::string&&
      at.append("[").append(type == Type::kStringValues ? "\"" + key + "\"" : std::to_string(i));
      at.append("]");
      return wrong(where, at, element, type == Type::kObjects ? "an object" : "a string");
    }
    ++i;
  }
  return {};
}

Status check_fields(const json& object, std::initializer_list<Field> fields,
                    const std::string& where) {
  for (const Field& f : fields) {
    const auto it = object.find(f.key);
    if (it == object.end()) continue;
    const std::string field = std::string("\"") + f.key + "\"";
    if (!has_type(*it, f.type)) return wrong(where, field, *it, expected(f.type));
    if (Status s = check_elements(*it, f.type, where, field); !s) return s;
  }
  return {};
}

}  // namespace

std::string json_kind(const json& j) {
  return j.is_number() ? j.dump() : std::string(json_type_name(j));  // a number says its value
}

Status check_report_fields(const json& report, const std::string& where) {
  if (Status s = check_fields(report,
                              {{"toyrun_version", Type::kString},
                               {"exit_code", Type::kExitCode},
                               {"summary", Type::kObject},
                               {"manifest_errors", Type::kStrings},
                               {"devices", Type::kObject}},
                              where);
      !s) {
    return s;
  }
  const auto summary = report.find("summary");
  if (summary == report.end()) return {};
  return check_fields(*summary, {{"wall_ms", Type::kNumber}}, where + ": \"summary\"");
}

Status check_case_fields(const json& entry, const std::string& where) {
  if (Status s = check_fields(entry,
                              {{"manifest", Type::kString},
                               {"golden", Type::kString},
                               {"backend", Type::kString},
                               {"renderer", Type::kString},
                               {"update_command", Type::kString},
                               {"time_ms", Type::kNumber},
                               {"compile_ms", Type::kNumber},
                               {"draw_ms", Type::kNumber},
                               {"simulate_ms", Type::kNumber},
                               {"messages", Type::kStrings},
                               {"warnings", Type::kStrings},
                               {"artifacts", Type::kStrings},
                               {"artifacts_relative", Type::kStringValues},
                               {"checks", Type::kObjects}},
                              where);
      !s) {
    return s;
  }
  const auto checks = entry.find("checks");
  if (checks == entry.end()) return {};
  for (size_t i = 0; i < checks->size(); ++i) {
    if (Status s = check_fields((*checks)[i],
                                {{"metric", Type::kString},
                                 {"channel", Type::kString},
                                 {"ok", Type::kBoolean},
                                 {"min", Type::kMetric},
                                 {"max", Type::kMetric},
                                 {"threshold", Type::kMetric},
                                 {"value", Type::kMetric},
                                 {"budget_used", Type::kMetric}},
                                where + ": \"checks\"[" + std::to_string(i) + "]");
        !s) {
      return s;
    }
  }
  return {};
}

}  // namespace toyrun
