// Text that reaches a terminal: shader file names, driver messages, manifest case names and
// compile logs can carry control bytes (an escape sequence that retitles the window or clears
// the screen). Every front end prints such text through terminal_safe.
#pragma once

#include <string>
#include <string_view>

namespace toyrun {

// `text` with control bytes (C0 other than newline and tab, and DEL) written as \xNN, so that
// printing it cannot drive the terminal. Bytes of 0x80 and above (UTF-8) are kept.
std::string terminal_safe(std::string_view text);

}  // namespace toyrun
