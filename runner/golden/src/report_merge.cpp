#include "toyrun/harness/report_merge.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "report_fields.hpp"
#include "toyrun/input_file.hpp"

namespace toyrun {
namespace {

using nlohmann::json;

// A report of 10000 cases with all their checks is a few tens of MiB.
constexpr uint64_t kMaxReportBytes = 256 * kMiB;

Error input_error(const std::string& path, const std::string& message) {
  return make_error(ErrorKind::kInput, path + ": " + message);
}

struct Parsed {
  std::string path;
  json doc;
  ShardInfo shard;
  bool has_shard = false;
};

Result<json> parse_json(const ReportInput& in) {
  try {
    json doc = json::parse(in.text, nullptr, false);
    if (!doc.is_discarded()) return doc;
    json again = json::parse(in.text);  // throws, with the position
    (void)again;
  } catch (const json::exception& e) {
    return input_error(in.path, std::string("not JSON: ") + e.what());
  }
  return input_error(in.path, "not JSON");
}

Result<CaseResult> parse_result(const std::string& text) {
  for (CaseResult r : {CaseResult::kPass, CaseResult::kFail, CaseResult::kError,
                       CaseResult::kUpdated, CaseResult::kFlaky, CaseResult::kSkipped}) {
    if (text == to_string(r)) return r;
  }
  return make_error(ErrorKind::kInput, "'" + text + "'");
}

std::vector<std::string> strings(const json& c, const char* key) {
  std::vector<std::string> out;
  if (!c.contains(key) || !c[key].is_array()) return out;
  for (const json& s : c[key]) {
    if (s.is_string()) out.push_back(s.get<std::string>());
  }
  return out;
}

double number(const json& c, const char* key) {
  return c.contains(key) && c[key].is_number() ? c[key].get<double>() : 0.0;
}

// The checks that make a file a toyrun test report; the case entries become CaseReports.
Result<Parsed> parse_report(const ReportInput& in, std::vector<CaseReport>& cases) {
  auto doc = parse_json(in);
  if (!doc) return std::move(doc).error();
  Parsed p;
  p.path = in.path;
  p.doc = std::move(*doc);
  const json& d = p.doc;
  if (!d.is_object() || !d.contains("toyrun_version") || !d.contains("summary") ||
      !d.contains("cases") || !d["cases"].is_array()) {
    return input_error(in.path,
                       "not a toyrun test report (expected an object with toyrun_version, "
                       "summary and a \"cases\" list, as `toyrun test --json` writes)");
  }
  if (Status s = check_report_fields(d, in.path); !s) return std::move(s).error();
  if (d.contains("shard")) {
    const json& s = d["shard"];
    const bool ok = s.is_object() && s.contains("index") && s["index"].is_number_integer() &&
                    s.contains("count") && s["count"].is_number_integer() &&
                    s["count"].get<int64_t>() >= 1 && s["index"].get<int64_t>() >= 1 &&
                    s["index"].get<int64_t>() <= s["count"].get<int64_t>() &&
                    s["count"].get<int64_t>() <= 1000000;
    if (!ok)
      return input_error(in.path, "\"shard\": expected {\"index\": K, \"count\": N}, 1 <= K <= N");
    p.has_shard = true;
    p.shard.index = s["index"].get<int>();
    p.shard.count = s["count"].get<int>();
    if (s.contains("suite_cases")) {
      if (!s["suite_cases"].is_number_unsigned()) {
        return input_error(in.path, "\"shard\": \"suite_cases\" is " + json_kind(s["suite_cases"]) +
                                        ", not a case count");
      }
      p.shard.suite_cases = s["suite_cases"].get<size_t>();
    }
    if (s.contains("suite_id")) {
      if (!s["suite_id"].is_string()) {
        return input_error(
            in.path, "\"shard\": \"suite_id\" is " + json_kind(s["suite_id"]) + ", not a string");
      }
      p.shard.suite_id = s["suite_id"].get<std::string>();
    }
  }
  size_t i = 0;
  for (const json& c : d["cases"]) {
    const std::string where = "case " + std::to_string(i++);
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || !c.contains("result") ||
        !c["result"].is_string()) {
      return input_error(in.path, where +
                                      ": not a toyrun test report case (expected an object "
                                      "with \"name\" and \"result\")");
    }
    auto result = parse_result(c["result"].get<std::string>());
    if (!result) {
      return input_error(in.path, where + " (" + c["name"].get<std::string>() + "): result " +
                                      result.error().message +
                                      " (expected pass, fail, error or updated)");
    }
    if (Status s = check_case_fields(
            c, in.path + ": " + where + " (" + c["name"].get<std::string>() + ")");
        !s) {
      return std::move(s).error();
    }
    CaseReport r;
    r.name = c["name"].get<std::string>();
    r.result = *result;
    r.messages = strings(c, "messages");
    r.warnings = strings(c, "warnings");
    r.time_ms = number(c, "time_ms");
    r.compile_ms = number(c, "compile_ms");
    r.draw_ms = number(c, "draw_ms");
    r.simulate_ms = number(c, "simulate_ms");
    if (c.contains("manifest") && c["manifest"].is_string()) r.manifest = c["manifest"];
    if (c.contains("golden") && c["golden"].is_string()) r.golden = c["golden"];
    if (c.contains("backend") && c["backend"].is_string()) r.backend = c["backend"];
    if (c.contains("renderer") && c["renderer"].is_string()) r.renderer = c["renderer"];
    cases.push_back(std::move(r));
  }
  return p;
}

std::string shard_text(const Parsed& p) {
  return std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count);
}

