#include "viewer_run.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "toyrun/image_io.hpp"

namespace toyrun::testing {

using nlohmann::json;

std::ostream& operator<<(std::ostream& os, const Rgba& c) {
  return os << "(" << c.r << "," << c.g << "," << c.b << "," << c.a << ")";
}

Rgba pixel(const Image& img, int x, int y) {
  const uint8_t* p = img.row(y) + 4 * x;
  return {p[0], p[1], p[2], p[3]};
}

std::string solid(const char* rgb) {
  return std::string("void mainImage(out vec4 c, in vec2 f) {\n  c = vec4(") + rgb + ", 1.0);\n}\n";
}

void write_in_place(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::trunc) << text;
}

ViewerRun::ViewerRun(const TempDir& tmp, const std::string& shader, const std::string& extra)
    : tmp_(tmp) {
  std::filesystem::create_directories(tmp.file("shots"));
  title_ = "toyrun: " + std::filesystem::path(shader).filename().string();
  std::vector<std::string> argv = {TOYRUN_BINARY,
                                   "view",
                                   shader,
                                   "--size",
                                   "64x48",
                                   "--event-log",
                                   log(),
                                   "--screenshot-on-reload",
                                   "--screenshot-dir",
                                   tmp.file("shots"),
                                   "--no-vsync",
                                   "--exit-after",
                                   "150"};
  std::istringstream words(extra);
  for (std::string w; words >> w;) argv.push_back(w);
  if (xvfb_.ok()) {
    process_ = std::make_unique<ChildProcess>(argv, tmp.path(), xvfb_.display(),
                                              tmp.file("out.txt"), tmp.file("err.txt"));
  }
}

std::string ViewerRun::err() const { return read_file(tmp_.file("err.txt")); }

json ViewerRun::next(const std::function<bool(const json&)>& match) {
  int i = wait_for_event(log(), next_, match, [this] { return process_->running(); });
  if (i < 0) return json();
  next_ = static_cast<size_t>(i) + 1;
  return read_events(log())[static_cast<size_t>(i)];
}

json ViewerRun::next_event(const std::string& name) {
  return next([&](const json& e) { return e["event"] == name; });
}

Result<Image> ViewerRun::next_screenshot(int generation, json* event) {
  json e = next([&](const json& j) {
    return j["event"] == "screenshot" && (generation < 0 || j["generation"] == generation);
  });
  if (e.is_null()) {
    return make_error(ErrorKind::kInput, "no screenshot of generation " +
                                             std::to_string(generation) + "; stderr:\n" + err());
  }
  if (event) *event = e;
  return read_image(e["path"].get<std::string>(), ReadAs::kRGBA8);
}

int ViewerRun::xdo(const std::string& commands) {
  return run_with_display(xvfb_.display(),
                          "xdotool search --sync --name '^" + title_ + "' " + commands);
}

}  // namespace toyrun::testing
