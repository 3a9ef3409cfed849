// A golden manifest file: its top level, defaults, entries (manifest_entry.hpp) and flaky and
// skip lists; finding manifests and selecting cases.
#include "toyrun/harness/golden_manifest.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "manifest_entry.hpp"
#include "toyrun/input_file.hpp"
#include "toyrun/strict_number.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;
using manifest::FieldError;
using nlohmann::json;

const std::set<std::string> kTopFields = {"golden_dir", "defaults", "cases",
                                          "flaky",      "skip",     "comment"};
const std::set<std::string> kFlakyFields = {"case", "reason", "retries", "comment"};
const std::set<std::string> kSkipFields = {"case", "reason", "comment"};

Error file_error(const std::string& path, const std::string& message) {
  return make_error(ErrorKind::kInput, path + ": " + message);
}

// The top level: an object with known fields and a "cases" array.
Result<json> parse_top_level(const std::string& text, const std::string& path) {
  json doc;
  try {
    // nlohmann throws on a number past double's range (1e999) even without exceptions.
    doc = json::parse(text, nullptr, false);
  } catch (const json::exception& e) {
    return file_error(path, std::string("JSON syntax error: ") + e.what());
  }
  if (doc.is_discarded()) {
    // Parse again with exceptions enabled to get the position of the error.
    try {
      json again = json::parse(text);
      (void)again;
    } catch (const json::exception& e) {
      return file_error(path, std::string("JSON syntax error: ") + e.what());
    }
    return file_error(path, "JSON syntax error");
  }
  if (!doc.is_object()) return file_error(path, "expected an object with \"cases\"");
  for (const auto& [key, v] : doc.items()) {
    if (!kTopFields.count(key)) {
      return file_error(path,
                        "unknown top-level field '" + key +
                            "' (expected golden_dir, defaults, cases, flaky, skip or comment)");
    }
  }
  if (!doc.contains("cases") || !doc["cases"].is_array()) {
    return file_error(path, "field 'cases': missing or not an array");
  }
  if (doc.contains("golden_dir") && !doc["golden_dir"].is_string()) {
    return file_error(path, "field 'golden_dir': not a string");
  }
  if (doc.contains("defaults")) {
    const json& defaults = doc["defaults"];
    if (!defaults.is_object()) return file_error(path, "field 'defaults': not an object");
    for (const auto& [key, v] : defaults.items()) {
      if (!manifest::is_case_field(key) || key == "name" || key == "golden") {
        return file_error(path, "defaults: unknown field '" + key + "'");
      }
    }
  }
  return doc;
}

// The entry's fields replace the defaults' (a group such as size/sizes as a whole).
json merge_defaults(const json& defaults, const json& entry) {
  json merged = defaults;
  const std::vector<std::vector<std::string>> groups = {
      {"size", "sizes"}, {"time", "times", "frame", "frames"}, {"backend", "backends"}};
  for (const auto& group : groups) {
    bool given = std::any_of(group.begin(), group.end(),
                             [&](const std::string& k) { return entry.contains(k); });
    if (given) {
      for (const std::string& k : group) merged.erase(k);
    }
  }
  for (const auto& [key, v] : entry.items()) merged[key] = v;
  return merged;
}

// A "flaky" or "skip" pattern names a case: its full name, a glob over full names, or the entry's
// name (every case of the entry).
bool pattern_matches(const std::string& pattern, const GoldenCase& c) {
  return pattern == c.base || pattern == c.name || fnmatch(pattern.c_str(), c.name.c_str(), 0) == 0;
}

