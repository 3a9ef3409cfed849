// Reports of a golden run: the summary table printed at the end, the JSON report and JUnit XML.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "toyrun/harness/golden.hpp"
#include "toyrun/harness/json_number.hpp"
#include "toyrun/harness/review_page.hpp"  // shell_quote
#include "toyrun/harness/xml.hpp"

namespace toyrun {
namespace {

using nlohmann::json;

json four(const std::array<double, 4>& v) {
  return json::array({json_number(v[0]), json_number(v[1]), json_number(v[2]), json_number(v[3])});
}

std::string worst_text(const CaseReport& c) {
  if (c.result == CaseResult::kError) return c.messages.empty() ? "error" : "error (see above)";
  if (c.result == CaseResult::kUpdated) return "golden written";
  if (c.result == CaseResult::kSkipped) return c.messages.empty() ? "skipped" : c.messages.front();
  std::string text = c.messages.empty() ? "-" : c.messages.front();
  if (const CheckOutcome* w = c.worst()) text = w->message();
  if (c.result == CaseResult::kFlaky) {
    text += " (passed on attempt " + std::to_string(c.attempts) + ")";
  }
  if (c.accepted) text += " (accepted baseline " + c.accepted->file + ")";
  return text;
}

}  // namespace

std::string summary_table(const SuiteReport& report) {
  size_t name_width = 4;
  for (const CaseReport& c : report.cases) name_width = std::max(name_width, c.name.size());
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s  %-7s  %9s  %9s  %9s  %s\n", static_cast<int>(name_width),
                "case", "result", "time", "compile", "draw", "worst metric");
  out += buf;
  for (const CaseReport& c : report.cases) {
    std::snprintf(buf, sizeof buf, "%-*s  %-7s  %6.0f ms  %6.0f ms  %6.0f ms  %s%s\n",
                  static_cast<int>(name_width), c.name.c_str(), to_string(c.result), c.time_ms,
                  c.compile_ms, c.draw_ms, worst_text(c).c_str(),
                  c.reused ? " (render reused)" : "");
    out += buf;
    for (const std::string& w : c.warnings) out += "  warning: " + w + "\n";
  }
  std::snprintf(buf, sizeof buf,
                "%zu cases: %d passed, %d failed, %d errors, %d goldens written; %.2f s\n",
                report.cases.size(), report.count(CaseResult::kPass),
                report.count(CaseResult::kFail), report.count(CaseResult::kError),
                report.count(CaseResult::kUpdated), report.wall_ms / 1000.0);
  out += buf;
  // Flaky and skipped cases do not fail the run, so they get a line of their own.
  const int flaky = report.count(CaseResult::kFlaky), skipped = report.count(CaseResult::kSkipped);
  if (flaky + skipped > 0) {
    std::snprintf(buf, sizeof buf, "%d flaky (passed on a retry), %d skipped\n", flaky, skipped);
    out += buf;
  }
  for (const std::string& e : report.manifest_errors) out += "manifest error: " + e + "\n";
  return out;
}

