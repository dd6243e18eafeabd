#include "core/scene/strict_json.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

using ::testing::HasSubstr;

std::string Nested(int depth, const std::string& inner) {
  std::string text;
  for (int i = 0; i < depth; ++i) text += "{\"a\": [";
  text += inner;
  for (int i = 0; i < depth; ++i) text += "]}";
  return text;
}

TEST(StrictJson, ParsesAPlainDocument) {
  StatusOr<nlohmann::ordered_json> doc =
      ParseStrictJson(R"({"a": {"b": [1, 2.5, "x{["]}, "c": true})", "doc");
  ASSERT_TRUE(doc.ok()) << doc.status().message();
  EXPECT_EQ(doc.value()["a"]["b"][1].get<double>(), 2.5);
  EXPECT_EQ(doc.value()["a"]["b"][2].get<std::string>(), "x{[");  // Brackets in strings.
}

TEST(StrictJson, RefusesDeepNestingWithoutRecursingIntoIt) {
  EXPECT_TRUE(ParseStrictJson(Nested(10, "1"), "ok").ok());
  for (const int depth : {40, 100000}) {  // 2 levels each: 80 and 200,000.
    StatusOr<nlohmann::ordered_json> doc = ParseStrictJson(Nested(depth, "1"), "deep");
    ASSERT_FALSE(doc.ok());
    EXPECT_THAT(doc.status().message(), HasSubstr("deep: arrays or objects nested deeper than 64"));
  }
}

TEST(StrictJson, NumbersBeyondDoubleAreErrorsNotExceptions) {
  StatusOr<nlohmann::ordered_json> doc = ParseStrictJson(R"({"x": 1e400})", "big");
  ASSERT_FALSE(doc.ok());
  EXPECT_THAT(doc.status().message(), HasSubstr("big: malformed JSON"));
}

TEST(StrictJson, DuplicateKeysAreRefusedWithTheirPath) {
  StatusOr<nlohmann::ordered_json> doc =
      ParseStrictJson(R"({"solver": {"threads": 1, "threads": 2}})", "dup");
  ASSERT_FALSE(doc.ok());
  EXPECT_THAT(doc.status().message(), HasSubstr("'solver.threads' appears twice"));
  // The same key in two different objects is fine.
  EXPECT_TRUE(ParseStrictJson(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 1}, {"k": 2}]})", "ok").ok());
}

TEST(StrictJson, TruncatedAndEmptyTextAreMalformed) {
  for (const std::string text : {"", "{", "{\"a\": [1, 2}", "nul"}) {
    StatusOr<nlohmann::ordered_json> doc = ParseStrictJson(text, "bad");
    ASSERT_FALSE(doc.ok()) << text;
    EXPECT_THAT(doc.status().message(), HasSubstr("bad: malformed JSON")) << text;
  }
}

}  // namespace
}  // namespace deformplan
