// The fields of one golden manifest entry (manifest_entry.hpp): checked, read into a
// GoldenCase and expanded into its cases (sizes x times or frames x backends); and a case's
// names and paths.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include "manifest_entry.hpp"
#include "toyrun/input_file.hpp"
#include "toyrun/render_spec.hpp"
#include "toyrun/strict_number.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun::manifest {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Fields of an entry; all but name and golden may also stand in "defaults".
const std::set<std::string> kCaseFields = {"name",      "shader",   "golden",  "size",
                                           "sizes",     "time",     "times",   "frame",
                                           "frames",    "fps",      "mouse",   "input",
                                           "date",      "channels", "defines", "backend",
                                           "backends",  "float",    "timeout", "allow_non_finite",
                                           "precision", "checks",   "comment"};
const std::set<std::string> kCheckFields = {"metric",    "max",     "min",
                                            "threshold", "channel", "comment"};

bool valid_name(const std::string& name);

// Exact: two different times never share a case name or a golden (%g made 1000000 and 1000001
// both "1e+06").
std::string format_time(double t) { return exact_number(t); }

// A JSON number within [min, max] (nlohmann reads 1e999 as infinity).
bool real_in(const json& v, double min, double max) {
  return v.is_number() && v.get<double>() >= min && v.get<double>() <= max;
}

// Returns the array form of a field that may be given once (`one`) or as a list (`many`).
std::optional<FieldError> list_of(const json& entry, const char* one, const char* many,
                                  std::vector<json>& out) {
  const bool has_one = entry.contains(one), has_many = entry.contains(many);
  if (has_one && has_many) {
    return FieldError{many, std::string("give either '") + one + "' or '" + many + "', not both"};
  }
  if (has_one) out = {entry[one]};
  if (has_many) {
    if (!entry[many].is_array() || entry[many].empty()) {
      return FieldError{many, "expected a non-empty array"};
    }
    out.assign(entry[many].begin(), entry[many].end());
  }
  return std::nullopt;
}

std::optional<FieldError> parse_checks(const json& value, std::vector<Check>& out) {
  if (!value.is_array()) return FieldError{"checks", "expected an array of {metric, max|min}"};
  for (size_t i = 0; i < value.size(); ++i) {
    const json& c = value[i];
    const std::string field = "checks[" + std::to_string(i) + "]";
    if (!c.is_object()) return FieldError{field, "expected an object {metric, max|min}"};
    for (const auto& [key, v] : c.items()) {
      if (!kCheckFields.count(key)) {
        return FieldError{field + "." + key,
                          "unknown field (expected metric, max, min, "
                          "threshold, channel or comment)"};
      }
    }
    if (!c.contains("metric") || !c["metric"].is_string()) {
      return FieldError{field + ".metric", "missing or not a string"};
    }
    Check check;
    if (Status s = parse_check_metric(c["metric"].get<std::string>(), check); !s) {
      return FieldError{field + ".metric", s.error().message};
    }
    const char* bound = is_lower_bound(check.metric) ? "min" : "max";
    const char* wrong = is_lower_bound(check.metric) ? "max" : "min";
    if (c.contains(wrong)) {
      return FieldError{field + "." + wrong,
                        metric_name(check) + " takes '" + bound + "', not '" + wrong + "'"};
    }
    if (!c.contains(bound) || !c[bound].is_number()) {
      return FieldError{field + "." + bound, "missing or not a number"};
    }
    check.bound = c[bound].get<double>();
    if (Status s = check_bound(check); !s)
      return FieldError{field + "." + bound, s.error().message};
    if (c.contains("threshold")) {
      if (check.metric != Metric::kFractionOver) {
        return FieldError{field + ".threshold", "only fraction_over takes a threshold"};
      }
      if (!real_in(c["threshold"], 0, std::numeric_limits<double>::max())) {
        return FieldError{field + ".threshold", "expected a finite number >= 0"};
      }
      check.threshold = c["threshold"].get<double>();
    }
    if (c.contains("channel")) {
      if (!c["channel"].is_string()) return FieldError{field + ".channel", "expected a string"};
      auto ch = parse_check_channel(c["channel"].get<std::string>());
      if (!ch) return FieldError{field + ".channel", ch.error().message};
      if (is_flip(check.metric) && *ch != CheckChannel::kAll) {
        return FieldError{field + ".channel", "FLIP compares colours: it takes no channel"};
      }
      check.channel = *ch;
    }
    out.push_back(check);
  }
  return std::nullopt;
}

