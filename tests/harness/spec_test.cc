#include "trajbench/harness/spec.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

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
            "bad.json.trails: unknown field; valid fields: algorithms, budget, budget_from, isolate, "
            "name, problems, seed, threads, trial_timeout, trials");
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

TEST(Spec, ResolveRefusesLabelsNoOutputCanWrite) {
  const auto resolve = [](const std::string& label) {
    ExperimentSpec spec;
    spec.problems = {{"sphere", label}};
    spec.algorithms = {{"random"}};
    spec.Resolve(Registries::Builtin());
  };
  EXPECT_EQ(ErrorOf([&] { resolve(std::string(100, 'a')); }), "");
  EXPECT_EQ(ErrorOf([&] { resolve(std::string(101, 'a')); }),
            "problems[0]: label 'aaaaaaaaaaaaaaaaaaaa...' has 101 bytes: must have at most 100");
  EXPECT_EQ(ErrorOf([&] { resolve("caf\xe9"); }), "problems[0]: label is not valid UTF-8");
  EXPECT_EQ(ErrorOf([&] { resolve("café"); }), "");
}

TEST(Spec, ANumberBeyondDoubleIsBadInput) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("trajbench_spec_1e400_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path)
      << R"({"problems": ["sphere"], "algorithms": [{"name": "ga", "options": {"alpha": 1e400}}]})";
  EXPECT_NE(ErrorOf([&] { LoadSpec(path); }).find("not valid JSON"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Spec, IsolationFieldsAreReadButNotHashed) {
  nlohmann::json json = ParseJson(kSpec, "spec");
  const std::string hash = SpecHash(SpecFromJson(json, "spec"));
  json["isolate"] = "always";
  json["trial_timeout"] = 2.5;
  const ExperimentSpec spec = SpecFromJson(json, "spec");
  EXPECT_EQ(spec.isolate, "always");
  EXPECT_EQ(spec.trial_timeout, 2.5);
  EXPECT_EQ(SpecHash(spec), hash);  // neither changes a result
  EXPECT_EQ(ToJson(spec)["isolate"], "always");
  EXPECT_FALSE(ToJson(SpecFromJson(ParseJson(kSpec, "spec"), "spec")).contains("isolate"));
  json["isolate"] = "sometimes";
  EXPECT_NE(ErrorOf([&] { SpecFromJson(json, "s.json"); })
                .find("s.json.isolate: \"sometimes\": must be one of auto, always, never"),
            std::string::npos);
  json["isolate"] = "auto";
  json["trial_timeout"] = "30";
  EXPECT_NE(ErrorOf([&] { SpecFromJson(json, "s.json"); })
                .find("s.json.trial_timeout: \"30\" must be a number of seconds"),
            std::string::npos);
}

TEST(Spec, ASpecFileIsReadNoFurtherThanItsLimit) {
  // /dev/zero never ends: the limit, not the file, ends the read.
  EXPECT_NE(ErrorOf([] { LoadSpec("/dev/zero"); }).find("/dev/zero: more than 16 MiB"),
            std::string::npos);
}

// Numbers mean what they say in every form: a JSON option is a JSON number, as "trials" is;
// k=v text is read by each option's type, with no space around the number.
TEST(Spec, AnOptionIsAJsonNumberOrExactText) {
  const auto resolve = [](const std::string& text) {
    ExperimentSpec spec = SpecFromJson(ParseJson(text, "s.json"), "s.json");
    spec.Resolve(Registries::Builtin());
    return spec;
  };
  EXPECT_EQ(ErrorOf([&] {
              resolve(R"({"problems": ["sphere"],
                          "algorithms": [{"name": "pso", "options": {"population": "50"}}]})");
            }),
            "algorithms[0] (pso): pso.population = \"50\": must be an integer (a JSON number, "
            "not a string)");
  EXPECT_EQ(ErrorOf([&] {
              resolve(R"({"problems": [{"name": "sphere", "options": {"dimension": "3"}}],
                          "algorithms": ["random"]})");
            }),
            "problems[0] (sphere): sphere.dimension = \"3\": must be an integer (a JSON number, "
            "not a string)");
  EXPECT_EQ(ErrorOf([&] {
              resolve(R"({"problems": ["sphere"], "algorithms": [{"name": "random",
                          "per_problem": {"sphere": {"options": {"batch": "2"}}}}]})");
            }),
            "algorithms[0] (random): random.batch = \"2\": must be an integer (a JSON number, "
            "not a string)");
  EXPECT_EQ(resolve(R"({"problems": ["sphere"],
                        "algorithms": [{"name": "pso", "options": {"population": 50}}]})")
                .algorithms[0]
                .options["population"],
            50);

  ExperimentSpec text;
  text.problems = {ParseProblemArgument("sphere:dimension=3")};
  text.algorithms = {ParseAlgorithmArgument("pso:population=50")};
  text.Resolve(Registries::Builtin());
  EXPECT_EQ(text.problems[0].options["dimension"], 3);
  EXPECT_EQ(text.algorithms[0].options["population"], 50);
  ExperimentSpec spaced;
  spaced.problems = {ParseProblemArgument("sphere")};
  spaced.algorithms = {ParseAlgorithmArgument("pso:alpha= 0.5")};
  EXPECT_EQ(ErrorOf([&] { spaced.Resolve(Registries::Builtin()); }),
            "algorithms[0] (pso): pso.alpha = \" 0.5\": must be a finite number");
}

