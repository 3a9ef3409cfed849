// One `toyrun view` under its own Xvfb, with its event log, screenshots and stderr in a temp
// folder, and the helpers the viewer tests share.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "test_support.hpp"
#include "toyrun/image.hpp"
#include "viewer_process.hpp"

namespace toyrun::testing {

struct Rgba {
  int r, g, b, a;
  bool operator==(const Rgba&) const = default;
};
std::ostream& operator<<(std::ostream& os, const Rgba& c);
Rgba pixel(const Image& img, int x, int y);  // y = 0 the top row

// A mainImage that writes one colour, e.g. solid("1.0, 0.0, 0.0").
std::string solid(const char* rgb);
// Truncates and writes in place (what most editors' "write" does).
void write_in_place(const std::string& path, const std::string& text);

class ViewerRun {
 public:
  // `toyrun view SHADER --size 64x48 --event-log ... --screenshot-on-reload --no-vsync` plus
  // `extra` (space-separated flags).
  ViewerRun(const TempDir& tmp, const std::string& shader, const std::string& extra = "");
  bool started() const { return process_ != nullptr; }
  std::string setup_error() const { return xvfb_.error(); }
  std::string log() const { return tmp_.file("events.jsonl"); }
  std::string err() const;
  ChildProcess& process() { return *process_; }

  // The next event after the last one returned that matches; null json when none comes.
  nlohmann::json next(const std::function<bool(const nlohmann::json&)>& match);
  nlohmann::json next_event(const std::string& name);
  // The next screenshot of program generation `generation` (-1: any), read back.
  Result<Image> next_screenshot(int generation, nlohmann::json* event = nullptr);
  // xdotool with the viewer's window as %1: e.g. xdo("key --window %1 ctrl+p").
  int xdo(const std::string& commands);

 private:
  const TempDir& tmp_;
  Xvfb xvfb_;
  std::unique_ptr<ChildProcess> process_;
  std::string title_;
  size_t next_ = 0;
};

#define ASSERT_STARTED(run) ASSERT_TRUE((run).started()) << (run).setup_error()

}  // namespace toyrun::testing
