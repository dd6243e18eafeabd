#include "core/base/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// A fresh folder per test (ctest runs cases in parallel processes), removed afterwards.
class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(root_ / "trajectory.csv") << "old";
  }

  // The folder's entries apart from the old trajectory.csv: no temporaries, nothing new.
  int OtherEntries() const {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(root_))
      if (entry.path().filename() != "trajectory.csv" && entry.path().filename() != "summary.json")
        ++count;
    return count;
  }

  testing_util::ScratchDir scratch_{"atomic_file"};
  const fs::path root_ = scratch_.path();
};

TEST_F(AtomicFileTest, WritesAWholeSet) {
  ASSERT_TRUE(WriteFilesAtomically({{(root_ / "trajectory.csv").string(), "new"},
                                    {(root_ / "log.csv").string(), "log"}})
                  .ok());
  EXPECT_EQ(Read(root_ / "trajectory.csv"), "new");
  EXPECT_EQ(Read(root_ / "log.csv"), "log");
}

// A folder named like the set's last file used to fail after the first was replaced.
TEST_F(AtomicFileTest, AFolderInTheWayWritesNoneOfTheSetAndSaysItIsAFolder) {
  fs::create_directory(root_ / "summary.json");
  const Status s = WriteFilesAtomically({{(root_ / "trajectory.csv").string(), "new"},
                                         {(root_ / "log.csv").string(), "log"},
                                         {(root_ / "summary.json").string(), "{}"}});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("summary.json: is a folder, not a file"), std::string::npos)
      << s.message();
  EXPECT_EQ(Read(root_ / "trajectory.csv"), "old");
  EXPECT_EQ(OtherEntries(), 0);
  EXPECT_TRUE(fs::is_directory(root_ / "summary.json"));
}

TEST_F(AtomicFileTest, ADeviceIsRefusedNotReplaced) {
  const Status s = WriteFilesAtomically({{(root_ / "trajectory.csv").string(), "new"},
                                         {"/dev/null", "{}"}});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/dev/null: is a device or other special file"), std::string::npos)
      << s.message();
  EXPECT_EQ(Read(root_ / "trajectory.csv"), "old");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(AtomicFileTest, OneFileForTwoOutputsIsRefused) {
  const std::string path = (root_ / "trajectory.csv").string();
  const std::string same = (root_ / "." / "trajectory.csv").string();
  const Status s = WriteFilesAtomically({{path, "a"}, {same, "b"}});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("given for two outputs of one set"), std::string::npos)
      << s.message();
  EXPECT_EQ(Read(root_ / "trajectory.csv"), "old");
  EXPECT_EQ(OtherEntries(), 0);
}

}  // namespace
}  // namespace deformplan
