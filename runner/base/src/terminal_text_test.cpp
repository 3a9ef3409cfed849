#include "toyrun/terminal_text.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

TEST(TerminalSafe, EscapesControlBytesAndKeepsNewlinesTabsAndUtf8) {
  // OSC 0 (retitle) and CSI 2J (clear), a CR that would overwrite the line, DEL and a NUL.
  const std::string in = std::string("a\x1b]0;x\x07\x1b[2Jb\rc\x7f") + '\0' + "\t\n\xc3\xa9";
  EXPECT_EQ(terminal_safe(in), "a\\x1b]0;x\\x07\\x1b[2Jb\\x0dc\\x7f\\x00\t\n\xc3\xa9");
}

TEST(TerminalSafe, PlainTextIsUnchanged) {
  EXPECT_EQ(terminal_safe("shader.glsl:3:7: error: 'b' : undeclared identifier"),
            "shader.glsl:3:7: error: 'b' : undeclared identifier");
}

}  // namespace
}  // namespace toyrun
