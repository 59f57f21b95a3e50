#include "trajbench/core/options.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

struct ExampleOptions {
  int groups = 2;
  double mutation = 0.7;
  bool elitist = true;
  std::string mode = "gray";
  std::vector<double> start = {1, 2};
  std::int64_t population = 1000;

  void Bind(OptionList& list) {
    list.Add("groups", &groups, "swarm groups", Rule::AtLeast(1))
        .Add("mutation", &mutation, "mutation probability", Rule::Between(0, 1))
        .Add("elitist", &elitist, "keep the best")
        .Add("mode", &mode, "encoding", Rule::OneOf({"gray", "binary"}))
        .Add("start", &start, "start point", Rule::Size(2))
        .Add("population", &population, "H", Rule::AtLeast(1))
        .AddCheck([this]() -> std::optional<std::string> {
          if (groups > population) return "groups must not exceed population";
          return std::nullopt;
        });
  }
};

using ::trajbench::test_support::ErrorOf;

TEST(OptionList, DescribesDefaults) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  const auto infos = list.Describe();
  ASSERT_EQ(infos.size(), 6u);
  EXPECT_EQ(infos[0].name, "groups");
  EXPECT_EQ(infos[0].type, "int");
  EXPECT_EQ(infos[0].value, "2");
  EXPECT_EQ(infos[0].rule, "must be >= 1");
  EXPECT_EQ(infos[1].value, "0.7");
  EXPECT_EQ(infos[1].rule, "must be in [0, 1]");
  EXPECT_EQ(infos[4].value, "[1, 2]");
}

TEST(OptionList, SetsFromJsonAndFromText) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  list.SetAll(nlohmann::json{{"groups", 4}, {"mutation", "0.25"}, {"elitist", false}});
  list.SetFromText("start", "3,4.5");
  list.SetFromText("population", "1e3");
  list.Validate();
  EXPECT_EQ(options.groups, 4);
  EXPECT_DOUBLE_EQ(options.mutation, 0.25);
  EXPECT_FALSE(options.elitist);
  EXPECT_EQ(options.start, (std::vector<double>{3, 4.5}));
  EXPECT_EQ(options.population, 1000);
  EXPECT_EQ(list.ToJson()["groups"], 4);
}

TEST(OptionList, RefusesValuesOutOfRangeNamingTheOption) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  EXPECT_EQ(ErrorOf([&] { list.Set("groups", 0); }), "pso.groups = 0: must be >= 1");
  EXPECT_EQ(ErrorOf([&] { list.Set("mutation", 1.5); }), "pso.mutation = 1.5: must be in [0, 1]");
  EXPECT_EQ(ErrorOf([&] { list.SetFromText("groups", "two"); }),
            "pso.groups = \"two\": must be an integer");
  EXPECT_EQ(ErrorOf([&] { list.Set("groups", 2.5); }), "pso.groups = 2.5: must be an integer");
  EXPECT_EQ(ErrorOf([&] { list.Set("mode", "ternary"); }),
            "pso.mode = ternary: must be one of {gray, binary}");
  EXPECT_EQ(ErrorOf([&] { list.SetFromText("start", "1,2,3"); }),
            "pso.start = [1, 2, 3]: must have 2 values");
  EXPECT_EQ(ErrorOf([&] { list.SetFromText("elitist", "maybe"); }),
            "pso.elitist = \"maybe\": must be true or false");
}

TEST(OptionList, RefusesNumbersThatDoNotFitAndNonFiniteReals) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  // Wrapped before: 4294967297 became 1, and a message said "= -2147483648" for 2147483648.
  EXPECT_EQ(ErrorOf([&] { list.Set("groups", 4294967297ull); }),
            "pso.groups = 4294967297: must be an integer in [-2147483648, 2147483647]");
  EXPECT_EQ(ErrorOf([&] { list.SetFromText("groups", "2147483648"); }),
            "pso.groups = \"2147483648\": must be an integer in [-2147483648, 2147483647]");
  EXPECT_EQ(ErrorOf([&] { list.SetFromText("population", "18446744073709551615"); }),
            "pso.population = \"18446744073709551615\": must be an integer in [-2^63, 2^63 - 1]");
  EXPECT_EQ(ErrorOf([&] { list.SetFromText("groups", "0x10"); }),
            "pso.groups = \"0x10\": must be an integer");
  EXPECT_EQ(options.groups, 2);
  // maze2d:epsilon=inf ran with every cost inf.
  for (const char* bad : {"inf", "nan", "-inf", "1e400"}) {
    EXPECT_EQ(ErrorOf([&] { list.SetFromText("mutation", bad); }),
              fmt::format("pso.mutation = \"{}\": must be a finite number", bad));
    EXPECT_EQ(ErrorOf([&] { list.SetFromText("start", fmt::format("1,{}", bad)); }),
              fmt::format("pso.start = \"1,{}\": must be a list of finite numbers", bad));
  }
  EXPECT_EQ(ErrorOf([&] { list.Set("mutation", std::numeric_limits<double>::infinity()); }),
            "pso.mutation = null: must be a finite number");
  EXPECT_EQ(options.mutation, 0.7);
}

TEST(OptionList, ShowsOnlyAnExcerptOfADeepOrLongValue) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  // A value 60,000 arrays deep overflowed the stack in dump() while building this message.
  nlohmann::json deep = 1;
  for (int i = 0; i < 1000; ++i) deep = nlohmann::json::array({std::move(deep)});
  EXPECT_EQ(ErrorOf([&] { list.Set("groups", deep); }),
            "pso.groups = [[[[...]]]]: must be an integer");
  EXPECT_EQ(ErrorOf([&] { list.SetAll(deep); }),
            "options of 'pso' must be an object of name: value, got [[[[...]]]]");
}

TEST(OptionList, RefusesUnknownNamesListingValidOnes) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  EXPECT_EQ(ErrorOf([&] { list.Set("grups", 1); }),
            "unknown option 'grups' for 'pso'; valid options: groups, mutation, elitist, mode, "
            "start, population");
}

TEST(OptionList, RunsCrossOptionChecks) {
  ExampleOptions options;
  OptionList list("pso");
  options.Bind(list);
  list.Set("groups", 5000);
  EXPECT_EQ(ErrorOf([&] { list.Validate(); }), "pso: groups must not exceed population");
}

TEST(ParseOptionText, SplitsPairsKeepingListValuesWhole) {
  const auto json = ParseOptionText("population=50, start=1,2 ,groups=3");
  EXPECT_EQ(json["population"], "50");
  EXPECT_EQ(json["start"], "1,2 ");  // a list's items are trimmed when they are read
  EXPECT_EQ(json["groups"], "3");
  EXPECT_TRUE(ParseOptionText("").empty());
  EXPECT_THROW(ParseOptionText("population"), InputError);
  EXPECT_THROW(ParseOptionText("=3"), InputError);
}

TEST(ParseOptionText, RefusesAnOptionGivenTwice) {
  try {
    ParseOptionText("population=5,population=6");
    FAIL() << "the last one was taken";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "option 'population' given twice in 'population=5,population=6'");
  }
}

}  // namespace
}  // namespace trajbench
