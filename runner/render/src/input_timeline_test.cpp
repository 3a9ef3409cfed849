// Input timelines without GL: iMouse and the keyboard texture frame by frame, exactly as the
// site computes them, and the file format's errors.
#include "toyrun/input_timeline.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

InputTimeline parse(const std::string& text) {
  auto t = parse_input_timeline(text, "in.json");
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().format());
  return t.ok() ? std::move(t).value() : InputTimeline{};
}

void expect_mouse(const InputTimeline& t, int frame, Mouse want) {
  const Mouse m = input_at(t, frame).mouse;
  EXPECT_EQ(m.x, want.x) << "frame " << frame;
  EXPECT_EQ(m.y, want.y) << "frame " << frame;
  EXPECT_EQ(m.z, want.z) << "frame " << frame;
  EXPECT_EQ(m.w, want.w) << "frame " << frame;
}

TEST(InputTimeline, PressDragReleaseGivesTheSitesSigns) {
  const InputTimeline t = parse(R"({"events": [
    {"frame": 2, "mouse": "down", "x": 10, "y": 20},
    {"frame": 3, "mouse": "move", "x": 15, "y": 22},
    {"frame": 4, "mouse": "move", "x": 16.5, "y": 23},
    {"frame": 5, "mouse": "up"},
    {"frame": 6, "mouse": "move", "x": 99, "y": 99}
  ]})");
  expect_mouse(t, 0, {0, 0, 0, 0});  // never clicked: zeros
  expect_mouse(t, 1, {0, 0, 0, 0});
  expect_mouse(t, 2, {10, 20, 10, 20});   // click frame: z > 0, w > 0
  expect_mouse(t, 3, {15, 22, 10, -20});  // held: z > 0, w < 0, xy follows
  expect_mouse(t, 4, {16.5, 23, 10, -20});
  expect_mouse(t, 5, {16.5, 23, -10, -20});  // released: z < 0, w < 0, xy stays
  expect_mouse(t, 6, {16.5, 23, -10, -20});  // moves while up are not seen
  expect_mouse(t, 100, {16.5, 23, -10, -20});
}

TEST(InputTimeline, ClickAndReleaseInOneFrameAndASecondClick) {
  const InputTimeline t = parse(R"({"events": [
    {"frame": 1, "mouse": "down", "x": 4, "y": 5},
    {"frame": 1, "mouse": "up"},
    {"frame": 3, "mouse": "down", "x": 7, "y": 8}
  ]})");
  expect_mouse(t, 1, {4, 5, -4, 5});  // as MouseTracker: released (z < 0), clicked (w > 0)
  expect_mouse(t, 2, {4, 5, -4, -5});
  expect_mouse(t, 3, {7, 8, 7, 8});
  expect_mouse(t, 4, {7, 8, 7, -8});
}

TEST(InputTimeline, MatchesMouseTrackerFrameByFrame) {
  const InputTimeline t = parse(R"({"events": [
    {"frame": 0, "mouse": "down", "x": 1, "y": 2},
    {"frame": 2, "mouse": "move", "x": 3, "y": 4},
    {"frame": 2, "mouse": "move", "x": 5, "y": 6},
    {"frame": 4, "mouse": "up"},
    {"frame": 6, "mouse": "down", "x": 9, "y": 9},
    {"frame": 6, "mouse": "move", "x": 10, "y": 11}
  ]})");
  MouseTracker tracker;  // the viewer's model, fed the same events
  size_t next = 0;
  for (int f = 0; f < 9; ++f) {
    for (; next < t.events.size() && t.events[next].frame == f; ++next) {
      const InputEvent& e = t.events[next];
      if (e.kind == InputEvent::Kind::kMouseDown) tracker.press(e.x, e.y);
      if (e.kind == InputEvent::Kind::kMouseMove) tracker.move(e.x, e.y);
      if (e.kind == InputEvent::Kind::kMouseUp) tracker.release();
    }
    expect_mouse(t, f, tracker.next_frame());
  }
}