// Names become folders (goldens, artifacts): keep them portable and inside their folder.
bool valid_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.back() == '/') return false;
  for (char ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.' &&
        ch != '/') {
      return false;
    }
  }
  size_t start = 0;
  while (start <= name.size()) {
    size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    const std::string part = name.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

}  // namespace

bool is_case_field(const std::string& key) { return kCaseFields.count(key) > 0; }

// A JSON integer within [min, max] (a huge one is unsigned or does not fit int).
bool integer_in(const json& v, int64_t min, int64_t max) {
  if (v.is_number_unsigned()) {  // nlohmann reads every non-negative integer as unsigned
    const uint64_t u = v.get<uint64_t>();
    return u <= static_cast<uint64_t>(max) && (min <= 0 || u >= static_cast<uint64_t>(min));
  }
  return v.is_number_integer() && v.get<int64_t>() >= min && v.get<int64_t>() <= max;
}

// The entry's name and fields, before its values are read.
std::optional<FieldError> check_entry(const json& entry, const std::string& base,
                                      std::set<std::string>& names) {
  for (const auto& [key, v] : entry.items()) {
    if (!kCaseFields.count(key)) return FieldError{key, "unknown field"};
  }
  if (!entry.contains("name") || !entry["name"].is_string() || base.empty()) {
    return FieldError{"name", "missing or not a non-empty string"};
  }
  if (!valid_name(base)) {
    return FieldError{"name",
                      "use letters, digits, '_', '-', '.' and '/' (no empty or '..' parts)"};
  }
  if (!names.insert(base).second) return FieldError{"name", "duplicate name"};
  return std::nullopt;
}

namespace {

// The entry's input timeline and date.
std::optional<FieldError> parse_input_and_date(const json& e, const fs::path& dir, GoldenCase& c) {
  if (e.contains("input")) {       // an input timeline (input_timeline.hpp), inline or a file
    if (e["input"].is_string()) {  // a path relative to the manifest (what view --record writes)
      auto t =
          load_input_timeline((dir / e["input"].get<std::string>()).lexically_normal().string());
      if (!t) return FieldError{"input", t.error().message};
      c.spec.input = std::move(t).value();
    } else if (e["input"].is_object()) {
      auto t = parse_input_timeline(e["input"].dump(), "input");
      if (!t) return FieldError{"input", t.error().message.substr(std::string("input: ").size())};
      c.spec.input = std::move(t).value();
    } else {
      return FieldError{"input", "expected {\"events\": [...]} or the path of such a file"};
    }
  }
  if (e.contains("date")) {
    if (!e["date"].is_string()) return FieldError{"date", "expected \"YYYY-MM-DD[THH:MM:SS]\""};
    auto d = parse_date(e["date"].get<std::string>());
    if (!d) return FieldError{"date", d.error().message};
    c.spec.date = *d;
  }
  return std::nullopt;
}

// The entry's -D defines and channel overrides.
std::optional<FieldError> parse_defines_and_channels(const json& e, const fs::path& dir,
                                                     GoldenCase& c) {
  if (e.contains("defines")) {
    if (!e["defines"].is_array()) return FieldError{"defines", "expected an array of strings"};
    for (const json& d : e["defines"]) {
      if (!d.is_string()) return FieldError{"defines", "expected \"NAME\" or \"NAME=VALUE\""};
      auto def = parse_define(d.get<std::string>());
      if (!def) return FieldError{"defines", def.error().message};
      c.spec.scene.defines.push_back(*def);
      c.define_flags.push_back(d.get<std::string>());
    }
  }
  if (e.contains("channels")) {
    if (!e["channels"].is_object()) {
      return FieldError{"channels", "expected an object {\"0\": SPEC, ..., \"3\": SPEC}"};
    }
    for (const auto& [key, v] : e["channels"].items()) {
      const std::string field = "channels." + key;
      if (key.size() != 1 || key[0] < '0' || key[0] >= '0' + kChannelCount) {
        return FieldError{field, "channel keys are \"0\" to \"3\""};
      }
      if (!v.is_string()) return FieldError{field, "expected a channel string, as an #iChannelN directive takes"};
      auto spec = parse_channel_flag(v.get<std::string>(), dir.string(), c.manifest + ": " + field);
      if (!spec) return FieldError{field, spec.error().message};
      c.spec.scene.channel_overrides[key[0] - '0'] = *spec;
      c.channel_flags.push_back(key + ":" + v.get<std::string>());
    }
  }
  return std::nullopt;
}

}  // namespace

