#include "trajbench/harness/spec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"
#include "trajbench/core/json.h"

namespace trajbench {
namespace {

using ::trajbench::test_support::ErrorOf;

const char* kSpec = R"({
  "name": "small",
  "seed": 7,
  "trials": 3,
  "budget": 500,
  "threads": 2,
  "problems": ["sphere", {"name": "rastrigin", "label": "r3", "options": {"dimension": 3},
                          "budget": 800}],
  "algorithms": [{"name": "random", "label": "rs", "options": {"batch": 10},
                  "per_problem": {"r3": {"options": {"batch": 20}}}}]
})";

TEST(Spec, ReadsEveryFieldAndResolvesDefaults) {
  ExperimentSpec spec = SpecFromJson(nlohmann::json::parse(kSpec), "small.json");
  EXPECT_EQ(spec.name, "small");
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_EQ(spec.trials, 3);
  EXPECT_EQ(spec.threads, 2);
  ASSERT_EQ(spec.problems.size(), 2u);
  spec.Resolve(Registries::Builtin());
  EXPECT_EQ(spec.problems[0].label, "sphere");
  EXPECT_EQ(spec.problems[0].options, (nlohmann::json{{"dimension", 6}}));
  EXPECT_EQ(spec.BudgetFor(spec.problems[0]), 500);
  EXPECT_EQ(spec.BudgetFor(spec.problems[1]), 800);
  EXPECT_EQ(spec.algorithms[0].OptionsFor("sphere")["batch"], 10);
  EXPECT_EQ(spec.algorithms[0].OptionsFor("r3")["batch"], 20);
}

TEST(Spec, RoundTripsThroughJsonWithTheSameHash) {
  ExperimentSpec spec = SpecFromJson(nlohmann::json::parse(kSpec), "small.json");
  spec.Resolve(Registries::Builtin());
  ExperimentSpec again = SpecFromJson(ToJson(spec), "again");
  again.Resolve(Registries::Builtin());
  EXPECT_EQ(ToJson(spec), ToJson(again));
  EXPECT_EQ(SpecHash(spec), SpecHash(again));
}

TEST(Spec, HashIgnoresThreadsButNotSeedsOrOptions) {
  ExperimentSpec spec = SpecFromJson(nlohmann::json::parse(kSpec), "small.json");
  spec.Resolve(Registries::Builtin());
  const std::string hash = SpecHash(spec);
  EXPECT_EQ(hash.size(), 16u);
  ExperimentSpec other = spec;
  other.threads = 1;
  EXPECT_EQ(SpecHash(other), hash);
  other.seed = 8;
  EXPECT_NE(SpecHash(other), hash);
  other = spec;
  other.algorithms[0].options["batch"] = 11;
  EXPECT_NE(SpecHash(other), hash);
  // Options written out or left to their defaults resolve to the same spec.
  ExperimentSpec implicit = SpecFromJson(nlohmann::json::parse(kSpec), "small.json");
  implicit.problems[1].options = nlohmann::json::object();
  implicit.problems[1].options["dimension"] = 3;
  implicit.Resolve(Registries::Builtin());
  EXPECT_EQ(SpecHash(implicit), hash);
}

TEST(Spec, ErrorsNameTheFileAndTheField) {
  auto parse = [](const std::string& text) {
    return SpecFromJson(nlohmann::json::parse(text), "bad.json");
  };
  EXPECT_EQ(ErrorOf([&] { parse(R"({"trials": 0, "problems": [], "algorithms": []})"); }),
            "bad.json.trials: 0 must be an integer >= 1");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"trails": 3, "problems": [], "algorithms": []})"); }),
            "bad.json.trails: unknown field; valid fields: algorithms, budget, budget_from, name, "
            "problems, seed, threads, trials");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"problems": [{"label": "x"}], "algorithms": []})"); }),
            "bad.json: problems[0].name: is required");
  EXPECT_EQ(ErrorOf([&] {
              parse(R"({"problems": [], "algorithms": [{"name": "random",
             "staged": {"stages": 0}}]})");
            }),
            "bad.json: algorithms[0].staged: staged.stages = 0: must be in [1, 100]");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"problems": {}, "algorithms": []})"); }),
            "bad.json.problems: must be a list");
}

