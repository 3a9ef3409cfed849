#include "toyrun/input_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "toyrun/input_file.hpp"
#include "toyrun/render_spec.hpp"

namespace toyrun {
namespace {

using nlohmann::json;

float negative(float v) { return v == 0.0f ? 0.0f : -std::abs(v); }

const char* mouse_word(InputEvent::Kind k) {
  switch (k) {
    case InputEvent::Kind::kMouseDown:
      return "down";
    case InputEvent::Kind::kMouseMove:
      return "move";
    default:
      return "up";
  }
}

std::string number_text(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

}  // namespace

bool InputTimeline::has_keys() const {
  return std::any_of(events.begin(), events.end(), [](const InputEvent& e) {
    return e.kind == InputEvent::Kind::kKeyDown || e.kind == InputEvent::Kind::kKeyUp;
  });
}

InputState input_at(const InputTimeline& timeline, int frame) {
  InputState out;
  Mouse m;
  bool pressed_ever = false, held = false;
  int press_frame = -1;
  std::array<int, 256> down_frame;
  down_frame.fill(-1);
  for (const InputEvent& e : timeline.events) {
    if (e.frame > frame) break;
    switch (e.kind) {
      case InputEvent::Kind::kMouseDown:
        m = Mouse{e.x, e.y, std::abs(e.x), std::abs(e.y)};
        held = pressed_ever = true;
        press_frame = e.frame;
        break;
      case InputEvent::Kind::kMouseMove:
        if (held) {
          m.x = e.x;
          m.y = e.y;
        }
        break;
      case InputEvent::Kind::kMouseUp:
        held = false;
        break;
      case InputEvent::Kind::kKeyDown:
        if (out.keyboard[e.key] == 0) {
          out.keyboard[e.key] = 255;
          out.keyboard[512 + e.key] = out.keyboard[512 + e.key] ? 0 : 255;
          down_frame[e.key] = e.frame;
        }
        break;
      case InputEvent::Kind::kKeyUp:
        out.keyboard[e.key] = 0;
        break;
    }
  }
  if (pressed_ever) {
    out.mouse = m;
    out.mouse.z = held ? std::abs(m.z) : negative(m.z);
    out.mouse.w = press_frame == frame ? std::abs(m.w) : negative(m.w);
  }
  for (int k = 0; k < 256; ++k) out.keyboard[256 + k] = down_frame[k] == frame ? 255 : 0;
  return out;
}

Result<InputTimeline> parse_input_timeline(const std::string& text, const std::string& origin) {
  auto fail = [&](const std::string& why) {
    return make_error(ErrorKind::kInput, origin + ": " + why);
  };
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return fail("not valid JSON");
  if (!doc.is_object() || !doc.contains("events") || !doc["events"].is_array()) {
    return fail("expected {\"events\": [...]}");
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "events" && key != "comment") return fail("unknown field \"" + key + "\"");
  }
  const json& list = doc["events"];
  if (list.size() > kMaxInputEvents) {
    return fail(std::to_string(list.size()) + " events; at most " +
                std::to_string(kMaxInputEvents));
  }
  InputTimeline out;
  for (size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    const std::string at = "events[" + std::to_string(i) + "]";
    if (!e.is_object()) return fail(at + ": expected an object");
    for (const auto& [key, value] : e.items()) {
      if (key != "frame" && key != "mouse" && key != "x" && key != "y" && key != "key" &&
          key != "down") {
        return fail(at + ": unknown field \"" + key + "\"");
      }
    }
    InputEvent ev;
    if (!e.contains("frame") || !e["frame"].is_number_integer() || e["frame"].get<int64_t>() < 0 ||
        e["frame"].get<int64_t>() > kMaxFrameIndex) {
      return fail(at + ".frame: expected an integer from 0 to " + std::to_string(kMaxFrameIndex));
    }
    ev.frame = static_cast<int>(e["frame"].get<int64_t>());
    const bool mouse = e.contains("mouse"), key = e.contains("key");
    if (mouse == key) return fail(at + ": expected either \"mouse\" or \"key\"");
    if (mouse) {
      const std::string what = e["mouse"].is_string() ? e["mouse"].get<std::string>() : "";
      if (what == "down") {
        ev.kind = InputEvent::Kind::kMouseDown;
      } else if (what == "move") {
        ev.kind = InputEvent::Kind::kMouseMove;
      } else if (what == "up") {
        ev.kind = InputEvent::Kind::kMouseUp;
      } else {
        return fail(at + ".mouse: expected \"down\", \"move\" or \"up\"");
      }
      if (e.contains("down")) return fail(at + ": \"down\" belongs to key events");
      if (ev.kind == InputEvent::Kind::kMouseUp) {
        if (e.contains("x") || e.contains("y")) return fail(at + ": \"up\" takes no x, y");
      } else {
        for (const char* c : {"x", "y"}) {
          if (!e.contains(c) || !e[c].is_number() || !std::isfinite(e[c].get<double>()) ||
              std::abs(e[c].get<double>()) > kMaxSizeSide) {
            return fail(at + "." + c + ": expected a number of pixels");
          }
        }
        ev.x = e["x"].get<float>();
        ev.y = e["y"].get<float>();
      }
    } else {
      if (!e["key"].is_number_integer() || e["key"].get<int64_t>() < 0 ||
          e["key"].get<int64_t>() > 255) {
        return fail(at + ".key: expected a key code from 0 to 255");
      }
      if (!e.contains("down") || !e["down"].is_boolean()) {
        return fail(at + ".down: expected true or false");
      }
      if (e.contains("x") || e.contains("y")) return fail(at + ": a key event takes no x, y");
      ev.key = static_cast<int>(e["key"].get<int64_t>());
      ev.kind = e["down"].get<bool>() ? InputEvent::Kind::kKeyDown : InputEvent::Kind::kKeyUp;
    }
    out.events.push_back(ev);
  }
  std::stable_sort(out.events.begin(), out.events.end(),
                   [](const InputEvent& a, const InputEvent& b) { return a.frame < b.frame; });
  return out;
}

Result<InputTimeline> load_input_timeline(const std::string& path) {
  auto text = read_input_file(path, kMaxManifestBytes);
  if (!text) return make_error(ErrorKind::kInput, path + ": " + text.error().message);
  return parse_input_timeline(*text, path);
}

std::string input_timeline_json(const InputTimeline& timeline) {
  std::string s = "{\"events\": [";
  for (size_t i = 0; i < timeline.events.size(); ++i) {
    const InputEvent& e = timeline.events[i];
    s += i == 0 ? "\n  " : ",\n  ";
    s += "{\"frame\": " + std::to_string(e.frame);
    if (e.kind == InputEvent::Kind::kKeyDown || e.kind == InputEvent::Kind::kKeyUp) {
      s += ", \"key\": " + std::to_string(e.key) +
           ", \"down\": " + (e.kind == InputEvent::Kind::kKeyDown ? "true" : "false");
    } else {
      s += std::string(", \"mouse\": \"") + mouse_word(e.kind) + "\"";
      if (e.kind != InputEvent::Kind::kMouseUp) {
        s += ", \"x\": " + number_text(e.x) + ", \"y\": " + number_text(e.y);
      }
    }
    s += "}";
  }
  s += timeline.events.empty() ? "]}\n" : "\n]}\n";
  return s;
}

}  // namespace toyrun
