#include "core/base/child_process.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

namespace deformplan {
namespace {

using ::testing::HasSubstr;

ChildProcessLimits Limits(double timeout_s) {
  ChildProcessLimits limits;
  limits.timeout_s = timeout_s;
  return limits;
}

TEST(ChildProcess, ReturnsTheChildsBytesEvenBeyondOnePipeBuffer) {
  // 1 MiB is far beyond the 64 KiB pipe buffer: the parent must read while the child writes.
  std::string big(1 << 20, '\0');
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 251);
  const StatusOr<std::string> r = RunInChildProcess(
      "test", [&big]() -> StatusOr<std::string> { return big; }, Limits(30));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r.value() == big);
}

TEST(ChildProcess, ChildErrorsComeBackAsErrors) {
  const StatusOr<std::string> r = RunInChildProcess(
      "test", []() -> StatusOr<std::string> { return Status::Error("bad input"); }, Limits(30));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "bad input");
}

TEST(ChildProcess, SignalsBecomeCrashErrors) {
  for (int sig : {SIGSEGV, SIGABRT}) {
    const StatusOr<std::string> r = RunInChildProcess(
        "the worker",
        [sig]() -> StatusOr<std::string> {
          raise(sig);
          return std::string("unreachable");
        },
        Limits(30));
    ASSERT_FALSE(r.ok());
    EXPECT_THAT(r.status().message(),
                HasSubstr("the worker crashed (signal " + std::to_string(sig) + ":"));
  }
}

TEST(ChildProcess, ExceptionsAndSilentExitsAreErrors) {
  const StatusOr<std::string> thrown = RunInChildProcess(
      "test", []() -> StatusOr<std::string> { throw std::runtime_error("boom"); }, Limits(30));
  ASSERT_FALSE(thrown.ok());
  EXPECT_THAT(thrown.status().message(), HasSubstr("boom"));
  const StatusOr<std::string> silent = RunInChildProcess(
      "the worker", []() -> StatusOr<std::string> { _exit(3); }, Limits(30));
  ASSERT_FALSE(silent.ok());
  EXPECT_THAT(silent.status().message(), HasSubstr("the worker exited with status 3"));
}

TEST(ChildProcess, HangingChildIsKilledAtTheDeadline) {
  const auto start = std::chrono::steady_clock::now();
  const StatusOr<std::string> r = RunInChildProcess(
      "the worker",
      []() -> StatusOr<std::string> {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      },
      Limits(0.3));
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("the worker did not finish within 0.3 s"));
  EXPECT_LT(elapsed, 5.0);
}

TEST(ChildProcess, MemoryLimitTurnsRunawayAllocationIntoAnError) {
  ChildProcessLimits limits = Limits(30);
  limits.max_extra_memory_bytes = 256.0 * (1 << 20);
  const StatusOr<std::string> r = RunInChildProcess(
      "test",
      []() -> StatusOr<std::string> {
        std::vector<char> huge(size_t{1} << 30);  // 1 GiB > 256 MiB.
        return std::string(1, huge[0]);
      },
      limits);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("bad_alloc"));
}

TEST(ChildProcess, InvalidLimitsAreRejected) {
  std::string why;
  EXPECT_FALSE(Limits(0).IsValid(&why));
  EXPECT_THAT(why, HasSubstr("timeout_s"));
  ChildProcessLimits no_memory;
  no_memory.max_extra_memory_bytes = -1;
  EXPECT_FALSE(no_memory.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("max_extra_memory_bytes"));
}

}  // namespace
}  // namespace deformplan
