#include "fds_namelist.h"

#include <gtest/gtest.h>

#include "test_files.h"

namespace ts::import {
namespace {

class NamelistTest : public ::testing::Test {
 protected:
  std::vector<NamelistRecord> Parse(std::string_view text) {
    Result<std::vector<NamelistRecord>> r = ParseNamelists(text, "case.fds");
    EXPECT_TRUE(r.ok()) << r.status().ToString();
    return r.ok() ? std::move(r).value() : std::vector<NamelistRecord>{};
  }
};

TEST_F(NamelistTest, SplitsValuesByCommasAndBlanks) {
  auto records = Parse("&mesh ijk=10 20 30, xb(1:6)=0,1, 2 3,4,5 /");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].group, "MESH");
  const NamelistParam* xb = records[0].Find("XB");
  ASSERT_NE(xb, nullptr);
  Result<std::vector<double>> v = NumbersOf(records[0], *xb, 6, "case.fds");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(*v, (std::vector<double>{0, 1, 2, 3, 4, 5}));
}

TEST_F(NamelistTest, KeepsSlashesAndDoubledQuotesInsideStrings) {
  auto records = Parse("&HEAD TITLE='a/b ''quoted''', CHID=\"x\" /\n&TAIL /");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].String("TITLE"), "a/b 'quoted'");
  EXPECT_EQ(records[0].String("CHID"), "x");
}

TEST_F(NamelistTest, RecordsStartOnlyAtTheStartOfALine) {
  auto records = Parse("text & more text /\n  &DEVC ID='a' / trailing & text\n");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].line, 2u);
}

TEST_F(NamelistTest, ExpandsRepeatCountsAndFortranExponents) {
  auto records = Parse("&OBST XB=3*0.0, 1.5D0, 2*2 /");
  Result<std::vector<double>> v = NumbersOf(records.at(0), *records[0].Find("XB"), 6, "case.fds");
  ASSERT_TRUE(v.ok()) << v.status().ToString();
  EXPECT_EQ(*v, (std::vector<double>{0, 0, 0, 1.5, 2, 2}));
}

TEST_F(NamelistTest, BadNumberNamesTheParameter) {
  auto records = Parse("&MESH\n XB=0,1,0,1,0,x /");
  Result<std::vector<double>> v = NumbersOf(records.at(0), *records[0].Find("XB"), 6, "case.fds");
  EXPECT_TRUE(testing::ErrorMentions(v.status(), {"case.fds:2:", "&MESH XB", "'x' is not a number"}));
}

TEST_F(NamelistTest, UnclosedQuoteIsAnError) {
  Result<std::vector<NamelistRecord>> r = ParseNamelists("&HEAD CHID='x /\n", "case.fds");
  EXPECT_TRUE(testing::ErrorMentions(r.status(), {"case.fds:1:", "never closed"}));
}

}  // namespace
}  // namespace ts::import
