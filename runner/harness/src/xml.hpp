// Private: text for XML and SVG files.
#pragma once

#include <string>

namespace toyrun {

// Escapes & < > " ' and replaces control characters other than tab and newline (not allowed
// in XML 1.0) with spaces.
std::string xml_escape(const std::string& s);

}  // namespace toyrun
