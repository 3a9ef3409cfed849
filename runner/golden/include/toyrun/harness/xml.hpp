// Text for XML, SVG and HTML files: escaping (golden reports, the review page, bench plots).
#pragma once

#include <string>

namespace toyrun {

// Escapes & < > " ' and replaces control characters other than tab and newline (not allowed
// in XML 1.0) with spaces.
std::string xml_escape(const std::string& s);
// The same for HTML: ' as &#39; (HTML 4 has no &apos;).
std::string html_escape(const std::string& s);

}  // namespace toyrun
