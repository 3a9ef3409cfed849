#include "toyrun/harness/xml.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

// The five markup characters, and control characters (a terminal escape in a shader's message)
// as spaces; tab and newline stay. XML and HTML differ only in the apostrophe's entity.
TEST(MarkupEscape, XmlAndHtml) {
  const std::string text = "a<b>&\"c'\x1b[31m\t\n";
  EXPECT_EQ(xml_escape(text), "a&lt;b&gt;&amp;&quot;c&apos; [31m\t\n");
  EXPECT_EQ(html_escape(text), "a&lt;b&gt;&amp;&quot;c&#39; [31m\t\n");
}

}  // namespace
}  // namespace toyrun
