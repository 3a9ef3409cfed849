// bench's CSV and JSON reports.
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "toyrun/harness/bench.hpp"
#include "toyrun/harness/json_number.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// bench_json's fields read back with their types checked: a field of another type throws
// FieldError naming it ("points[1].frame_ms.median is a string, not a number"); one that is
// absent is an error unless the reader gives a default.
struct FieldError {
  std::string message;
};

const char* json_kind(const nlohmann::json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

class Fields {
 public:
  Fields(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {}

  size_t size() const { return j_.size(); }
  bool has(const char* key) const { return j_.contains(key) && !j_[key].is_null(); }
  std::string text(const char* key, std::optional<std::string> fallback = {}) const {
    const nlohmann::json* v = find(key, fallback.has_value());
    if (!v) return *fallback;
    check(v->is_string(), key, *v, "a string");
    return v->get<std::string>();
  }
  // JSON has no infinity: bench_json writes a non-finite figure as null, read back as +Inf.
  double number(const char* key, std::optional<double> fallback = {}) const {
    const nlohmann::json* v = find(key, fallback.has_value());
    if (!v) return *fallback;
    if (v->is_null()) return std::numeric_limits<double>::infinity();
    check(v->is_number(), key, *v, "a number");
    return v->get<double>();
  }
  // Checked first: get<int>() casts 1e300 or 2^40 without a word.
  int integer(const char* key, std::optional<int> fallback = {}) const {
    const nlohmann::json* v = find(key, fallback.has_value());
    return v ? integer_value(*v, name(key)) : *fallback;
  }
  int integer_at(size_t index) const { return integer_value(j_.at(index), name(index)); }
  bool boolean(const char* key, bool fallback) const {
    const nlohmann::json* v = find(key, true);
    if (!v) return fallback;
    check(v->is_boolean(), key, *v, "true or false");
    return v->get<bool>();
  }
  Fields object(const char* key) const {
    const nlohmann::json& v = *find(key, false);
    check(v.is_object(), key, v, "an object");
    return Fields(v, name(key));
  }
  Fields object_at(size_t index) const {
    const nlohmann::json& v = j_.at(index);
    if (!v.is_object()) wrong(name(index), v, "an object");
    return Fields(v, name(index));
  }
  Fields list(const char* key) const {
    const nlohmann::json& v = *find(key, false);
    check(v.is_array(), key, v, "an array");
    return Fields(v, name(key));
  }
  std::vector<std::string> texts(const char* key) const {
    const Fields l = list(key);
    std::vector<std::string> out;
    for (size_t i = 0; i < l.size(); ++i) {
      const nlohmann::json& v = l.j_.at(i);
      if (!v.is_string()) wrong(l.name(i), v, "a string");
      out.push_back(v.get<std::string>());
    }
    return out;
  }
  // {"NAME": "VALUE", ...}; absent: none.
  std::vector<Define> defines(const char* key) const {
    std::vector<Define> out;
    if (!j_.contains(key)) return out;
    const Fields d = object(key);
    for (const auto& [define, value] : d.j_.items()) {
      if (!value.is_string()) wrong(d.name(define.c_str()), value, "a string");
      out.push_back({define, value.get<std::string>()});
    }
    return out;
  }

 private:
  std::string name(const char* key) const { return where_.empty() ? key : where_ + "." + key; }
  std::string name(size_t index) const { return where_ + "[" + std::to_string(index) + "]"; }
  const nlohmann::json* find(const char* key, bool optional) const {
    const auto it = j_.find(key);
    if (it != j_.end()) return &*it;
    if (!optional) throw FieldError{"no '" + name(key) + "' field"};
    return nullptr;
  }
  void check(bool ok, const char* key, const nlohmann::json& v, const char* expected) const {
    if (!ok) wrong(name(key), v, expected);
  }
  [[noreturn]] static void wrong(const std::string& field, const nlohmann::json& v,
                                 const char* expected) {
    throw FieldError{field + " is " + json_kind(v) + ", not " + expected};
  }
  static int integer_value(const nlohmann::json& v, const std::string& field) {
    const bool ok = v.is_number_unsigned() ? v.get<uint64_t>() <= INT_MAX
                    : v.is_number_integer()
                        ? v.get<int64_t>() >= INT_MIN && v.get<int64_t>() <= INT_MAX
                        : false;
    if (!ok) {
      throw FieldError{field + " is " + (v.is_number() ? v.dump() : json_kind(v)) +
                       ", not an integer"};
    }
    return v.get<int>();
  }

  const nlohmann::json& j_;
  std::string where_;
};

BenchPoint read_point(const Fields& q) {
  BenchPoint p;
  p.label = q.text("label");
  p.config.defines = q.defines("defines");
  p.config.width = q.integer("width");
  p.config.height = q.integer("height");
  p.config.supersample = q.integer("supersample", 1);
  p.compile_ms = q.number("compile_ms", 0.0);
  p.first_frame_ms = q.number("first_frame_ms", 0.0);
  const Fields t = q.object("frame_ms");
  p.frame_ms.median = t.number("median");
  p.frame_ms.p10 = t.number("p10", p.frame_ms.median);
  p.frame_ms.p90 = t.number("p90", p.frame_ms.median);
  p.frame_ms.repeats = t.integer("repeats", 0);
  const Fields e = q.object("error");
  p.error.rmse = e.number("rmse");
  p.error.max_abs = e.number("max_abs");
  p.error.ssim = e.number("ssim");
  p.error.fraction_over = e.number("fraction_over");
  if (e.has("flip")) p.error.flip = e.number("flip");  // null: not measured
  p.pareto = q.boolean("pareto", false);
  return p;
}

}  // namespace

std::string bench_csv(const BenchResult& r) {
  std::ostringstream out;
  out << "label";
  for (const std::string& a : r.axes) out << "," << csv_field(a);
  out << ",width,height,supersample,compile_ms,first_frame_ms,median_ms,p10_ms,p90_ms,mad_ms,"
         "repeats,rmse,"
         "max_abs,ssim,fraction_over,flip,nan,inf,pareto\n";
  for (const BenchPoint& p : r.points) {
    out << csv_field(p.label);
    for (const std::string& a : r.axes) out << "," << csv_field(p.config.value_of(a));
    out << "," << p.config.width << "," << p.config.height << "," << p.config.supersample << ","
        << num(p.compile_ms) << "," << num(p.first_frame_ms) << "," << num(p.frame_ms.median) << ","
        << num(p.frame_ms.p10) << "," << num(p.frame_ms.p90) << "," << num(p.frame_ms.mad) << ","
        << p.frame_ms.repeats << "," << num(p.error.rmse) << "," << num(p.error.max_abs) << ","
        << num(p.error.ssim) << "," << num(p.error.fraction_over) << ","
        << (p.error.flip ? num(*p.error.flip) : std::string()) << "," << p.non_finite.nan_count
        << "," << p.non_finite.inf_count << "," << (p.pareto ? 1 : 0) << "\n";
  }
  return out.str();
}

std::string bench_json(const BenchResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const BenchPoint& p : r.points) {
    nlohmann::json defines = nlohmann::json::object();
    for (const Define& d : p.config.defines) defines[d.name] = d.value;
    const TimingStats& t = p.frame_ms;
    const nlohmann::json flip = p.error.flip ? nlohmann::json(*p.error.flip) : nullptr;
    points.push_back({{"label", p.label},
                      {"defines", defines},
                      {"width", p.config.width},
                      {"height", p.config.height},
                      {"supersample", p.config.supersample},
                      {"compile_ms", p.compile_ms},
                      {"first_frame_ms", p.first_frame_ms},
                      {"frame_ms",
                       {{"median", t.median},
                        {"p10", t.p10},
                        {"p90", t.p90},
                        {"mad", t.mad},
                        {"min", t.min},
                        {"max", t.max},
                        {"mean", t.mean},
                        {"repeats", t.repeats}}},
                      {"error",
                       {{"rmse", p.error.rmse},
                        {"max_abs", p.error.max_abs},
                        {"ssim", p.error.ssim},
                        {"fraction_over", p.error.fraction_over},
                        {"psnr", json_number_or_null(p.error.psnr)},
                        {"flip", flip}}},
                      {"non_finite",
                       {{"nan", p.non_finite.nan_count},
                        {"inf", p.non_finite.inf_count},
                        {"first", {p.non_finite.first_x, p.non_finite.first_y}}}},
                      {"pareto", p.pareto}});
  }
  nlohmann::json reference_defines = nlohmann::json::object();
  for (const Define& d : r.reference_defines) reference_defines[d.name] = d.value;
  nlohmann::json j = {{"shader", r.shader},
                      {"device",
                       {{"backend", r.device.backend},
                        {"renderer", r.device.renderer},
                        {"version", r.device.version}}},
                      {"axes", r.axes},
                      {"reference", r.reference_label},
                      {"reference_frame_ms", r.reference_frame_ms},
                      {"all_passes", r.all_passes},
                      {"reference_file", r.reference_file},
                      {"reference_defines", reference_defines},
                      {"reference_supersample", r.reference_supersample},
                      {"size", {r.size.first, r.size.second}},
                      {"metric", to_string(r.metric)},
                      {"threshold", r.threshold},
                      {"frames_simulated", r.frames_simulated},
                      {"points", points}};
  return j.dump(2) + "\n";
}