TEST(InputTimeline, KeyboardRowsDownPressedToggled) {
  const InputTimeline t = parse(R"({"events": [
    {"frame": 1, "key": 65, "down": true},
    {"frame": 2, "key": 65, "down": true},
    {"frame": 3, "key": 65, "down": false},
    {"frame": 5, "key": 65, "down": true},
    {"frame": 5, "key": 32, "down": true},
    {"frame": 6, "key": 65, "down": false}
  ]})");
  auto row = [&](int frame, int r, int key) {
    return int(input_at(t, frame).keyboard[256 * r + key]);
  };
  EXPECT_EQ(row(0, 0, 65), 0);
  EXPECT_EQ(row(1, 0, 65), 255);
  EXPECT_EQ(row(1, 1, 65), 255);  // pressed this frame
  EXPECT_EQ(row(1, 2, 65), 255);  // toggled on
  EXPECT_EQ(row(2, 0, 65), 255);
  EXPECT_EQ(row(2, 1, 65), 0);  // a repeat down is no new press
  EXPECT_EQ(row(2, 2, 65), 255);
  EXPECT_EQ(row(3, 0, 65), 0);
  EXPECT_EQ(row(3, 2, 65), 255);  // toggle stays after the release
  EXPECT_EQ(row(5, 1, 65), 255);
  EXPECT_EQ(row(5, 2, 65), 0);  // second press toggles off
  EXPECT_EQ(row(5, 0, 32), 255);
  EXPECT_EQ(row(6, 0, 65), 0);
  EXPECT_EQ(row(6, 0, 32), 255);
  EXPECT_EQ(row(6, 1, 32), 0);
  EXPECT_TRUE(t.has_keys());
}

TEST(InputTimeline, EventsAreSortedByFrameStably) {
  const InputTimeline t = parse(R"({"events": [
    {"frame": 3, "mouse": "up"},
    {"frame": 1, "mouse": "down", "x": 1, "y": 1},
    {"frame": 1, "mouse": "move", "x": 2, "y": 2}
  ]})");
  ASSERT_EQ(t.events.size(), 3u);
  EXPECT_EQ(t.events[0].kind, InputEvent::Kind::kMouseDown);
  EXPECT_EQ(t.events[1].kind, InputEvent::Kind::kMouseMove);
  EXPECT_EQ(t.events[2].frame, 3);
  EXPECT_FALSE(t.has_keys());
}

TEST(InputTimeline, JsonRoundTrips) {
  const InputTimeline t = parse(R"({"events": [
    {"frame": 1, "mouse": "down", "x": 1.25, "y": 300},
    {"frame": 2, "key": 37, "down": true},
    {"frame": 4, "mouse": "up"}
  ]})");
  const InputTimeline back = parse(input_timeline_json(t));
  ASSERT_EQ(back.events.size(), 3u);
  for (int f = 0; f < 6; ++f) {
    const InputState a = input_at(t, f), b = input_at(back, f);
    EXPECT_EQ(a.mouse.x, b.mouse.x);
    EXPECT_EQ(a.mouse.w, b.mouse.w);
    EXPECT_EQ(a.keyboard, b.keyboard);
  }
  EXPECT_EQ(input_timeline_json(InputTimeline{}), "{\"events\": []}\n");
}

TEST(InputTimeline, ErrorsNameTheEventAndField) {
  const std::pair<const char*, const char*> cases[] = {
      {"[]", "in.json: expected {\"events\": [...]}"},
      {"{\"events\": [], \"x\": 1}", "in.json: unknown field \"x\""},
      {"{\"events\": [{\"mouse\": \"up\"}]}", "in.json: events[0].frame: expected an integer"},
      {"{\"events\": [{\"frame\": -1, \"mouse\": \"up\"}]}", "in.json: events[0].frame:"},
      {"{\"events\": [{\"frame\": 0}]}",
       "in.json: events[0]: expected either \"mouse\" or \"key\""},
      {"{\"events\": [{\"frame\": 0, \"mouse\": \"click\"}]}",
       "in.json: events[0].mouse: expected \"down\", \"move\" or \"up\""},
      {"{\"events\": [{\"frame\": 0, \"mouse\": \"down\", \"x\": 1}]}",
       "in.json: events[0].y: expected a number of pixels"},
      {"{\"events\": [{\"frame\": 0, \"key\": 256, \"down\": true}]}",
       "in.json: events[0].key: expected a key code from 0 to 255"},
      {"{\"events\": [{\"frame\": 0, \"key\": 65}]}", "in.json: events[0].down: expected true"},
      {"{\"events\": [{\"frame\": 0, \"mouse\": \"up\", \"z\": 1}]}",
       "in.json: events[0]: unknown field \"z\""},
      {"{\"events\": [", "in.json: not valid JSON"},
  };
  for (const auto& [text, want] : cases) {
    auto r = parse_input_timeline(text, "in.json");
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
    EXPECT_EQ(r.error().message.rfind(want, 0), 0u) << r.error().message;
  }
}

}  // namespace
}  // namespace toyrun
