// A scratch folder for a test's files (test/core, test/tools, ...).
#ifndef DEFORMPLAN_TEST_TESTING_SCRATCH_DIR_H_
#define DEFORMPLAN_TEST_TESTING_SCRATCH_DIR_H_

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace deformplan {
namespace testing_util {

// A fresh, empty folder for a test's files, removed with everything in it when it goes out of
// scope (a fixture member: one per test; a static one: one per suite). Its name is `label`, the
// process id and a per-process count, under `root` (the test temp dir unless given), so
// parallel ctest processes and repeated tests never share one. No test name in it: paths stay
// short enough for the Unix socket paths (108 bytes) that the private Slurm's daemons put there.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& label,
                      const std::filesystem::path& root = ::testing::TempDir()) {
    static std::atomic<int> count{0};
    path_ = root / (label + "_" + std::to_string(getpid()) + "_" + std::to_string(count++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;  // A destructor must not throw; a leftover folder is harmless.
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_SCRATCH_DIR_H_