// Fills everything but the expanded dimensions (size, time/frame, backend).
std::optional<FieldError> parse_common(const json& e, const fs::path& dir, GoldenCase& c) {
  if (!e.contains("shader") || !e["shader"].is_string()) {
    return FieldError{"shader", "missing or not a string (a path relative to the manifest)"};
  }
  c.shader_text = e["shader"].get<std::string>();
  c.spec.shader = (dir / c.shader_text).lexically_normal().string();
  if (e.contains("golden")) {
    if (!e["golden"].is_string() || !valid_name(e["golden"].get<std::string>())) {
      return FieldError{"golden", "expected a relative path of letters, digits, _ - . /"};
    }
    c.golden_base = e["golden"].get<std::string>();
  }
  if (e.contains("fps")) {
    if (!real_in(e["fps"], kMinFps, kMaxFps)) {
      return FieldError{"fps", "expected a number " + describe_range(kMinFps, kMaxFps)};
    }
    c.spec.fps = e["fps"].get<double>();
  }
  if (e.contains("timeout")) {
    if (!real_in(e["timeout"], 0, kMaxTimeoutSeconds)) {
      return FieldError{"timeout", "expected seconds " + describe_range(0.0, kMaxTimeoutSeconds) +
                                       " (0: no limit)"};
    }
    c.spec.timeout_s = e["timeout"].get<double>();
  }
  for (const char* flag : {"float", "allow_non_finite"}) {
    if (!e.contains(flag)) continue;
    if (!e[flag].is_boolean()) return FieldError{flag, "expected true or false"};
    (std::string(flag) == "float" ? c.spec.target.float_target : c.allow_non_finite) = e[flag];
  }
  if (e.contains("precision")) {
    if (!e["precision"].is_string())
      return FieldError{"precision", "expected \"webgl\" or \"driver\""};
    auto p = parse_precision_mode(e["precision"].get<std::string>());
    if (!p) return FieldError{"precision", p.error().message};
    c.spec.scene.webgl.precision = *p;
  }
  if (e.contains("mouse")) {
    if (!e["mouse"].is_string()) return FieldError{"mouse", "expected a string \"x,y,z,w\""};
    auto m = parse_mouse(e["mouse"].get<std::string>());
    if (!m) return FieldError{"mouse", m.error().message};
    c.spec.mouse = *m;
  }
  if (auto err = parse_input_and_date(e, dir, c)) return err;
  if (auto err = parse_defines_and_channels(e, dir, c)) return err;
  if (e.contains("checks")) {
    if (auto err = parse_checks(e["checks"], c.checks)) return err;
  }
  if (c.checks.empty()) return FieldError{"checks", "a case needs at least one check"};
  return std::nullopt;
}

