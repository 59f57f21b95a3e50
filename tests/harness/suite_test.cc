#include "trajbench/harness/suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/harness/runner.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {
namespace {

// Each frozen version's instances hash. A suite's instances change only with a new version:
// when an instance changes, bump "version" in the suite file, set its new "instances_hash",
// and add a row here; never edit a row.
struct Frozen {
  const char* suite;
  int version;
  const char* instances_hash;
};
constexpr Frozen kFrozen[] = {{"trajbench-v1", 1, "36e3ca92714b6b29"}};

nlohmann::json SuiteJson() {
  return ParseJson(SuiteText("trajbench-v1"), "experiments/suites/trajbench-v1.json");
}

std::string ErrorOf(const nlohmann::json& json) {
  try {
    SuiteFromJson(json, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Suite, TheEmbeddedSuiteIsTrajbenchV1) {
  EXPECT_EQ(SuiteNames(), std::vector<std::string>{"trajbench-v1"});
  const Suite suite = LoadSuite("trajbench-v1");
  EXPECT_EQ(suite.name, "trajbench-v1");
  EXPECT_EQ(suite.version, 1);
  ASSERT_EQ(suite.instances.size(), 24u);
  int two_d = 0, awaiting = 0;
  for (const auto& instance : suite.instances) {
    EXPECT_FALSE(instance.why.empty()) << instance.label;
    two_d += instance.name == "delta2d" || instance.name == "maze2d";
    awaiting += instance.awaiting_reference;
  }
  EXPECT_EQ(two_d, 18);
  EXPECT_EQ(awaiting, 0);  // every instance has its certified reference: v1 is frozen
  EXPECT_EQ(suite.instances[0].label, "d2-paper");
  EXPECT_EQ(suite.instances[1].options,
            (nlohmann::json{{"start", {-70, 40}}, {"end", {60, -20}}, {"n", 2}}));
}

TEST(Suite, InstancesChangeOnlyWithANewVersion) {
  for (const auto& name : SuiteNames()) {
    const Suite suite = LoadSuite(name);
    bool pinned = false;
    for (const auto& frozen : kFrozen) {
      if (frozen.suite != name || frozen.version != suite.version) continue;
      pinned = true;
      EXPECT_EQ(suite.instances_hash, frozen.instances_hash)
          << name << " version " << suite.version
          << ": its instances changed; a changed instance is a new version (bump \"version\" in "
             "the suite file and add a row to kFrozen)";
    }
    EXPECT_TRUE(pinned) << name << " version " << suite.version << " has no row in kFrozen";
  }
}

TEST(Suite, RefusesAnInstanceThatDiffersFromItsHash) {
  nlohmann::json json = SuiteJson();
  json["problems"][0]["options"]["theta1"] = 5;
  const std::string error = ErrorOf(json);
  EXPECT_NE(error.find("s.json: instances_hash: is 36e3ca92714b6b29 but the instances hash to "),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("bump `version`"), std::string::npos);
  // A reason, the mark or the scales may change without a new version.
  json = SuiteJson();
  json["problems"][0]["why"] = "another reason";
  json["scales"]["quick"]["trials"] = 2;
  EXPECT_EQ(ErrorOf(json), "(no error)");
}

TEST(Suite, RefusesMalformedSuites) {
  nlohmann::json json = SuiteJson();
  json["trails"] = 3;
  EXPECT_NE(ErrorOf(json).find("s.json: trails: unknown field; valid fields: "), std::string::npos);
  json = SuiteJson();
  json["problems"][2].erase("why");
  EXPECT_EQ(ErrorOf(json), "s.json: problems[2].why: must be a non-empty string");
  json = SuiteJson();
  json["problems"][2]["family"] = "x";
  EXPECT_NE(ErrorOf(json).find("s.json: problems[2].family: unknown field"), std::string::npos);
  json = SuiteJson();
  json["version"] = 0;
  EXPECT_EQ(ErrorOf(json), "s.json: version: must be an integer >= 1");
  json = SuiteJson();
  json["scales"]["quick"]["problems"] = nlohmann::json::array();
  EXPECT_EQ(ErrorOf(json),
            "s.json: scales.quick.problems: a scale may not change the suite's instances or name");
  json = SuiteJson();
  json["scales"]["quick"]["trials"] = 0;
  EXPECT_NE(ErrorOf(json).find("s.json (scale quick).trials"), std::string::npos) << ErrorOf(json);
  EXPECT_NE(ErrorOf(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
}

TEST(Suite, ScalesGiveSpecsOfTheSameInstances) {
  const Suite suite = LoadSuite("trajbench-v1");
  const ExperimentSpec quick = suite.Spec("quick");
  const ExperimentSpec full = suite.Spec("full");
  EXPECT_EQ(quick.name, "trajbench-v1@quick");
  EXPECT_EQ(full.name, "trajbench-v1@full");
  ASSERT_EQ(quick.problems.size(), 24u);
  for (std::size_t i = 0; i < quick.problems.size(); ++i) {
    EXPECT_EQ(quick.problems[i].label, suite.instances[i].label);
    EXPECT_EQ(quick.problems[i].options, full.problems[i].options);
  }
  EXPECT_LT(quick.budget, full.budget);
  EXPECT_EQ(quick.algorithms.size(), 9u);
  EXPECT_EQ(quick.algorithms[0].label, "GA");
  EXPECT_EQ(quick.algorithms[0].options["population"], 100);
  EXPECT_EQ(full.algorithms[0].options["population"], 1000);
  try {
    suite.Spec("huge");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "experiments/suites/trajbench-v1.json: no scale 'huge'; valid scales: full, quick");
  }
  EXPECT_EQ(SuiteOfSpecName("trajbench-v1@quick"), "trajbench-v1");
  EXPECT_EQ(SuiteOfSpecName("trajbench-v1"), "");
  EXPECT_EQ(SuiteOfSpecName("paper-quick"), "");
}

std::string SelectError(ExperimentSpec spec, const std::vector<std::string>& arguments) {
  try {
    SelectAlgorithms(spec, arguments, Registries::Builtin(), nullptr);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Suite, SelectsAlgorithmsByLabelOrAddsAnyOther) {
  const Suite suite = LoadSuite("trajbench-v1");
  ExperimentSpec spec = suite.Spec("quick");
  const nlohmann::json restart = suite.added_restart.at("quick");
  EXPECT_EQ(restart, (nlohmann::json{{"population_factor", 1.0}}));
  SelectAlgorithms(spec,
                   {"PSO", "GA", "crs2", "mine=external:command=./client --x=1",
                    "theirs=external:command=./other", "small=pagmo-de:population=10"},
                   Registries::Builtin(), restart);
  ASSERT_EQ(spec.algorithms.size(), 6u);
  EXPECT_EQ(spec.algorithms[0].label, "PSO");
  EXPECT_EQ(spec.algorithms[1].name, "ga");
  EXPECT_EQ(spec.algorithms[1].options["population"], 100);  // the scale's own entry
  EXPECT_TRUE(spec.algorithms[1].restart.is_null());
  EXPECT_EQ(spec.algorithms[2].label, "crs2");  // a name alone: its own label, defaults
  EXPECT_EQ(spec.algorithms[2].restart, restart);
  EXPECT_EQ(spec.algorithms[3].label, "mine");
  EXPECT_EQ(spec.algorithms[3].name, "external");
  EXPECT_EQ(spec.algorithms[3].options["command"], "./client --x=1");
  EXPECT_EQ(spec.algorithms[4].options["command"], "./other");
  EXPECT_EQ(spec.algorithms[5].options["population"], "10");  // as typed; Resolve converts
  EXPECT_EQ(spec.algorithms[5].restart, restart);
  // The scale's trials, budget and instances are kept.
  EXPECT_EQ(spec.trials, 10);
  EXPECT_EQ(spec.budget, 20000);
  EXPECT_EQ(spec.problems.size(), 24u);

  const ExperimentSpec quick = suite.Spec("quick");
  EXPECT_EQ(
      SelectError(quick, {"compass"}),
      "-a compass: neither an algorithm of trajbench-v1@quick (its labels: GA, PSO, GWO, "
      "CRS2, ISRES, ESCH, CMA-ES, DE, SaDE) nor a registered algorithm (names: " +
          [] {
            std::string names;
            for (const auto& entry : Registries::Builtin().algorithms.entries())
              names += (names.empty() ? "" : ", ") + entry.name;
            return names;
          }() +
          ")");
  EXPECT_EQ(SelectError(quick, {"GA", "GA"}),
            "-a GA: the label 'GA' is used twice; give each a distinct label, as -a "
            "'LABEL=name:k=v,...'");
  EXPECT_EQ(SelectError(quick, {"x=external:command=a", "x=external:command=b"}),
            "-a x=external:command=b: the label 'x' is used twice; give each a distinct label, "
            "as -a 'LABEL=name:k=v,...'");
  EXPECT_EQ(SelectError(quick, {"CRS2=crs2:population=50"}),
            "-a CRS2=crs2:population=50: 'CRS2' is the label of trajbench-v1@quick's own "
            "algorithm; give yours another, e.g. -a 'mine=crs2:population=50'");
  EXPECT_EQ(SelectError(quick, {"=crs2"}),
            "-a =crs2: '=crs2': expected label=name or label=name:k=v,... (an empty label)");
}

TEST(Suite, AnAlgorithmRunAloneHasTheTrialsOfTheFullSuiteRun) {
  // Trial seeds depend on the labels only (DeriveSeed), so a suite algorithm chosen alone, or
  // beside an added one, runs the very trials of the whole suite's run.
  const Suite suite = LoadSuite("trajbench-v1");
  ExperimentSpec all = suite.Spec("quick");
  ExperimentSpec alone = suite.Spec("quick");
  SelectAlgorithms(alone, {"mine=random", "CRS2"}, Registries::Builtin(),
                   suite.added_restart.at("quick"));
  for (auto* spec : {&all, &alone}) {
    spec->trials = 1;
    spec->budget = 300;
    spec->problems.resize(2);
    spec->threads = 1;
  }
  const auto full = RunExperiment(all, Registries::Builtin());
  const auto chosen = RunExperiment(alone, Registries::Builtin());
  int compared = 0;
  for (const auto& record : chosen) {
    if (record.algorithm != "CRS2") continue;
    for (const auto& other : full) {
      if (other.algorithm != "CRS2" || other.problem != record.problem) continue;
      EXPECT_EQ(other.seed, record.seed);
      EXPECT_EQ(other.result.trace, record.result.trace);
      EXPECT_EQ(other.result.best_point, record.result.best_point);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2);
}

TEST(Suite, LoadsAFileOrRefusesAnUnknownName) {
  const auto path = std::filesystem::temp_directory_path() / "trajbench-suite-test.json";
  nlohmann::json json = SuiteJson();
  json["suite"] = "my-suite";
  std::ofstream(path) << json.dump();
  EXPECT_EQ(LoadSuite(path.string()).name, "my-suite");
  EXPECT_TRUE(IsSuiteFile(path));
  std::ofstream(path) << R"({"name": "a spec", "problems": []})";
  EXPECT_FALSE(IsSuiteFile(path));
  std::ofstream(path) << "not json";
  EXPECT_FALSE(IsSuiteFile(path));
  std::filesystem::remove(path);
  EXPECT_THROW(LoadSuite(path.string()), IoError);
  try {
    LoadSuite("trajbench-v9");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--suite = \"trajbench-v9\": no such suite; valid suites: trajbench-v1 (or a suite "
              "file's path)");
  }
}

// The suite and its references, checked in CI: every instance builds; every 2D instance has a
// committed reference (gap <= 1e-3) whose UB trajectory evaluates to the UB on it, so an
// unintended change of any generator fails here; each instance's straight line is blocked.
class SuiteInstanceTest : public ::testing::TestWithParam<int> {};

template <int Dim>
bool StraightLineFree(const Problem& problem) {
  const auto* grid = dynamic_cast<const GridTrajectoryProblem<Dim>*>(&problem);
  if (grid == nullptr) return false;
  std::array<double, Dim> start{}, end{};
  std::copy_n(grid->start().begin(), Dim, start.begin());
  std::copy_n(grid->end().begin(), Dim, end.begin());
  return grid->SegmentInside(start, end);
}

TEST_P(SuiteInstanceTest, HasItsCommittedReference) {
  const Suite suite = LoadSuite("trajbench-v1");
  const SuiteInstance& instance = suite.instances[static_cast<std::size_t>(GetParam())];
  nlohmann::json resolved;
  const auto problem =
      Registries::Builtin().problems.Create(instance.name, instance.options, &resolved);
  EXPECT_NE(dynamic_cast<const TrajectoryProblem*>(problem.get()), nullptr);
  EXPECT_FALSE(StraightLineFree<2>(*problem) || StraightLineFree<3>(*problem)) << instance.label;
  const auto reference = FindCommittedReference(instance.name, resolved);
  if (instance.awaiting_reference) {
    EXPECT_FALSE(reference.has_value())
        << instance.label << " has a committed reference now: drop its awaiting_reference mark";
    return;
  }
  ASSERT_TRUE(reference.has_value())
      << instance.label << ": no committed reference; run `trajbench reference " << instance.name
      << " --set ... -o problems/references/trajbench-v1/" << instance.label << ".json`";
  // The suite's bar: a certified gap of at most 1e-3 in 2D and 2e-2 in 3D.
  const bool three_d = instance.name == "delta3d" || instance.name == "maze3d";
  EXPECT_TRUE(reference->certified) << instance.label;
  EXPECT_LE(reference->gap, three_d ? 2e-2 : 1e-3) << instance.label;
  EXPECT_LE(reference->lb, reference->ub);
  ASSERT_EQ(static_cast<int>(reference->x.size()), problem->dimension());
  EXPECT_TRUE(problem->IsFeasible(reference->x)) << instance.label << " (regenerate the reference)";
  EXPECT_EQ(problem->Evaluate(reference->x), reference->ub)
      << instance.label << " (the generator or the cost changed: regenerate the reference)";
  ASSERT_TRUE(problem->best_known_value().has_value());
  EXPECT_EQ(*problem->best_known_value(), reference->ub);
}

INSTANTIATE_TEST_SUITE_P(TrajbenchV1, SuiteInstanceTest, ::testing::Range(0, 24),
                         [](const ::testing::TestParamInfo<int>& param) {
                           std::string label =
                               LoadSuite("trajbench-v1").instances[param.param].label;
                           for (char& c : label)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return label;
                         });

// The suite's field table (SuiteObjects) is what SuiteFromJson accepts: the embedded suite's
// fields are among it, and a refusal lists exactly the table's names with the spec's.
TEST(Suite, TheFieldTableIsWhatTheParserAccepts) {
  std::map<std::string, std::vector<std::string>> names;
  for (const SpecObject& object : SuiteObjects()) {
    for (const SpecField& field : object.fields) names[object.path].push_back(field.name);
  }
  EXPECT_EQ(names["problems[i]"],
            (std::vector<std::string>{"label", "name", "options", "why", "awaiting_reference"}));
  nlohmann::json json = SuiteJson();
  json["problems"][2]["family"] = "x";
  EXPECT_EQ(ErrorOf(json),
            "s.json: problems[2].family: unknown field; valid fields: label, "
            "name, options, why, awaiting_reference");
  std::vector<std::string> top = names["(top level)"];
  for (const std::string& field : SpecFieldNames("(top level)")) top.push_back(field);
  std::sort(top.begin(), top.end());
  std::string valid;
  for (const std::string& name : top) valid += (valid.empty() ? "" : ", ") + name;
  json = SuiteJson();
  json["trails"] = 3;
  EXPECT_EQ(ErrorOf(json), "s.json: trails: unknown field; valid fields: " + valid);
  const nlohmann::json embedded = SuiteJson();
  for (const auto& [key, value] : embedded.items()) {
    EXPECT_NE(std::find(top.begin(), top.end(), key), top.end()) << key;
  }
}

}  // namespace
}  // namespace trajbench
