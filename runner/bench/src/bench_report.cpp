// bench's CSV and JSON reports.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "toyrun/harness/bench.hpp"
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

// JSON has no infinity: PSNR of identical images is written as null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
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
                        {"psnr", finite_or_null(p.error.psnr)},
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
  std::string field;
  try {
    field = "shader";
    r.shader = j["shader"].get<std::string>();
    field = "device";
    if (j.contains("device")) r.device.renderer = j["device"].value("renderer", "");
    field = "metric";
    auto metric = parse_error_metric(j["metric"].get<std::string>());
    if (!metric) return make_error(ErrorKind::kInput, path + ": metric: " + metric.error().message);
    r.metric = *metric;
    field = "threshold";
    r.threshold = j.value("threshold", 1.0 / 255.0);
    field = "reference";
    r.reference_label = j.value("reference", "");
    field = "reference_file";
    r.reference_file = j["reference_file"].get<std::string>();
    field = "reference_defines";
    const nlohmann::json reference_defines = j.value("reference_defines", nlohmann::json::object());
    for (const auto& [name, value] : reference_defines.items()) {
      r.reference_defines.push_back({name, value.get<std::string>()});
    }
    field = "reference_supersample";
    r.reference_supersample = j.value("reference_supersample", 1);
    field = "reference_frame_ms";
    r.reference_frame_ms = j.value("reference_frame_ms", 0.0);
    field = "all_passes";
    r.all_passes = j.value("all_passes", false);
    field = "size";
    r.size = {j["size"].at(0).get<int>(), j["size"].at(1).get<int>()};
    field = "axes";
    if (j.contains("axes")) r.axes = j["axes"].get<std::vector<std::string>>();
    const nlohmann::json& points = j["points"];
    if (!points.is_array()) return make_error(ErrorKind::kInput, path + ": points: not an array");
    for (size_t i = 0; i < points.size(); ++i) {
      field = "points[" + std::to_string(i) + "]";
      const nlohmann::json& q = points[i];
      BenchPoint p;
      p.label = q.at("label").get<std::string>();
      const nlohmann::json defines = q.value("defines", nlohmann::json::object());
      for (const auto& [name, value] : defines.items()) {
        p.config.defines.push_back({name, value.get<std::string>()});
      }
      p.config.width = q.at("width").get<int>();
      p.config.height = q.at("height").get<int>();
      p.config.supersample = q.value("supersample", 1);
      p.compile_ms = q.value("compile_ms", 0.0);
      p.first_frame_ms = q.value("first_frame_ms", 0.0);
      const nlohmann::json& t = q.at("frame_ms");
      p.frame_ms.median = t.at("median").get<double>();
      p.frame_ms.p10 = t.value("p10", p.frame_ms.median);
      p.frame_ms.p90 = t.value("p90", p.frame_ms.median);
      p.frame_ms.repeats = t.value("repeats", 0);
      const nlohmann::json& e = q.at("error");
      p.error.rmse = e.at("rmse").get<double>();
      p.error.max_abs = e.at("max_abs").get<double>();
      p.error.ssim = e.at("ssim").get<double>();
      p.error.fraction_over = e.at("fraction_over").get<double>();
      if (e.contains("flip") && e["flip"].is_number()) p.error.flip = e["flip"].get<double>();
      p.pareto = q.value("pareto", false);
      r.points.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& ex) {
    return make_error(ErrorKind::kInput, path + ": " + field + ": " + ex.what());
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
