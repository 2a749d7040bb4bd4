#include "cosim/seed_text.h"

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

TEST(SeedText, AcceptsEveryUnsigned64BitInteger) {
  EXPECT_EQ(parseSeedText("0"), uint64_t{0});
  EXPECT_EQ(parseSeedText("1"), uint64_t{1});
  EXPECT_EQ(parseSeedText("18446744073709551615"), UINT64_MAX);
}

TEST(SeedText, RefusesWhatWouldBeWrappedClampedOrTruncated) {
  for (const char* text : {"-1", "18446744073709551616", "99999999999999999999999", "1.5", "1e3",
                           "0x10", "+3", " 3", "3 ", "", "seven"})
    EXPECT_FALSE(parseSeedText(text).has_value()) << "'" << text << "'";
  EXPECT_NE(seedTextProblem("--seed", "-1").find("--seed '-1'"), std::string::npos);
}

}  // namespace
}  // namespace standoff::cosim
