// The viewer's window-free parts: control keys, Shadertoy's keyboard texture rows, the cursor to
// target-pixel mapping and the inotify watcher (editor-style saves included).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"
#include "toyrun_viewer/controls.hpp"
#include "toyrun_viewer/file_watcher.hpp"

namespace toyrun::viewer {
namespace {

using toyrun::testing::TempDir;

TEST(Controls, CtrlCombosAndFunctionKeysAreControlsPlainKeysAreNot) {
  Modifiers ctrl{true, false, false};
  EXPECT_EQ(action_for_key('P', ctrl), Action::kTogglePause);
  EXPECT_EQ(action_for_key('R', ctrl), Action::kRestart);
  EXPECT_EQ(action_for_key(keys::kRight, ctrl), Action::kStep);
  EXPECT_EQ(action_for_key('S', ctrl), Action::kScreenshot);
  EXPECT_EQ(action_for_key('Q', ctrl), Action::kQuit);
  EXPECT_EQ(action_for_key(keys::kEqual, ctrl), Action::kScaleUp);
  EXPECT_EQ(action_for_key(keys::kMinus, ctrl), Action::kScaleDown);
  EXPECT_EQ(action_for_key(keys::kF12, {}), Action::kScreenshot);
  EXPECT_EQ(action_for_key(keys::kF1, {}), Action::kHelp);
  // What shaders read must reach them.
  EXPECT_EQ(action_for_key(keys::kSpace, {}), Action::kNone);
  EXPECT_EQ(action_for_key('P', {}), Action::kNone);
  EXPECT_EQ(action_for_key(keys::kRight, {}), Action::kNone);
  EXPECT_EQ(action_for_key(keys::kEscape, {}), Action::kNone);
  EXPECT_EQ(action_for_key('P', {true, false, true}), Action::kNone);  // Ctrl+Alt+P
}

TEST(Keyboard, RowsAreDownPressedThisFrameAndToggle) {
  KeyboardState k;
  const int a = 'A';
  EXPECT_TRUE(k.key(a, true));
  EXPECT_EQ(k.bytes()[a], 255);        // row 0: down
  EXPECT_EQ(k.bytes()[256 + a], 255);  // row 1: pressed since the last frame
  EXPECT_EQ(k.bytes()[512 + a], 255);  // row 2: toggled on
  EXPECT_FALSE(k.key(a, true));        // a second down (repeat) is not a new press
  EXPECT_TRUE(k.end_frame());
  EXPECT_EQ(k.bytes()[256 + a], 0);
  EXPECT_EQ(k.bytes()[a], 255);
  EXPECT_FALSE(k.end_frame());  // nothing left to clear
  EXPECT_TRUE(k.key(a, false));
  EXPECT_EQ(k.bytes()[a], 0);
  EXPECT_EQ(k.bytes()[512 + a], 255);  // toggle stays until the next press
  k.key(a, true);
  EXPECT_EQ(k.bytes()[512 + a], 0);
  EXPECT_TRUE(k.take_changed());
  EXPECT_FALSE(k.take_changed());
  EXPECT_FALSE(k.key(300, true));  // outside the texture
}

TEST(Cursor, TopLeftWindowCoordinatesBecomeBottomLeftTargetPixels) {
  // 64x48 window, target at scale 1: a cursor inside the top-left pixel, (0.5, 0.5) from the
  // window's top-left corner, is pixel (0, floor(48 - 0.5)) = (0, 47) counted from the bottom.
  TargetPoint p = cursor_to_target(0.5, 0.5, 64, 48, 64, 48);
  EXPECT_EQ(p.x, 0);
  EXPECT_EQ(p.y, 47);
  p = cursor_to_target(10, 20, 64, 48, 64, 48);  // y = floor(48 - 20) = 28
  EXPECT_EQ(p.x, 10);
  EXPECT_EQ(p.y, 28);
  // Scale 0.5 (target 32x24): the same cursor lands on half the pixel coordinates.
  p = cursor_to_target(10, 20, 64, 48, 32, 24);
  EXPECT_EQ(p.x, 5);
  EXPECT_EQ(p.y, 14);
  // HiDPI: a 64x48 window with a 128x96 framebuffer and target; the cursor is in window units.
  p = cursor_to_target(10, 20, 64, 48, 128, 96);
  EXPECT_EQ(p.x, 20);
  EXPECT_EQ(p.y, 56);
}

TEST(Scale, StepsAndTargetSize) {
  EXPECT_EQ(next_scale(1.0, 1), 1.5);
  EXPECT_EQ(next_scale(1.0, -1), 0.75);
  EXPECT_EQ(next_scale(kScaleSteps.back(), 1), kScaleSteps.back());
  EXPECT_EQ(next_scale(kScaleSteps.front(), -1), kScaleSteps.front());
  EXPECT_EQ(next_scale(0.6, 1), 0.75);  // an odd --scale joins the steps
  EXPECT_EQ(scaled_size(800, 450, 0.5), (std::pair<int, int>{400, 225}));
  EXPECT_EQ(scaled_size(3, 3, 0.125), (std::pair<int, int>{1, 1}));
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::trunc) << text;
}

TEST(FileWatcher, InPlaceWriteDeleteRecreateAndRenameAreSeen) {
  TempDir tmp;
  std::string shader = tmp.write("a.glsl", "1");
  std::string other = tmp.write("unrelated.txt", "x");
  auto w = FileWatcher::create();
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_TRUE((*w)->watch({shader}).empty());
  EXPECT_TRUE((*w)->poll().empty());

  write_text(other, "y");  // same folder, not watched
  EXPECT_TRUE((*w)->poll().empty());

  write_text(shader, "2");  // in place (truncate + write + close)
  EXPECT_EQ((*w)->poll(), std::vector<std::string>{shader});
  EXPECT_TRUE((*w)->poll().empty());  // drained

  std::filesystem::remove(shader);    // an editor deletes...
  EXPECT_TRUE((*w)->poll().empty());  // ...which alone is not a change to load
  write_text(shader, "3");            // ...and re-creates
  EXPECT_EQ((*w)->poll(), std::vector<std::string>{shader});

  write_text(tmp.file("a.glsl.swp"), "4");                  // another editor writes a temporary...
  std::filesystem::rename(tmp.file("a.glsl.swp"), shader);  // ...and renames it over
  EXPECT_EQ((*w)->poll(), std::vector<std::string>{shader});
}

TEST(FileWatcher, FoldersAndCubePatternsMatchTheirFiles) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.file("cube"));
  std::filesystem::create_directories(tmp.file("sky"));
  auto w = FileWatcher::create();
  ASSERT_TRUE(w);
  std::string folder = tmp.file("cube"), pattern = tmp.file("sky/face_{}.png");
  EXPECT_TRUE((*w)->watch({folder, pattern}).empty());
  write_text(tmp.file("cube/px.png"), "x");
  EXPECT_EQ((*w)->poll(), std::vector<std::string>{folder});
  write_text(tmp.file("sky/face_nx.png"), "x");
  EXPECT_EQ((*w)->poll(), std::vector<std::string>{pattern});
  write_text(tmp.file("sky/other.png"), "x");
  EXPECT_TRUE((*w)->poll().empty());
  // Replacing the set drops what is no longer watched.
  EXPECT_TRUE((*w)->watch({pattern}).empty());
  write_text(tmp.file("cube/px.png"), "y");
  EXPECT_TRUE((*w)->poll().empty());
}

TEST(FileWatcher, MissingFolderIsAWarning) {
  auto w = FileWatcher::create();
  ASSERT_TRUE(w);
  auto warnings = (*w)->watch({"/nonexistent-toyrun-dir/x.glsl"});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("/nonexistent-toyrun-dir"), std::string::npos);
}

}  // namespace
}  // namespace toyrun::viewer
