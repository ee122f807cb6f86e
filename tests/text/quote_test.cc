// QuoteText and BoundMessage: user text in errors and logs stays short, printable UTF-8.
#include "text/quote.h"

#include <string>

#include "gtest/gtest.h"

namespace foothold {
namespace {

bool IsPrintableUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = quote_internal::Utf8Length(s, i);
    if (n == 0 || static_cast<unsigned char>(s[i]) < 0x20) return false;
    i += n;
  }
  return true;
}

TEST(Utf8, FirstNonUtf8FindsTheFirstBadByte) {
  EXPECT_TRUE(IsUtf8(""));
  EXPECT_TRUE(IsUtf8("genou\xc3\xa9 \xf0\x9f\xa6\xb6"));
  EXPECT_EQ(FirstNonUtf8("ab\xff"), 2u);
  EXPECT_EQ(FirstNonUtf8("upper=\"2\xf0"), 8u);  // a 4-byte lead with nothing after it
  EXPECT_EQ(FirstNonUtf8("a\xc0\xaf"), 1u);      // overlong '/'
  EXPECT_EQ(FirstNonUtf8("\xed\xa0\x80"), 0u);   // a surrogate
  EXPECT_EQ(FirstNonUtf8("\xc3\xa9\xc3"), 2u);   // cut after a whole character
}

TEST(QuoteText, ShortTextIsQuotedWhole) {
  EXPECT_EQ(QuoteText("heel"), "'heel'");
  EXPECT_EQ(QuoteText(""), "''");
  EXPECT_EQ(QuoteText("genou\xc3\xa9"), "'genou\xc3\xa9'");
}

TEST(QuoteText, LongTextIsCutWithItsLength) {
  const std::string name(7 << 20, 'a');
  const std::string q = QuoteText(name);
  EXPECT_EQ(q, "'" + std::string(80, 'a') + "...' (7340032 bytes)");
  EXPECT_EQ(QuoteText(std::string(81, 'b')).size(), 1 + 80 + 4 + std::string(" (81 bytes)").size());
  EXPECT_EQ(QuoteText(std::string(80, 'b')), "'" + std::string(80, 'b') + "'");
}

TEST(QuoteText, CountsCharactersNotBytes) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "\xc3\xa9";  // 100 x e-acute, 200 bytes
  const std::string q = QuoteText(text, 10);
  EXPECT_EQ(q.substr(0, 21), "'" + text.substr(0, 20));
  EXPECT_NE(q.find("(200 bytes)"), std::string::npos);
  EXPECT_TRUE(IsPrintableUtf8(q));
}

TEST(QuoteText, EscapesWhatWouldBreakALine) {
  EXPECT_EQ(QuoteText("a\nb"), "'a\\x0ab'");
  EXPECT_EQ(QuoteText("it's"), "'it\\'s'");
  EXPECT_EQ(QuoteText("a\\b"), "'a\\\\b'");
  EXPECT_EQ(QuoteText(std::string("\xff\xfe", 2)), "'\\xff\\xfe'");
  EXPECT_EQ(QuoteText("\xc3"), "'\\xc3'");                    // a cut-off sequence
  EXPECT_EQ(QuoteText("\xed\xa0\x80"), "'\\xed\\xa0\\x80'");  // a surrogate
  EXPECT_EQ(QuoteText(std::string("a\0b", 3)), "'a\\x00b'");
}

TEST(BoundMessage, ShortMessagesPassAndLongOnesAreCutAtACharacter) {
  EXPECT_EQ(BoundMessage("map 'room' is building"), "map 'room' is building");
  std::string text;
  for (int i = 0; i < 3000; ++i) text += "\xc3\xa9";
  const std::string cut = BoundMessage(text, 101);
  EXPECT_TRUE(IsPrintableUtf8(cut));
  EXPECT_EQ(cut.substr(0, 100), text.substr(0, 100));
  EXPECT_NE(cut.find("[cut: 6000 bytes]"), std::string::npos);
  EXPECT_LE(BoundMessage(std::string(1 << 20, 'x')).size(), kMaxMessageBytes + 40);
  EXPECT_TRUE(IsPrintableUtf8(BoundMessage(std::string(5000, '\xff'), 100)));
}

}  // namespace
}  // namespace foothold
