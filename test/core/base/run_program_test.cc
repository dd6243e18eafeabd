#include "core/base/run_program.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(FindProgram, FindsShellToolsOnThePathAndNotMadeUpNames) {
  EXPECT_THAT(FindProgram("sh"), testing::EndsWith("/sh"));
  EXPECT_EQ(FindProgram("/bin/sh"), "/bin/sh");
  EXPECT_EQ(FindProgram("deformplan-no-such-program"), "");
  EXPECT_EQ(FindProgram("/nonexistent/sh"), "");
  EXPECT_EQ(FindProgram(""), "");
}

TEST(RunProgram, OkOnExitZeroAndNamesTheExitCodeAndOutputOtherwise) {
  EXPECT_TRUE(RunProgram({"sh", "-c", "echo fine"}).ok());
  const Status failed = RunProgram({"sh", "-c", "echo first; echo 'last words' >&2; exit 3"});
  ASSERT_FALSE(failed.ok());
  EXPECT_THAT(failed.message(), testing::HasSubstr("exited with status 3"));
  EXPECT_THAT(failed.message(), testing::HasSubstr("last words"));
  const Status killed = RunProgram({"sh", "-c", "kill -9 $$"});
  ASSERT_FALSE(killed.ok());
  EXPECT_THAT(killed.message(), testing::HasSubstr("signal 9"));
  EXPECT_THAT(RunProgram({"deformplan-no-such-program"}).message(),
              testing::HasSubstr("deformplan-no-such-program: program not found"));
}

TEST(RunProgram, GivesTheChildNoStandardInput) {
  // `cat` reading /dev/null ends at once instead of waiting for a terminal.
  EXPECT_TRUE(RunProgram({"sh", "-c", "cat"}).ok());
}

}  // namespace
}  // namespace deformplan