// The reports are shards of one suite, each once; `order` gets them in shard order.
std::optional<Error> check_shards(const std::vector<Parsed>& parsed, std::vector<size_t>& order) {
  const Parsed& first = parsed.front();
  for (const Parsed& p : parsed) {
    if (p.shard.count != first.shard.count) {
      return make_error(ErrorKind::kInput, "shard count mismatch: " + first.path + " is shard " +
                                               shard_text(first) + ", " + p.path + " is shard " +
                                               shard_text(p));
    }
    if (!p.shard.suite_id.empty() && !first.shard.suite_id.empty() &&
        (p.shard.suite_id != first.shard.suite_id ||
         p.shard.suite_cases != first.shard.suite_cases)) {
      return make_error(ErrorKind::kInput,
                        first.path + " and " + p.path + " are shards of different suites (" +
                            std::to_string(first.shard.suite_cases) + " and " +
                            std::to_string(p.shard.suite_cases) + " cases in all shards; ids " +
                            first.shard.suite_id + " and " + p.shard.suite_id +
                            "): merge the reports of one run");
    }
  }
  // Shard order; a shard given twice is an error before its cases are.
  order.resize(parsed.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return parsed[a].shard.index < parsed[b].shard.index;
  });
  for (size_t k = 1; k < order.size(); ++k) {
    const Parsed& a = parsed[order[k - 1]];
    const Parsed& b = parsed[order[k]];
    if (a.has_shard && b.has_shard && a.shard.index == b.shard.index) {
      return make_error(ErrorKind::kInput,
                        a.path + " and " + b.path + " are both shard " + shard_text(a));
    }
  }
  return std::nullopt;
}

// No case is in two reports (or twice in one).
std::optional<Error> check_case_owners(const std::vector<Parsed>& parsed,
                                       const std::vector<std::vector<CaseReport>>& cases,
                                       const std::vector<size_t>& order) {
  std::unordered_map<std::string, size_t> owner;  // case name -> input
  for (size_t i : order) {
    for (const CaseReport& c : cases[i]) {
      auto [it, fresh] = owner.emplace(c.name, i);
      if (!fresh) {
        const std::string& other = parsed[it->second].path;
        return make_error(ErrorKind::kInput,
                          "case " + c.name + " is " +
                              (it->second == i ? "twice in " + other
                                               : "in both " + other + " and " + parsed[i].path));
      }
    }
  }
  return std::nullopt;
}

// The shards no report was given for, and a case count short of the suite's, as manifest
// errors after the shards' own.
void note_missing_cases(MergedReport& m, const ShardInfo& shard,
                        const std::vector<std::string>& manifest_errors) {
  const size_t suite_cases = shard.suite_cases;
  for (int k = 1; k <= m.shard_count; ++k) {
    if (std::find(m.shards.begin(), m.shards.end(), k) == m.shards.end()) {
      m.missing_shards.push_back(k);
    }
  }
  m.suite.manifest_errors = manifest_errors;
  for (int k : m.missing_shards) {
    m.suite.manifest_errors.push_back("shard " + std::to_string(k) + "/" +
                                      std::to_string(m.shard_count) +
                                      ": no report among the merged files");
  }
  if (m.missing_shards.empty() && !shard.suite_id.empty() && m.suite.cases.size() != suite_cases) {
    // A shard that stopped early (a --no-isolate run ended by a timeout) reports fewer cases.
    m.suite.manifest_errors.push_back("the shards report " + std::to_string(m.suite.cases.size()) +
                                      " cases of the suite's " + std::to_string(suite_cases));
  }
}

}  // namespace

