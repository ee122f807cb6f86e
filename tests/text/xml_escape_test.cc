// XmlEscape: markup characters become entities, characters XML 1.0 cannot hold are dropped.
#include "text/xml_escape.h"

#include <string>

#include "gtest/gtest.h"

namespace foothold {
namespace {

TEST(XmlEscape, MarkupBecomesEntities) {
  EXPECT_EQ(XmlEscape("a<b&c\"d'e>"), "a&lt;b&amp;c&quot;d&apos;e&gt;");
  EXPECT_EQ(XmlEscape("genou\xc3\xa9"), "genou\xc3\xa9");  // UTF-8 passes through
}

TEST(XmlEscape, ControlCharactersAreDroppedButWhitespaceStays) {
  EXPECT_EQ(XmlEscape(std::string("bell\x07tab\t")), "belltab\t");
  EXPECT_EQ(XmlEscape(std::string("a\0b\nc\r", 7)), "ab\nc\r");
}

}  // namespace
}  // namespace foothold
