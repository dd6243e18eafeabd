#include "core/study/duration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(Duration, ReadsSecondsMinutesAndHours) {
  EXPECT_EQ(ParseDuration("90", "--t").value(), 90);
  EXPECT_EQ(ParseDuration("2.5s", "--t").value(), 2.5);
  EXPECT_EQ(ParseDuration("20m", "--t").value(), 1200);
  EXPECT_EQ(ParseDuration("1.5h", "--t").value(), 5400);
}

TEST(Duration, RejectsWhatIsNotAPositiveDuration) {
  for (const char* text : {"", "0", "-3m", "5d", "m", "inf", "nan", "3 m"}) {
    const StatusOr<double> d = ParseDuration(text, "--time-per-run");
    ASSERT_FALSE(d.ok()) << text;
    EXPECT_THAT(d.status().message(),
                testing::HasSubstr("--time-per-run: '" + std::string(text) + "' is not a duration"));
  }
}

}  // namespace
}  // namespace deformplan
