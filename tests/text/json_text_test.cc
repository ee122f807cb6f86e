// ParseJsonText (text/json_text.h): refusals say where and why, in a bounded message.
#include "text/json_text.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;

std::string Refusal(const std::string& text) {
  absl::StatusOr<nlohmann::json> doc = ParseJsonText(text);
  EXPECT_FALSE(doc.ok());
  return doc.ok() ? "" : std::string(doc.status().message());
}

TEST(JsonText, SaysWhereAndWhy) {
  EXPECT_THAT(Refusal("{\"a\": 1,}"), HasSubstr("not valid JSON: at line 1, column 9"));
  EXPECT_THAT(Refusal("{\"a\": NaN}"), HasSubstr("NaN and Infinity are not JSON numbers"));
  EXPECT_THAT(Refusal("{\"a\": 1, \"a\": 2}"), HasSubstr("the key 'a' appears twice"));
}

// nlohmann quotes the token it stopped in ("last read: '...'") whole: a batch line holding one
// long bad string made an error as long as the line (found by fuzz_cli_inputs;
// tests/fuzz/regressions/fuzz_cli_inputs/batch-line-long-token).
TEST(JsonText, TheLastTokenReadIsQuotedBounded) {
  const std::string token = "\"" + std::string(1 << 20, 'f') + "\\q\"";
  const std::string message = Refusal("{" + token + ": 1}");
  EXPECT_LT(message.size(), 400u) << message.substr(0, 400);
  EXPECT_THAT(message, HasSubstr("invalid string: forbidden character after backslash"));
  EXPECT_THAT(message, HasSubstr("last read: '\"ffff"));
  EXPECT_THAT(message, HasSubstr("(1048579 bytes)"));
  EXPECT_THAT(Refusal("[1, tru]"), HasSubstr("last read: '1, tru]'"));  // a short one stays whole
  // A token holding the text that follows it in nlohmann's message, unterminated
  // (tests/fuzz/regressions/fuzz_cli_inputs/unterminated-token-quoting-its-suffix).
  const std::string tricky =
      Refusal("{\"" + std::string(3000, '6') + "'; expected" + std::string(3000, 'x'));
  EXPECT_LT(tricky.size(), 600u) << tricky.substr(0, 600);
  EXPECT_THAT(tricky, HasSubstr("missing closing quote"));
}

}  // namespace
}  // namespace foothold