TEST(Spec, ParsesCommandLineEntries) {
  const ProblemSpec problem = ParseProblemArgument("rastrigin:dimension=3");
  EXPECT_EQ(problem.name, "rastrigin");
  EXPECT_EQ(problem.options["dimension"], "3");
  EXPECT_EQ(ParseAlgorithmArgument("random").name, "random");
  EXPECT_THROW(ParseAlgorithmArgument(":batch=3"), InputError);
}

// The field table (SpecObjects) is what the parser accepts: a spec with every listed field of
// every object is read, and an unknown field's refusal lists exactly the table's names.
TEST(Spec, TheFieldTableIsWhatTheParserAccepts) {
  std::map<std::string, std::vector<std::string>> names;
  for (const SpecObject& object : SpecObjects()) {
    for (const SpecField& field : object.fields) {
      names[object.path].push_back(field.name);
      EXPECT_FALSE(field.type.empty()) << object.path << "." << field.name;
      EXPECT_FALSE(field.fallback.empty()) << object.path << "." << field.name;
      EXPECT_FALSE(field.meaning.empty()) << object.path << "." << field.name;
    }
  }
  EXPECT_EQ(names["(top level)"],
            (std::vector<std::string>{"name", "seed", "trials", "budget", "budget_from", "threads",
                                      "isolate", "trial_timeout", "problems", "algorithms"}));
  EXPECT_EQ(names["staged"], (std::vector<std::string>{"stages", "shrink"}));
  const nlohmann::json every = nlohmann::json::parse(R"({
    "name": "all", "seed": 3, "trials": 2, "budget": 100, "budget_from": "rs", "threads": 1,
    "isolate": "never", "trial_timeout": 0,
    "problems": [{"name": "sphere", "label": "s", "options": {"dimension": 2}, "budget": 50}],
    "algorithms": [{"name": "random", "label": "rs", "options": {}, "staged": {"stages": 2,
                    "shrink": 10}, "restart": {"population_factor": 1}, "per_problem": {"s": {"options": {"batch": 5},
                    "staged": {"stages": 1}}}}]})");
  const auto keys = [](const nlohmann::json& object) {
    std::vector<std::string> list;
    for (const auto& [key, value] : object.items()) list.push_back(key);
    std::sort(list.begin(), list.end());
    return list;
  };
  const auto sorted = [](std::vector<std::string> list) {
    std::sort(list.begin(), list.end());
    return list;
  };
  EXPECT_EQ(keys(every), sorted(names["(top level)"]));
  EXPECT_EQ(keys(every["problems"][0]), sorted(names["problems[i]"]));
  EXPECT_EQ(keys(every["algorithms"][0]), sorted(names["algorithms[i]"]));
  EXPECT_EQ(keys(every["algorithms"][0]["per_problem"]["s"]),
            sorted(names["algorithms[i].per_problem.<label>"]));
  EXPECT_EQ(keys(every["algorithms"][0]["staged"]), sorted(names["staged"]));
  EXPECT_EQ(keys(every["algorithms"][0]["restart"]), sorted(names["restart"]));
  ExperimentSpec spec = SpecFromJson(every, "all.json");
  spec.Resolve(Registries::Builtin());
  EXPECT_EQ(spec.algorithms[0].StagedFor("s"), (nlohmann::json{{"stages", 1}, {"shrink", 100.0}}));
  for (const char* path : {"problems[i]", "algorithms[i]"}) {
    nlohmann::json json = every;
    const char* list = std::string(path) == "problems[i]" ? "problems" : "algorithms";
    json[list][0]["bogus"] = 1;
    std::string valid;
    for (const std::string& name : sorted(names[path])) valid += (valid.empty() ? "" : ", ") + name;
    EXPECT_EQ(ErrorOf([&] { SpecFromJson(json, "all.json"); }),
              fmt::format("all.json: {}[0].bogus: unknown field; valid fields: {}", list, valid));
  }
}

// The table's defaults are ExperimentSpec's and StagedOptions' own.
TEST(Spec, TheFieldTableGivesTheDefaultsOfTheCode) {
  std::map<std::string, std::string> fallback;
  for (const SpecObject& object : SpecObjects()) {
    for (const SpecField& field : object.fields)
      fallback[object.path + "." + field.name] = field.fallback;
  }
  const ExperimentSpec defaults;
  EXPECT_EQ(fallback["(top level).trials"], std::to_string(defaults.trials));
  EXPECT_EQ(fallback["(top level).budget"], std::to_string(defaults.budget));
  EXPECT_EQ(fallback["(top level).seed"], std::to_string(defaults.seed));
  EXPECT_EQ(fallback["(top level).name"], "\"experiment\"");
  EXPECT_EQ(fallback["(top level).problems"], "required");
  EXPECT_EQ(fallback["staged.stages"], "4");
  EXPECT_EQ(fallback["staged.shrink"], "100");
  EXPECT_THROW(SpecFieldNames("nowhere"), std::logic_error);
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