TEST(Spec, RefusesNumbersThatDoNotFitQuotingThem) {
  auto parse = [](const std::string& text) {
    return SpecFromJson(ParseJson(text, "bad.json"), "bad.json");
  };
  const std::string lists = R"(, "problems": ["sphere"], "algorithms": ["random"]})";
  // 4294967297 trials ran 1 trial; 4294967297 threads gave 1.
  EXPECT_EQ(ErrorOf([&] { parse(R"({"trials": 4294967297)" + lists); }),
            "bad.json.trials: 4294967297 must be an integer >= 1");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"threads": 4294967297)" + lists); }),
            "bad.json.threads: 4294967297 must be an integer in [1, 1024]");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"threads": 100000)" + lists); }),
            "bad.json.threads: 100000 must be an integer in [1, 1024]");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"seed": -1)" + lists); }),
            "bad.json.seed: -1 must be an integer >= 0");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"budget": 2.5)" + lists); }),
            "bad.json.budget: 2.5 must be an integer >= 1");
  EXPECT_EQ(ErrorOf([&] { parse(R"({"budget": 9223372036854775808)" + lists); }),
            "bad.json.budget: 9223372036854775808 must be an integer >= 1");
  EXPECT_EQ(parse(R"({"seed": 18446744073709551615)" + lists).seed, UINT64_MAX);
  EXPECT_EQ(parse(R"({"trials": 1e1)" + lists).trials, 10);
  ExperimentSpec spec = parse(R"({"threads": 2)" + lists);
  spec.threads = kMaxThreads + 1;
  EXPECT_EQ(ErrorOf([&] { spec.Resolve(Registries::Builtin()); }),
            "threads = 1025: must be in [1, 1024]");
}

TEST(Spec, LoadSpecRefusesDeepNestingAndHugeNumbersAsInputErrors) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("trajbench_spec_test_" + std::to_string(::getpid()) + ".json");
  const auto load = [&](const std::string& text) {
    std::ofstream(path) << text;
    return ErrorOf([&] { LoadSpec(path); });
  };
  const std::string deep = std::string(60000, '[') + "1" + std::string(60000, ']');
  EXPECT_EQ(load(R"({"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"alpha": )" +
                 deep + "}}]}"),
            path.string() + ": nested deeper than 64 levels");
  // 1e400 was an exit-1 "internal error" with nlohmann's own text.
  EXPECT_EQ(
      load(
          R"({"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"alpha": 1e400}}]})")
          .rfind(path.string() + ": not valid JSON: number overflow", 0),
      0u);
  std::filesystem::remove(path);
}

TEST(Spec, ResolveRefusesUnknownNamesDuplicatesAndBadOptions) {
  auto resolve = [](const std::string& text) {
    ExperimentSpec spec = SpecFromJson(nlohmann::json::parse(text), "s.json");
    spec.Resolve(Registries::Builtin());
  };
  EXPECT_NE(ErrorOf([&] {
              resolve(R"({"problems": ["sphere"], "algorithms": ["sa"]})");
            }).find("algorithms[0] (sa): unknown algorithm 'sa'; valid algorithms: random"),
            std::string::npos);
  EXPECT_EQ(
      ErrorOf([&] { resolve(R"({"problems": ["sphere", "sphere"], "algorithms": ["random"]})"); }),
      "problems[1]: label 'sphere' is used twice; give each a distinct label");
  EXPECT_EQ(ErrorOf([&] {
              resolve(R"({"problems": [{"name": "sphere", "options": {"dimension": 0}}],
                          "algorithms": ["random"]})");
            }),
            "problems[0] (sphere): sphere.dimension = 0: must be in [1, 10000]");
  EXPECT_EQ(ErrorOf([&] {
              resolve(R"({"problems": ["sphere"], "algorithms": [{"name": "random",
                          "per_problem": {"moon": {"options": {}}}}]})");
            }),
            "algorithms[0].per_problem: no problem is labelled 'moon'");
}

