#include "core/study/study_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

using testing::HasSubstr;

StatusOr<StudySpec> Parse(const std::string& text) { return ParseStudySpec(text, "/base", "s.json"); }

TEST(StudySpec, ExpandsListsAndRangesAsACartesianProductLastKeyFastest) {
  StatusOr<StudySpec> spec = Parse(R"({"base_scene": "scenes/a.json", "rank_by": "com_rise",
      "rank_goal": "maximize", "overrides": {"weights.eom": [1, 3], "solver.threads": "-1..1"}})");
  ASSERT_TRUE(spec.ok()) << spec.status().message();
  EXPECT_EQ(spec.value().base_scene, "/base/scenes/a.json");
  EXPECT_EQ(spec.value().rank_goal, RankGoal::kMaximize);
  const std::vector<std::vector<SceneOverride>> runs = ExpandStudy(spec.value());
  ASSERT_EQ(runs.size(), 6u);
  std::vector<std::string> seen;
  for (const auto& run : runs) {
    ASSERT_EQ(run.size(), 2u);
    seen.push_back(run[0].value + "/" + run[1].value);
  }
  EXPECT_THAT(seen, testing::ElementsAre("1/-1", "1/0", "1/1", "3/-1", "3/0", "3/1"));
  EXPECT_EQ(runs[4][1].origin, "s.json: overrides.solver.threads[1]");
  EXPECT_EQ(runs[4][1].key, "solver.threads");
}

TEST(StudySpec, RejectionsNameTheFileAndKey) {
  const auto message = [](const std::string& text) { return Parse(text).status().message(); };
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overrides": {"k": "3..1"}})"),
              HasSubstr("s.json: overrides.k: range '3..1' is empty"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overrides": {"k": "a..b"}})"),
              HasSubstr("s.json: overrides.k: 'a..b' is neither a list nor a range"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overrides": {"k": []}})"),
              HasSubstr("s.json: overrides.k: the list of values is empty"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overrides": {"k": 4}})"),
              HasSubstr("s.json: overrides.k: 4 is neither a list"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overrides": {"k": "0..99999"}})"),
              HasSubstr("more than 10000 values"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x",
                          "overrides": {"k": "0..999", "j": "0..99"}})"),
              HasSubstr("s.json: overrides: more than 10000 runs"));
  EXPECT_THAT(message(R"({"rank_by": "x", "overrides": {"k": [1]}})"),
              HasSubstr("s.json: base_scene is missing"));
  EXPECT_THAT(message(R"({"base_scene": "a", "overrides": {"k": [1]}})"),
              HasSubstr("s.json: rank_by is missing"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "rank_goal": "best", "overrides": {"k": [1]}})"),
              HasSubstr("s.json: rank_goal: \"best\" is not"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overrides": {}})"),
              HasSubstr("s.json: overrides must be a non-empty object"));
  EXPECT_THAT(message(R"({"base_scene": "a", "rank_by": "x", "overides": {"k": [1]}})"),
              HasSubstr("s.json: unknown key 'overides'"));
  EXPECT_THAT(message(R"({"base_scene": "a", "base_scene": "b"})"), HasSubstr("s.json"));
}

}  // namespace
}  // namespace deformplan