// The "flaky" and "skip" lists, applied to the expanded cases. Each item is an object
// {case, reason[, retries]} whose pattern must match a case of this manifest.
std::optional<Error> apply_case_lists(const json& doc, const std::string& path, Manifest& m) {
  for (const char* list : {"skip", "flaky"}) {
    if (!doc.contains(list)) continue;
    const bool skip = std::string(list) == "skip";
    const json& items = doc[list];
    if (!items.is_array()) {
      return file_error(path, "field '" + std::string(list) + "': expected an array of {case, " +
                                  (skip ? "reason}" : "reason[, retries]}"));
    }
    for (size_t i = 0; i < items.size(); ++i) {
      const json& item = items[i];
      const std::string field = std::string(list) + "[" + std::to_string(i) + "]";
      if (!item.is_object()) {
        return file_error(path, "field '" + field + "': expected an object {case, reason" +
                                    (skip ? "}" : "[, retries]}"));
      }
      for (const auto& [key, v] : item.items()) {
        if (!(skip ? kSkipFields : kFlakyFields).count(key)) {
          return file_error(
              path, "field '" + field + "." + key + "': unknown field (expected " +
                        (skip ? "case, reason or comment)" : "case, reason, retries or comment)"));
        }
      }
      for (const char* key : {"case", "reason"}) {
        if (!item.contains(key) || !item[key].is_string() || item[key].get<std::string>().empty()) {
          return file_error(path,
                            "field '" + field + "." + key + "': missing or not a non-empty string");
        }
      }
      int retries = kDefaultFlakyRetries;
      if (item.contains("retries")) {
        if (!manifest::integer_in(item["retries"], 1, kMaxRetries)) {
          return file_error(path, "field '" + field + ".retries': expected an integer " +
                                      describe_range(int64_t{1}, int64_t{kMaxRetries}));
        }
        retries = item["retries"].get<int>();
      }
      const std::string pattern = item["case"].get<std::string>();
      const std::string reason = item["reason"].get<std::string>();
      bool any = false;
      for (GoldenCase& c : m.cases) {
        if (!pattern_matches(pattern, c)) continue;
        any = true;
        if (skip) {
          c.skip_reason = reason;
        } else {
          c.flaky_reason = reason;
          c.flaky_retries = retries;
        }
      }
      if (!any) {
        return file_error(path, "field '" + field + ".case': '" + pattern +
                                    "' matches no case of this manifest (an entry name, a case "
                                    "name or a glob over case names)");
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Result<Manifest> parse_manifest(const std::string& text, const std::string& path) {
  auto parsed = parse_top_level(text, path);
  if (!parsed) return std::move(parsed).error();
  const json& doc = *parsed;
  const fs::path dir = fs::path(path).parent_path();
  Manifest m;
  m.path = path;
  const std::string golden_dir =
      doc.contains("golden_dir") ? doc["golden_dir"].get<std::string>() : "golden";
  m.golden_dir = (dir / golden_dir).lexically_normal().string();
  const json defaults = doc.contains("defaults") ? doc["defaults"] : json::object();
  std::set<std::string> names, case_names;
  const json& cases = doc["cases"];
  for (size_t i = 0; i < cases.size(); ++i) {
    const json& entry = cases[i];
    GoldenCase proto;
    proto.manifest = path;
    proto.golden_dir = m.golden_dir;
    proto.base = "case#" + std::to_string(i);
    auto fail = [&](const FieldError& err) {
      GoldenCase bad = proto;
      bad.name = proto.base;
      bad.error = path + ": case '" + proto.base + "': field '" + err.field + "': " + err.message;
      m.cases.push_back(std::move(bad));
    };
    if (!entry.is_object()) {
      fail({"cases[" + std::to_string(i) + "]", "expected an object"});
      continue;
    }
    if (entry.contains("name") && entry["name"].is_string()) {
      proto.base = entry["name"].get<std::string>();
    }
    if (auto err = manifest::check_entry(entry, proto.base, names)) {
      fail(*err);
      continue;
    }
    const json merged = merge_defaults(defaults, entry);
    proto.golden_base = proto.base;
    if (auto e = manifest::parse_common(merged, dir, proto)) {
      fail(*e);
      continue;
    }
    std::vector<GoldenCase> expanded;
    const size_t cases_left = kMaxManifestCases - std::min(m.cases.size(), kMaxManifestCases);
    if (auto e = manifest::expand(merged, proto, cases_left, expanded)) {
      fail(*e);
      continue;
    }
    // A repeated size, time or backend (or another entry's expansion) would give two cases one
    // name, one golden and one render.
    const auto dup = std::find_if(expanded.begin(), expanded.end(), [&](const GoldenCase& c) {
      return !case_names.insert(c.name).second;
    });
    if (dup != expanded.end()) {
      GoldenCase bad = proto;
      bad.name = proto.base;
      bad.error = path + ": case '" + proto.base + "': expands to the case name '" + dup->name +
                  "' twice (a repeated size, time or backend, or another entry's case)";
      m.cases.push_back(std::move(bad));
      continue;
    }
    for (GoldenCase& c : expanded) m.cases.push_back(std::move(c));
  }
  if (auto err = apply_case_lists(doc, path, m)) return *err;
  return m;
}

Result<Manifest> load_manifest(const std::string& path) {
  // A regular file of at most input_limits().manifest: a FIFO or a device is refused unopened.
  auto text = read_input_file(path, input_limits().manifest);
  if (!text) return file_error(path, "cannot read the manifest: " + text.error().message);
  return parse_manifest(*text, path);
}

Result<std::vector<std::string>> find_manifests(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(p, ec)) {
        const std::string name = entry.path().filename().string();
        const std::string suffix = kManifestSuffix;
        if (name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
          found.push_back(entry.path().string());
        }
      }
      if (found.empty()) {
        return make_error(ErrorKind::kInput, p + ": no manifest (*" + std::string(kManifestSuffix) +
                                                 ") in this folder");
      }
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      out.push_back(p);
    } else {
      return make_error(ErrorKind::kInput, p + ": no such manifest file or folder");
    }
  }
  return out;
}

bool is_selected(const GoldenCase& c, const CaseSelection& s) {
  // An entry that could not be read is named by its base only: it matches any case name below it.
  auto names_match = [&](const std::string& wanted) {
    return wanted == c.name || (!c.error.empty() && wanted.rfind(c.base + "/", 0) == 0);
  };
  if (!s.exact.empty() && std::none_of(s.exact.begin(), s.exact.end(), names_match)) return false;
  if (!s.filters.empty()) {
    bool any = false;
    for (const std::string& f : s.filters) {
      const bool glob = f.find_first_of("*?[") != std::string::npos;
      any = any || (glob ? fnmatch(f.c_str(), c.name.c_str(), 0) == 0
                         : c.name.find(f) != std::string::npos);
    }
    if (!any) return false;
  }
  return in_shard(c.name, s.shard_index, s.shard_count);
}

}  // namespace toyrun