Result<BenchResult> bench_from_json(const std::string& text, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return make_error(ErrorKind::kInput,
                      path + ": not a JSON object (a toyrun bench --out report)");
  }
  for (const char* key : {"shader", "points", "metric", "reference_file", "size"}) {
    if (!j.contains(key)) {
      return make_error(ErrorKind::kInput,
                        path + ": no '" + key +
                            "' field (a toyrun bench report, written by this version of toyrun)");
    }
  }
  BenchResult r;
  try {
    const Fields top(j, "");
    r.shader = top.text("shader");
    if (j.contains("device")) r.device.renderer = top.object("device").text("renderer", "");
    auto metric = parse_error_metric(top.text("metric"));
    if (!metric) return make_error(ErrorKind::kInput, path + ": metric: " + metric.error().message);
    r.metric = *metric;
    r.threshold = top.number("threshold", 1.0 / 255.0);
    r.reference_label = top.text("reference", "");
    r.reference_file = top.text("reference_file");
    r.reference_defines = top.defines("reference_defines");
    r.reference_supersample = top.integer("reference_supersample", 1);
    r.reference_frame_ms = top.number("reference_frame_ms", 0.0);
    r.all_passes = top.boolean("all_passes", false);
    const Fields size = top.list("size");
    if (size.size() != 2)
      throw FieldError{"size: " + std::to_string(size.size()) + " values, not 2"};
    r.size = {size.integer_at(0), size.integer_at(1)};
    if (j.contains("axes")) r.axes = top.texts("axes");
    const Fields points = top.list("points");
    for (size_t i = 0; i < points.size(); ++i) r.points.push_back(read_point(points.object_at(i)));
  } catch (const FieldError& e) {
    return make_error(ErrorKind::kInput, path + ": " + e.message);
  }
  return r;
}

Status write_bench_reports(const BenchResult& r, const std::string& prefix) {
  std::filesystem::path parent = std::filesystem::path(prefix).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
  }
  if (Status s = write_file_atomic(prefix + ".csv", bench_csv(r)); !s) return s;
  if (Status s = write_file_atomic(prefix + ".json", bench_json(r)); !s) return s;
  return write_file_atomic(prefix + ".svg", bench_svg(r));
}

}  // namespace toyrun
