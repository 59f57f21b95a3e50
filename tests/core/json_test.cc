#include "trajbench/core/json.h"

#include <gtest/gtest.h>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

using ::trajbench::test_support::ErrorOf;

std::string Nested(int depth, const std::string& inner = "1") {
  return std::string(depth, '[') + inner + std::string(depth, ']');
}

TEST(ParseJson, ParsesAsNlohmannDoes) {
  const auto json = ParseJson(R"({"a": [1, 2.5, "x", null, {"b": true}]})", "t.json");
  EXPECT_EQ(json["a"][1], 2.5);
  EXPECT_EQ(json["a"][4]["b"], true);
  EXPECT_EQ(ParseJson(Nested(kMaxJsonDepth), "t.json").dump(), Nested(kMaxJsonDepth));
}

TEST(ParseJson, RefusesNestingDeeperThanTheLimitWhileParsing) {
  EXPECT_EQ(ErrorOf([] { ParseJson(Nested(kMaxJsonDepth + 1), "t.json"); }),
            "t.json: nested deeper than 64 levels");
  // The issue's crashes: 60,000 and 200,000 levels (a stack overflow later, in dump or copy).
  EXPECT_EQ(ErrorOf([] { ParseJson(R"({"alpha": )" + Nested(60000) + "}", "spec.json"); }),
            "spec.json: nested deeper than 64 levels");
  const std::string objects = [] {
    std::string text;
    for (int i = 0; i < 200000; ++i) text += "{\"o\":";
    return text + "1" + std::string(200000, '}');
  }();
  EXPECT_EQ(ErrorOf([&] { ParseJson(objects, "trials.jsonl:3"); }),
            "trials.jsonl:3: nested deeper than 64 levels");
  // Unclosed: refused at the limit, not after reading the whole input.
  EXPECT_EQ(ErrorOf([] { ParseJson(std::string(1000000, '['), "t.json"); }),
            "t.json: nested deeper than 64 levels");
}

TEST(ParseJson, NamesTheSourceOfSyntaxErrorsAndHugeNumbers) {
  EXPECT_EQ(ErrorOf([] {
              ParseJson(R"({"alpha": 1e400})", "s.json");
            }).rfind("s.json: not valid JSON: number overflow", 0),
            0u);
  EXPECT_EQ(ErrorOf([] {
              ParseJson(R"({"trials": 2,)", "s.json");
            }).rfind("s.json: not valid JSON: parse error", 0),
            0u);
}

TEST(JsonExcerpt, IsShortWhateverTheValue) {
  EXPECT_EQ(JsonExcerpt(nlohmann::json(2.5)), "2.5");
  EXPECT_EQ(JsonExcerpt(nlohmann::json::parse(R"({"a": [1, 2]})")), R"({"a": [1, 2]})");
  EXPECT_EQ(JsonExcerpt(nlohmann::json::parse(Nested(6))), "[[[[...]]]]");
  nlohmann::json long_list = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) long_list.push_back(i);
  const std::string excerpt = JsonExcerpt(long_list);
  EXPECT_EQ(excerpt.size(), 83u);
  EXPECT_EQ(excerpt.substr(0, 8), "[0, 1, 2");
  EXPECT_EQ(excerpt.substr(80), "...");
  // Built, not parsed: deeper than the parser allows, still a short walk.
  nlohmann::json deep = 1;
  for (int i = 0; i < 1000; ++i) deep = nlohmann::json::array({std::move(deep)});
  EXPECT_EQ(JsonExcerpt(deep), "[[[[...]]]]");
}

}  // namespace
}  // namespace trajbench