Result<MergedReport> merge_reports(const std::vector<ReportInput>& inputs) {
  if (inputs.empty()) return make_error(ErrorKind::kUsage, "no report to merge");
  std::vector<Parsed> parsed;
  std::vector<std::vector<CaseReport>> cases(inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    auto p = parse_report(inputs[i], cases[i]);
    if (!p) return std::move(p).error();
    parsed.push_back(std::move(*p));
  }
  // A report without "shard" (an older toyrun) is taken as the whole suite, shard 1/1.
  const Parsed& first = parsed.front();
  std::vector<size_t> order;
  if (auto e = check_shards(parsed, order)) return *e;
  if (auto e = check_case_owners(parsed, cases, order)) return *e;

  MergedReport m;
  m.shard_count = first.shard.count;
  json merged_cases = json::array();
  json devices = json::object();
  json shard_list = json::array();
  std::vector<std::string> manifest_errors;
  double wall_max = 0, wall_sum = 0;
  for (size_t i : order) {
    const Parsed& p = parsed[i];
    m.shards.push_back(p.shard.index);
    for (CaseReport& c : cases[i]) m.suite.cases.push_back(std::move(c));
    for (const json& c : p.doc["cases"]) merged_cases.push_back(c);
    if (p.doc.contains("devices") && p.doc["devices"].is_object()) {
      for (const auto& [name, d] : p.doc["devices"].items()) {
        if (!devices.contains(name)) devices[name] = d;  // the first shard's, for each backend
      }
    }
    if (p.doc.contains("manifest_errors")) {
      for (const std::string& e : strings(p.doc, "manifest_errors")) {
        if (std::find(manifest_errors.begin(), manifest_errors.end(), e) == manifest_errors.end()) {
          manifest_errors.push_back(e);
        }
      }
    }
    double wall = 0;
    if (p.doc["summary"].is_object()) wall = number(p.doc["summary"], "wall_ms");
    wall_max = std::max(wall_max, wall);
    wall_sum += wall;
    shard_list.push_back({{"index", p.shard.index},
                          {"file", p.path},
                          {"cases", p.doc["cases"].size()},
                          {"wall_ms", wall},
                          {"exit_code", p.doc.value("exit_code", 0)}});
  }
  note_missing_cases(m, first.shard, manifest_errors);
  const size_t suite_cases = first.shard.suite_cases;
  m.suite.wall_ms = wall_max;  // the shards ran side by side

  json missing = json::array();
  for (int k : m.missing_shards) missing.push_back(k);
  json out = {{"toyrun_version", TOYRUN_VERSION},
              {"exit_code", m.exit_code()},
              {"summary",
               {{"cases", m.suite.cases.size()},
                {"passed", m.suite.count(CaseResult::kPass)},
                {"failed", m.suite.count(CaseResult::kFail)},
                {"errors", m.suite.count(CaseResult::kError)},
                {"updated", m.suite.count(CaseResult::kUpdated)},
                {"flaky", m.suite.count(CaseResult::kFlaky)},
                {"skipped", m.suite.count(CaseResult::kSkipped)},
                {"wall_ms", wall_max}}},
              {"manifest_errors", m.suite.manifest_errors},
              {"devices", devices},
              {"merged",
               {{"shard_count", m.shard_count},
                {"shards", shard_list},
                {"missing_shards", missing},
                {"suite_cases", suite_cases},
                {"suite_id", first.shard.suite_id},
                {"shard_wall_ms_total", wall_sum}}},
              {"cases", std::move(merged_cases)}};
  m.json = out.dump(2) + "\n";
  return m;
}

Result<MergedReport> merge_report_files(const std::vector<std::string>& paths) {
  std::vector<ReportInput> inputs;
  for (const std::string& path : paths) {
    auto text = read_input_file(path, kMaxReportBytes);
    if (!text) return input_error(path, "cannot read the report: " + text.error().message);
    inputs.push_back({path, std::move(*text)});
  }
  return merge_reports(inputs);
}

// ", 2 flaky, 1 skipped" when there are any.
std::string flaky_skipped(const SuiteReport& s) {
  std::string out;
  if (int n = s.count(CaseResult::kFlaky)) out += ", " + std::to_string(n) + " flaky";
  if (int n = s.count(CaseResult::kSkipped)) out += ", " + std::to_string(n) + " skipped";
  return out;
}

std::string merge_summary(const MergedReport& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "merged %zu of %d shards: %zu cases: %d passed, %d failed, %d errors, %d goldens "
                "written%s\n",
                m.shards.size(), m.shard_count, m.suite.cases.size(),
                m.suite.count(CaseResult::kPass), m.suite.count(CaseResult::kFail),
                m.suite.count(CaseResult::kError), m.suite.count(CaseResult::kUpdated),
                flaky_skipped(m.suite).c_str());
  return buf;
}

}  // namespace toyrun
