#include "trajbench/core/registry.h"

#include <gtest/gtest.h>

namespace trajbench {
namespace {

struct BoxOptions {
  double width = 1.0;
  void Bind(OptionList& list) { list.Add("width", &width, "box width", Rule::Above(0)); }
};

class BoxProblem : public Problem {
 public:
  explicit BoxProblem(double width) : Problem("box", {{0}, {width}}) {}
  double Evaluate(std::span<const double> x) const override { return x[0]; }
};

ProblemRegistry MakeRegistry() {
  ProblemRegistry registry("problem");
  registry.Add(MakeEntry<Problem, BoxOptions>(
      "box", "a box", [](const BoxOptions& o) { return std::make_unique<BoxProblem>(o.width); }));
  registry.Add(MakeEntry<Problem, BoxOptions>(
      "wide", "a wide box", [](const BoxOptions& o) { return std::make_unique<BoxProblem>(10 * o.width); }));
  return registry;
}

TEST(Registry, ListsWhatWasRegisteredInOrder) {
  const auto registry = MakeRegistry();
  EXPECT_EQ(registry.Names(), (std::vector<std::string>{"box", "wide"}));
  EXPECT_EQ(registry.Get("wide").description, "a wide box");
  const auto options = registry.Get("box").describe_options();
  ASSERT_EQ(options.size(), 1u);
  EXPECT_EQ(options[0].name, "width");
  EXPECT_EQ(options[0].value, "1");
}

TEST(Registry, CreatesWithOptionsAndReportsResolvedValues) {
  const auto registry = MakeRegistry();
  nlohmann::json resolved;
  const auto problem = registry.Create("wide", {{"width", 2.5}}, &resolved);
  EXPECT_EQ(problem->bounds().upper[0], 25.0);
  EXPECT_EQ(resolved, (nlohmann::json{{"width", 2.5}}));
  EXPECT_EQ(registry.Create("box")->bounds().upper[0], 1.0);
}

TEST(Registry, UnknownNamesAndBadOptionsAreClearErrors) {
  const auto registry = MakeRegistry();
  try {
    registry.Get("circle");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown problem 'circle'; valid problems: box, wide");
  }
  try {
    registry.Create("box", {{"width", -1}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "box.width = -1: must be > 0");
  }
  EXPECT_THROW(MakeRegistry().Add(MakeRegistry().entries()[0]), std::logic_error);
}

}  // namespace
}  // namespace trajbench
