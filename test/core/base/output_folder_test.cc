#include "core/base/output_folder.h"

#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace deformplan {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class OutputFolderTest : public ::testing::Test {
 protected:
  testing_util::ScratchDir scratch_{"output_folder"};
  const fs::path root_ = scratch_.path();
};

TEST_F(OutputFolderTest, CreatesTheFolderWithItsParents) {
  const fs::path folder = root_ / "a" / "b" / "c";
  const Status status = CreateOutputFolder(folder.string());
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(fs::is_directory(folder));
}

TEST_F(OutputFolderTest, AcceptsAnExistingFolderAndKeepsItsFiles) {
  std::ofstream(root_ / "kept.txt") << "data";
  const Status status = CreateOutputFolder(root_.string());
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(fs::exists(root_ / "kept.txt"));
}

TEST_F(OutputFolderTest, FailsNamingThePathWhenAFileIsInTheWay) {
  const fs::path file = root_ / "file";
  std::ofstream(file) << "data";
  for (const fs::path& path : {file, file / "sub"}) {
    const Status status = CreateOutputFolder(path.string());
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_NE(status.message().find(path.string()), std::string::npos) << status.message();
    EXPECT_TRUE(fs::is_regular_file(file));
  }
}

}  // namespace
}  // namespace deformplan