TEST(Spec, ResolveRefusesLabelsThatBreakCsvOrMarkdown) {
  auto resolve = [](const std::string& text) {
    ExperimentSpec spec = SpecFromJson(nlohmann::json::parse(text), "s.json");
    spec.Resolve(Registries::Builtin());
  };
  EXPECT_EQ(
      ErrorOf([&] {
        resolve(R"({"problems": [{"name": "sphere", "label": "a,b"}], "algorithms": ["random"]})");
      }),
      "problems[0]: label \"a,b\": must not hold ',', '|' or a control character such as a "
      "newline");
  EXPECT_NE(
      ErrorOf([&] {
        resolve(R"({"problems": ["sphere"], "algorithms": [{"name": "random", "label": "x|y"}]})");
      }).find("algorithms[0]: label \"x|y\""),
      std::string::npos);
  EXPECT_NE(
      ErrorOf([&] {
        resolve(R"({"problems": ["sphere"], "algorithms": [{"name": "random", "label": "x\ny"}]})");
      }).find("algorithms[0]: label \"x\\ny\""),
      std::string::npos);
  EXPECT_EQ(
      ErrorOf([&] {
        resolve(
            R"({"problems": [{"name": "sphere", "label": "maze-7 x.y"}], "algorithms": ["random"]
})");
      }),
      "");
}

TEST(Spec, ANumberBeyondDoubleIsBadInput) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("trajbench_spec_1e400_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path)
      << R"({"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"alpha": 1e400}}]})";
  EXPECT_NE(ErrorOf([&] { LoadSpec(path); }).find("not valid JSON"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Spec, ParsesCommandLineEntries) {
  const ProblemSpec problem = ParseProblemArgument("rastrigin:dimension=3");
  EXPECT_EQ(problem.name, "rastrigin");
  EXPECT_EQ(problem.options["dimension"], "3");
  EXPECT_EQ(ParseAlgorithmArgument("random").name, "random");
  EXPECT_THROW(ParseAlgorithmArgument(":batch=3"), InputError);
}

TEST(Spec, AnAlgorithmArgumentMayBeLabelled) {
  // The label is what precedes a '=' that comes before every ':'; an option's '=' follows the
  // name's ':', so the two never meet.
  const AlgorithmSpec labelled = ParseAlgorithmArgument("mine=external:command=./client -k=2");
  EXPECT_EQ(labelled.label, "mine");
  EXPECT_EQ(labelled.name, "external");
  EXPECT_EQ(labelled.options["command"], "./client -k=2");
  const AlgorithmSpec plain = ParseAlgorithmArgument("external:command=./client");
  EXPECT_EQ(plain.label, "");
  EXPECT_EQ(plain.options["command"], "./client");
  const AlgorithmSpec bare = ParseAlgorithmArgument("big=pso");
  EXPECT_EQ(bare.label, "big");
  EXPECT_EQ(bare.name, "pso");
  EXPECT_TRUE(bare.options.empty());
  EXPECT_THROW(ParseAlgorithmArgument("=pso"), InputError);
  EXPECT_THROW(ParseAlgorithmArgument("mine="), InputError);
}

TEST(Spec, ARestartEntryIsResolvedAndCheckedAgainstThePopulation) {
  ExperimentSpec spec =
      SpecFromJson(nlohmann::json::parse(R"({"problems": ["sphere"], "algorithms": [
        {"name": "pagmo-cmaes", "label": "ipop", "restart": {"population_factor": 2}},
        {"name": "crs2", "restart": {}}]})"),
                   "s.json");
  spec.Resolve(Registries::Builtin());
  EXPECT_EQ(spec.algorithms[0].restart, (nlohmann::json{{"population_factor", 2.0}}));
  EXPECT_EQ(spec.algorithms[1].restart, (nlohmann::json{{"population_factor", 1.0}}));
  EXPECT_EQ(ToJson(spec)["algorithms"][0]["restart"]["population_factor"], 2.0);
  EXPECT_FALSE(ToJson(spec)["algorithms"][0].contains("staged"));

  ExperimentSpec bad =
      SpecFromJson(nlohmann::json::parse(R"({"problems": ["sphere"], "algorithms": [
        {"name": "random", "restart": {"population_factor": 2}}]})"),
                   "s.json");
  EXPECT_NE(ErrorOf([&] { bad.Resolve(Registries::Builtin()); })
                .find("restart.population_factor = 2.0: 'random' has no integer option "
                      "`population` to grow"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              SpecFromJson(nlohmann::json::parse(R"({"problems": ["sphere"], "algorithms": [
                {"name": "crs2", "restart": {"population_factor": 0}}]})"),
                           "s.json");
            }).find("s.json: algorithms[0].restart: restart.population_factor = 0"),
            std::string::npos);
}

}  // namespace
}  // namespace trajbench
