// ParseNumber, ParseInteger, ParseNumberIn and ParseTuple: the whole text, decimal, finite,
// and a refusal that names what was being read.
#include "text/numbers.h"

#include <cstdint>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace foothold {
namespace {

using ::testing::HasSubstr;

template <typename T>
std::string Refusal(const absl::StatusOr<T>& v) {
  EXPECT_FALSE(v.ok());
  return v.ok() ? "" : std::string(v.status().message());
}

TEST(ParseNumber, ReadsDecimalNumbers) {
  EXPECT_EQ(*ParseNumber("--ds", "0.25"), 0.25);
  EXPECT_EQ(*ParseNumber("--ds", "-2.5"), -2.5);
  EXPECT_EQ(*ParseNumber("--ds", "1e3"), 1000.0);
}

TEST(ParseNumber, RefusesWhatPeopleDoNotMean) {
  EXPECT_EQ(Refusal(ParseNumber("--ds", "")), "--ds is empty");
  EXPECT_EQ(Refusal(ParseNumber("--ds", "0x10")), "--ds must be a number, got '0x10'");
  EXPECT_EQ(Refusal(ParseNumber("--ds", " 1")), "--ds must be a number, got ' 1'");
  EXPECT_EQ(Refusal(ParseNumber("--ds", "1m")), "--ds must be a number, got '1m'");
  EXPECT_EQ(Refusal(ParseNumber("--ds", "nan")), "--ds must be a finite number, got 'nan'");
  EXPECT_EQ(Refusal(ParseNumber("--ds", "-inf")), "--ds must be a finite number, got '-inf'");
  EXPECT_EQ(Refusal(ParseNumber("--ds", "1e400")), "--ds must be a finite number, got '1e400'");
  EXPECT_THAT(Refusal(ParseNumber("--ds", "1e-320")), HasSubstr("too close to zero"));
}

TEST(ParseNumber, QuotesHugeTextBounded) {
  const std::string huge(1 << 20, '7');
  EXPECT_LT(Refusal(ParseNumber("--ds", huge + "x")).size(), 200u);
}

TEST(ParseInteger, ReadsWholeNumbersInRange) {
  EXPECT_EQ(*ParseInteger("--build-threads", "4", 1, 64), 4);
  EXPECT_EQ(*ParseInteger<std::uint64_t>("--seed", "18446744073709551615", 0, UINT64_MAX),
            UINT64_MAX);
  EXPECT_EQ(Refusal(ParseInteger("--build-threads", "0", 1, 64)),
            "--build-threads must be a whole number in [1, 64], got '0'");
  for (const char* bad : {"", "two", "1.5", "+3", " 3", "3 ", "65"}) {
    EXPECT_THAT(Refusal(ParseInteger("--build-threads", bad, 1, 64)), HasSubstr("[1, 64]")) << bad;
  }
  EXPECT_THAT(Refusal(ParseInteger<std::size_t>("--cache-mb", "-5", 1, 100)), HasSubstr("'-5'"));
}

TEST(ParseNumberIn, RefusesOutOfRange) {
  EXPECT_EQ(*ParseNumberIn("--grace-seconds", "2.5", 0, 3600), 2.5);
  EXPECT_EQ(Refusal(ParseNumberIn("--grace-seconds", "4000", 0, 3600)),
            "--grace-seconds must be a number in [0, 3600], got '4000'");
  EXPECT_THAT(Refusal(ParseNumberIn("--grace-seconds", "nan", 0, 3600)), HasSubstr("finite"));
}

TEST(ParseTuple, ReadsExactlyNNumbers) {
  EXPECT_EQ(*ParseTuple("--goal", "1,-2,0.5", 3), (std::vector<double>{1, -2, 0.5}));
  EXPECT_EQ(Refusal(ParseTuple("--goal", "1,2", 3)),
            "--goal must be X,Y,R (3 comma-separated numbers), got '1,2'");
  EXPECT_EQ(Refusal(ParseTuple("--start", "1,", 2)), "--start component 2 is empty");
  EXPECT_EQ(Refusal(ParseTuple("--start", "1,nan", 2)),
            "--start component 2 must be a finite number, got 'nan'");
}

}  // namespace
}  // namespace foothold
