#include "core/base/staged_file_set.h"

#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace deformplan {
namespace {

namespace fs = std::filesystem;

class StagedFileSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // An older run's set of three frames, and a file of another kind.
    for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "notes.txt"})
      std::ofstream(dir_ / name) << "old " << name;
  }

  std::set<std::string> Names() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.insert(entry.path().filename());
    return names;
  }
  std::string Read(const std::string& name) const {
    std::ifstream file(dir_ / name);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }

  testing_util::ScratchDir scratch_{"staged"};
  const fs::path dir_ = scratch_.path();
};

bool IsFrame(const std::string& name) { return name.rfind("frame_", 0) == 0; }

TEST_F(StagedFileSetTest, CommitReplacesTheWholeSetAndNothingElse) {
  StatusOr<StagedFileSet> set = StagedFileSet::Create(dir_.string());
  ASSERT_TRUE(set.ok()) << set.status().message();
  ASSERT_TRUE(set.value().Write("frame_0000.png", "new 0").ok());
  ASSERT_TRUE(set.value().Write("frame_0002.png", "new 2").ok());
  // Nothing visible changes before the commit.
  EXPECT_EQ(Read("frame_0000.png"), "old frame_0000.png");
  ASSERT_TRUE(set.value().Commit(IsFrame).ok());
  EXPECT_EQ(Names(), (std::set<std::string>{"frame_0000.png", "frame_0002.png", "notes.txt"}));
  EXPECT_EQ(Read("frame_0000.png"), "new 0");
  EXPECT_EQ(Read("frame_0002.png"), "new 2");
  EXPECT_EQ(Read("notes.txt"), "old notes.txt");
}

TEST_F(StagedFileSetTest, WithoutCommitTheFolderStaysAsItWas) {
  {
    StatusOr<StagedFileSet> set = StagedFileSet::Create(dir_.string());
    ASSERT_TRUE(set.ok());
    ASSERT_TRUE(set.value().Write("frame_0000.png", "new 0").ok());
    // A failure here: the set goes out of scope uncommitted.
  }
  EXPECT_EQ(Names(), (std::set<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                            "notes.txt"}));
  EXPECT_EQ(Read("frame_0000.png"), "old frame_0000.png");
}

TEST_F(StagedFileSetTest, RefusesNamesWithFoldersAndMissingFolders) {
  StatusOr<StagedFileSet> set = StagedFileSet::Create(dir_.string());
  ASSERT_TRUE(set.ok());
  EXPECT_FALSE(set.value().Write("../escape.png", "x").ok());
  EXPECT_FALSE(set.value().Write("", "x").ok());
  EXPECT_FALSE(StagedFileSet::Create((dir_ / "missing").string()).ok());
}

}  // namespace
}  // namespace deformplan