std::optional<FieldError> expand(const json& e, const GoldenCase& proto, size_t cases_left,
                                 std::vector<GoldenCase>& out) {
  std::vector<json> sizes = {json("800x450")}, times, frames, backends = {json("egl")};
  if (auto err = list_of(e, "size", "sizes", sizes)) return err;
  if (auto err = list_of(e, "time", "times", times)) return err;
  if (auto err = list_of(e, "frame", "frames", frames)) return err;
  if (auto err = list_of(e, "backend", "backends", backends)) return err;
  if (!times.empty() && !frames.empty()) {
    return FieldError{"frames", "give times or frames, not both"};
  }
  struct When {
    std::optional<double> time;
    std::optional<int> frame;
  };
  std::vector<When> whens;
  for (const json& t : times) {
    if (!real_in(t, 0, kMaxTimeSeconds)) {
      return FieldError{"times", "expected numbers " + describe_range(0.0, kMaxTimeSeconds)};
    }
    whens.push_back({t.get<double>(), std::nullopt});
  }
  for (const json& f : frames) {
    if (!integer_in(f, 0, kMaxFrameIndex)) {
      return FieldError{"frames",
                        "expected integers " + describe_range(int64_t{0}, int64_t{kMaxFrameIndex})};
    }
    whens.push_back({std::nullopt, f.get<int>()});
  }
  if (whens.empty()) whens.push_back({0.0, std::nullopt});
  // Counted before anything is built: lists of a few thousand entries each multiply fast.
  const double count = static_cast<double>(sizes.size()) * static_cast<double>(whens.size()) *
                       static_cast<double>(backends.size());
  if (count > static_cast<double>(cases_left)) {
    return FieldError{sizes.size() > 1   ? "sizes"
                      : whens.size() > 1 ? "times"
                                         : "backends",
                      "expands to " + exact_number(count) + " cases (" +
                          std::to_string(sizes.size()) + " sizes x " +
                          std::to_string(whens.size()) + " times x " +
                          std::to_string(backends.size()) + " backends); a manifest may have " +
                          "at most " + std::to_string(kMaxManifestCases) + " cases"};
  }
  for (const json& s : sizes) {
    auto size = s.is_string() ? parse_size(s.get<std::string>())
                              : Result<std::pair<int, int>>(make_error(ErrorKind::kInput, ""));
    if (!size) return FieldError{"sizes", "expected \"WxH\" strings such as \"800x450\""};
    const auto [w, h] = *size;
    for (const When& when : whens) {
      for (const json& b : backends) {
        if (!b.is_string()) return FieldError{"backends", "expected \"egl\" or \"osmesa\""};
        auto backend = parse_backend(b.get<std::string>());
        if (!backend) return FieldError{"backends", backend.error().message};
        GoldenCase c = proto;
        c.spec.target.width = w;
        c.spec.target.height = h;
        c.spec.time = when.time;
        c.spec.frame = when.frame;
        c.spec.context.backend = *backend;
        c.name = c.base + "/" + c.size_tag() + "/" + c.time_tag() + "/" + to_string(*backend);
        out.push_back(std::move(c));
      }
    }
  }
  return std::nullopt;
}

}  // namespace toyrun::manifest

namespace toyrun {

namespace fs = std::filesystem;

std::string GoldenCase::size_tag() const {
  return std::to_string(spec.target.width) + "x" + std::to_string(spec.target.height);
}

std::string GoldenCase::time_tag() const {
  // Appended, not "f" + std::to_string(...): GCC 12 reports a false -Wrestrict there (bug 105329).
  std::string tag(1, spec.frame ? 'f' : 't');
  tag += spec.frame ? std::to_string(*spec.frame) : manifest::format_time(spec.time.value_or(0.0));
  return tag;
}

std::string GoldenCase::golden_path() const {
  return (fs::path(golden_dir) / golden_base / size_tag() /
          (time_tag() + (spec.target.float_target ? ".exr" : ".png")))
      .string();
}

std::string GoldenCase::record_path() const {
  return fs::path(golden_path()).replace_extension(".json").string();
}

}  // namespace toyrun
