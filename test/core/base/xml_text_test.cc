#include "core/base/xml_text.h"

#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(EscapeXml, ReplacesTheFiveMarkupCharactersOnly) {
  EXPECT_EQ(EscapeXml("a < b && c > \"d\" 'e'"), "a &lt; b &amp;&amp; c &gt; &quot;d&quot; 'e'");
  EXPECT_EQ(EscapeXml("plain |q| (N)"), "plain |q| (N)");
  EXPECT_EQ(EscapeXml(""), "");
}

}  // namespace
}  // namespace deformplan