namespace {

// One case of the --json report; `report_dir` (the report's folder, or empty) for the
// artifacts relative to it.
json case_json(const CaseReport& c, const std::filesystem::path& report_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  json checks = json::array();
  for (const CheckOutcome& o : c.checks) {
    checks.push_back({{"metric", metric_name(o.check)},
                      {"channel", to_string(o.check.channel)},
                      {is_lower_bound(o.check.metric) ? "min" : "max", json_number(o.check.bound)},
                      {"threshold", json_number(o.check.threshold)},
                      {"value", json_number(o.value)},
                      {"ok", o.ok},
                      {"budget_used", json_number(o.budget_used())}});
  }
  json j = {{"name", c.name},
            {"result", to_string(c.result)},
            {"manifest", c.manifest},
            {"golden", c.golden},
            {"backend", c.backend},
            {"renderer", c.renderer},
            {"time_ms", c.time_ms},
            {"reused_render", c.reused},
            {"messages", c.messages},
            {"checks", checks},
            {"artifacts", c.artifacts},
            {"compile_ms", c.compile_ms},
            {"draw_ms", c.draw_ms},
            {"simulate_ms", c.simulate_ms},
            {"frames_simulated", c.frames_simulated}};
  if (!c.warnings.empty()) j["warnings"] = c.warnings;
  j["attempts"] = c.attempts;
  if (!c.retry_notes.empty()) j["retry_notes"] = c.retry_notes;
  if (!c.known_flaky.empty()) j["known_flaky"] = c.known_flaky;
  if (!c.baseline_file.empty()) {
    json b = {{"file", c.baseline_file}, {"kind", c.accepted ? "accepted" : "primary"}};
    if (c.accepted) {
      b["renderer"] = c.accepted->renderer;
      b["cpu_vendor"] = c.accepted->cpu_vendor;
      b["accepted"] = c.accepted->accepted;
    }
    j["baseline"] = b;
  }
  // For the review page (review_page.hpp): the artifacts by kind, relative to the report's
  // folder, and the command that rewrites a failed case's golden.
  if (!report_dir.empty() && !c.artifacts.empty()) {
    json rel = json::object();
    for (const std::string& a : c.artifacts) {
      const fs::path abs = fs::absolute(a, ec).lexically_normal();
      rel[fs::path(a).stem().string()] = abs.lexically_relative(report_dir).generic_string();
    }
    j["artifacts_relative"] = rel;
  }
  if (c.result == CaseResult::kFail && !c.manifest.empty()) {
    j["update_command"] =
        "toyrun test " + shell_quote(c.manifest) + " --update --case " + shell_quote(c.name);
  }
  if (c.comparison) {
    const Comparison& m = *c.comparison;
    j["metrics"] = {{"max_abs", json_number(m.max_abs)},
                    {"rmse", json_number(m.rmse)},
                    {"psnr", json_number(m.psnr)},
                    {"ssim", json_number(m.ssim)},
                    {"fraction_over_1_255", json_number(m.fraction_over)},
                    {"mean_diff", four(m.mean_diff)},
                    {"stddev_diff", four(m.stddev_diff)},
                    {"worst_pixel", {m.worst_x, m.worst_y}}};
  }
  return j;
}

}  // namespace

std::string report_json(const SuiteReport& report, const std::string& report_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path report_dir =
      report_path.empty() ? fs::path() : fs::absolute(report_path, ec).parent_path();
  json cases = json::array();
  for (const CaseReport& c : report.cases) {
    cases.push_back(case_json(c, report_dir));
  }
  json devices = json::object();
  for (const auto& [name, d] : report.devices) {
    devices[name] = {{"backend", d.backend},
                     {"vendor", d.vendor},
                     {"renderer", d.renderer},
                     {"version", d.version}};
  }
  json out = {{"toyrun_version", TOYRUN_VERSION},
              {"exit_code", report.exit_code()},
              {"summary",
               {{"cases", report.cases.size()},
                {"passed", report.count(CaseResult::kPass)},
                {"failed", report.count(CaseResult::kFail)},
                {"errors", report.count(CaseResult::kError)},
                {"updated", report.count(CaseResult::kUpdated)},
                {"flaky", report.count(CaseResult::kFlaky)},
                {"skipped", report.count(CaseResult::kSkipped)},
                {"wall_ms", report.wall_ms}}},
              {"manifest_errors", report.manifest_errors},
              {"devices", devices},
              {"cases", cases}};
  if (report.shard) {
    out["shard"] = {{"index", report.shard->index},
                    {"count", report.shard->count},
                    {"suite_cases", report.shard->suite_cases},
                    {"suite_id", report.shard->suite_id}};
  }
  return out.dump(2) + "\n";
}

