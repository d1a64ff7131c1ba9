#include "lib/feed/csv.h"

#include <gtest/gtest.h>

#include "lib/core/error.h"

namespace orc::feed {
namespace {

TEST(Csv, QuotesCommasAndLineEnds) {
  auto rows = ParseCsv(
      "\xEF\xBB\xBFNAT,NAME,TYPE\r\nNOR,\"ELVSTR\xC3\x98M 10,5\",\"a \"\"b\"\"\"\n\nFIN,,x",
      "t.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].fields, (std::vector<std::string>{"NAT", "NAME", "TYPE"}));
  EXPECT_EQ(rows[1].fields[1], "ELVSTR\xC3\x98M 10,5");
  EXPECT_EQ(rows[1].fields[2], "a \"b\"");
  EXPECT_EQ(rows[1].line, 2);
  EXPECT_EQ(rows[2].fields, (std::vector<std::string>{"FIN", "", "x"}));
  EXPECT_EQ(rows[2].line, 4);
}

TEST(Csv, QuotedLineEndCountsLines) {
  auto rows = ParseCsv("a,b\n\"two\nlines\",c\nd,e\n", "t.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].fields[0], "two\nlines");
  EXPECT_EQ(rows[2].line, 4);
}

TEST(Csv, UnterminatedQuoteNamesItsLine) {
  try {
    ParseCsv("a,b\nc,\"open\n", "t.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), "t.csv");
  }
}

TEST(Csv, TextAfterAClosingQuoteIsAnError) {
  EXPECT_THROW(ParseCsv("\"a\"b,c\n", "t.csv"), InputError);
}

}  // namespace
}  // namespace orc::feed
