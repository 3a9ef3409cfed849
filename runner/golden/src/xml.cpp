#include "toyrun/harness/xml.hpp"

namespace toyrun {

namespace {

// & < > " and ' (as `apos`); control characters other than tab and newline become spaces.
std::string escape_markup(const std::string& s, const char* apos) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += apos;
        break;
      default:
        // Control characters other than tab/newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\t') {
          out += ' ';
        } else {
          out += ch;
        }
    }
  }
  return out;
}

}  // namespace

std::string xml_escape(const std::string& s) { return escape_markup(s, "&apos;"); }

std::string html_escape(const std::string& s) { return escape_markup(s, "&#39;"); }

}  // namespace toyrun