std::string suite_id(std::vector<std::string> case_names) {
  std::sort(case_names.begin(), case_names.end());
  std::string all;
  for (const std::string& n : case_names) all += n + "\n";
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(case_hash(all)));
  return buf;
}

std::string junit_xml(const SuiteReport& report) {
  char buf[256];
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  const int failures = report.count(CaseResult::kFail);
  const int errors =
      report.count(CaseResult::kError) + static_cast<int>(report.manifest_errors.size());
  const int skipped = report.count(CaseResult::kSkipped);
  // skipped="N" only when a case was skipped: the attributes of a run without are as before.
  const std::string skipped_attr =
      skipped > 0 ? " skipped=\"" + std::to_string(skipped) + "\"" : std::string();
  // The <testsuites> element and its one <testsuite>, with the same counts.
  for (const char* open : {"<testsuites name=\"toyrun golden\"", "  <testsuite name=\"golden\""}) {
    std::snprintf(buf, sizeof buf,
                  "%s tests=\"%zu\" failures=\"%d\" errors=\"%d\"%s time=\"%.3f\">\n", open,
                  report.cases.size() + report.manifest_errors.size(), failures, errors,
                  skipped_attr.c_str(), report.wall_ms / 1000.0);
    out += buf;
  }
  for (const CaseReport& c : report.cases) {
    // classname: the entry (the part before the first '/'), so CI tools group the expansions.
    const std::string classname = "golden." + c.name.substr(0, c.name.find('/'));
    std::snprintf(buf, sizeof buf, "%.3f", c.time_ms / 1000.0);
    out += "    <testcase classname=\"" + xml_escape(classname) + "\" name=\"" +
           xml_escape(c.name) + "\" time=\"" + buf + "\"";
    std::string body;
    for (const std::string& m : c.messages) body += m + "\n";
    for (const std::string& w : c.warnings) body += "warning: " + w + "\n";
    // A flaky pass is a passed test with properties saying so (and its notes in system-out);
    // the matched baseline is a property of every compared case that is not the primary.
    std::string props;
    auto prop = [&props](const std::string& name, const std::string& value) {
      props += "        <property name=\"" + xml_escape(name) + "\" value=\"" + xml_escape(value) +
               "\"/>\n";
    };
    if (c.result == CaseResult::kFlaky) prop("flaky", "true");
    if (c.attempts > 1) prop("attempts", std::to_string(c.attempts));
    if (!c.known_flaky.empty()) prop("known_flaky", c.known_flaky);
    if (c.accepted) prop("baseline", c.baseline_file);
    if (!props.empty()) props = "      <properties>\n" + props + "      </properties>\n";
    if (c.result == CaseResult::kSkipped) {
      const std::string first = c.messages.empty() ? "skipped" : c.messages.front();
      out += ">\n" + props + "      <skipped message=\"" + xml_escape(first) +
             "\"/>\n    </testcase>\n";
    } else if (c.result == CaseResult::kFail || c.result == CaseResult::kError) {
      const char* tag = c.result == CaseResult::kFail ? "failure" : "error";
      const std::string first = c.messages.empty() ? to_string(c.result) : c.messages.front();
      out += ">\n" + props + "      <" + std::string(tag) + " message=\"" + xml_escape(first) +
             "\">" + xml_escape(body) + "</" + tag + ">\n    </testcase>\n";
    } else if (!body.empty() || !props.empty()) {
      out += ">\n" + props +
             (body.empty() ? "" : "      <system-out>" + xml_escape(body) + "</system-out>\n") +
             "    </testcase>\n";
    } else {
      out += "/>\n";
    }
  }
  for (const std::string& e : report.manifest_errors) {
    out +=
        "    <testcase classname=\"golden.manifest\" name=\"manifest\" time=\"0\">\n"
        "      <error message=\"" +
        xml_escape(e) + "\">" + xml_escape(e) + "</error>\n    </testcase>\n";
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace toyrun
