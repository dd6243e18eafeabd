#include "core/study/study_manifest.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

class StudyManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "base.json") << R"({"body": {"mesh": ")" DEFORMPLAN_SOURCE_DIR
        R"(/scenes/meshes/letter_t.obj"}, "horizon": {"frames": 8, "time_step": 0.04}})";
  }

  StudySpec Spec(const std::string& overrides) {
    StatusOr<StudySpec> spec = ParseStudySpec(
        R"({"base_scene": "base.json", "rank_by": "cost.total", "overrides": )" + overrides + "}",
        dir_.string(), "study.json");
    EXPECT_TRUE(spec.ok()) << spec.status().message();
    return spec.value();
  }
  static std::string Read(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  testing_util::ScratchDir scratch_{"manifest"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(StudyManifestTest, PlansEveryVariantWithAStableIdAndReadsItBack) {
  const StudySpec spec = Spec(R"({"weights.eom": [1, 3], "horizon.frames": "8..9"})");
  StatusOr<StudyManifest> a = PlanStudy(spec, (dir_ / "a").string());
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_EQ(a.value().runs.size(), 4u);
  StatusOr<StudyManifest> b = PlanStudy(spec, (dir_ / "b").string());
  ASSERT_TRUE(b.ok());
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(a.value().runs[k].id, b.value().runs[k].id);  // The id is the resolved scene's.
    EXPECT_THAT(Read(a.value().SceneFile(a.value().runs[k])), HasSubstr("\"eom\""));
  }
  EXPECT_NE(a.value().runs[0].id, a.value().runs[1].id);
  StatusOr<StudyManifest> back = LoadStudyManifest((dir_ / "a").string());
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back.value().runs[3].id, a.value().runs[3].id);
  EXPECT_THAT(back.value().runs[3].overrides,
              testing::ElementsAre(testing::Pair("weights.eom", "3"), testing::Pair("horizon.frames", "9")));
  EXPECT_EQ(back.value().keys, a.value().keys);
  EXPECT_EQ(back.value().rank_by, "cost.total");
}

TEST_F(StudyManifestTest, RejectsBadValuesAndTwinsAndWritesNothing) {
  StatusOr<StudyManifest> bad = PlanStudy(Spec(R"({"weights.eom": [1, 0]})"), (dir_ / "c").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), HasSubstr("study.json: overrides.weights.eom[1]"));
  EXPECT_FALSE(fs::exists(dir_ / "c" / "manifest.json"));
  StatusOr<StudyManifest> twins = PlanStudy(Spec(R"({"weights.eom": [2, 2.0]})"), (dir_ / "d").string());
  ASSERT_FALSE(twins.ok());
  EXPECT_THAT(twins.status().message(), HasSubstr("runs 0 and 1 resolve to the same scene"));
}

TEST_F(StudyManifestTest, AnEditedManifestIsAnErrorNamingTheField) {
  ASSERT_TRUE(PlanStudy(Spec(R"({"weights.eom": [1]})"), (dir_ / "e").string()).ok());
  const fs::path path = dir_ / "e" / "manifest.json";
  const std::string text = std::regex_replace(Read(path), std::regex("/scene.json"), "/x.json");
  std::ofstream(path) << text;
  EXPECT_THAT(LoadStudyManifest((dir_ / "e").string()).status().message(),
              HasSubstr("manifest.json: runs[0].scene is missing or malformed"));
  EXPECT_THAT(LoadStudyManifest((dir_ / "none").string()).status().message(),
              HasSubstr("study manifest"));
}

// Every study shipped in scenes/studies/ plans: its base scene loads and the schema accepts
// every variant (the README's worked examples run from these files).
TEST_F(StudyManifestTest, EveryShippedStudyPlans) {
  const fs::path studies = fs::path(DEFORMPLAN_SOURCE_DIR) / "scenes" / "studies";
  int planned = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(studies)) {
    // The folder also holds base scenes (tiny_t.json); a study names its base scene.
    if (Read(entry.path()).find("\"base_scene\"") == std::string::npos) continue;
    StatusOr<StudySpec> spec = LoadStudySpec(entry.path().string());
    ASSERT_TRUE(spec.ok()) << entry.path() << ": " << spec.status().message();
    StatusOr<StudyManifest> manifest =
        PlanStudy(spec.value(), (dir_ / entry.path().stem()).string());
    ASSERT_TRUE(manifest.ok()) << entry.path() << ": " << manifest.status().message();
    EXPECT_FALSE(manifest.value().runs.empty()) << entry.path();
    ++planned;
  }
  EXPECT_GE(planned, 2);
}

}  // namespace
}  // namespace deformplan
