#include "trajbench/harness/runner.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

ExperimentSpec SmallSpec() {
  ExperimentSpec spec;
  spec.trials = 3;
  spec.budget = 500;
  spec.problems = {{"sphere"}, {"rastrigin", "rastrigin3", {{"dimension", 3}}}};
  spec.algorithms = {{"random"}};
  return spec;
}

using ::trajbench::test_support::ScratchDir;

std::vector<std::string> Lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  return lines;
}

// Wall time differs between runs; everything else must not.
std::vector<std::string> WithoutTimes(const std::filesystem::path& path) {
  std::vector<std::string> out;
  for (const auto& record : ReadTrialFile(path).records) {
    auto json = ToJson(record);
    json.erase("wall_seconds");
    out.push_back(json.dump());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RunExperiment, RunsEveryTrialWithDerivedSeeds) {
  const auto records = RunExperiment(SmallSpec(), Registries::Builtin());
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[3].problem, "rastrigin3");
  EXPECT_EQ(records[3].result.best_point.size(), 3u);
  EXPECT_EQ(records[4].seed, DeriveSeed(1, "rastrigin3", "random", 1));
  for (const auto& record : records) {
    EXPECT_EQ(record.result.evaluations, 500);
    EXPECT_TRUE(record.feasible);
  }
}

TEST(RunExperiment, ResultsDoNotDependOnTheThreadCount) {
  auto spec = SmallSpec();
  const auto one = RunExperiment(spec, Registries::Builtin());
  spec.threads = 2;
  const auto two = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].result.best_point, two[i].result.best_point);
    EXPECT_EQ(one[i].result.trace, two[i].result.trace);
  }
}

TEST(RunExperiment, AddingAnEntryLeavesOtherResultsUnchanged) {
  const auto before = RunExperiment(SmallSpec(), Registries::Builtin());
  ExperimentSpec bigger = SmallSpec();
  bigger.problems.insert(bigger.problems.begin(), ProblemSpec{"ackley"});
  const auto after = RunExperiment(bigger, Registries::Builtin());
  ASSERT_EQ(after.size(), 9u);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(before[i].result.best_value, after[i + 3].result.best_value);
  }
}

TEST(RunExperiment, RefusesBadSpecsBeforeAnyWork) {
  auto spec = SmallSpec();
  spec.algorithms = {{"simulated-annealing"}};
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
  spec = SmallSpec();
  spec.trials = 0;
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
  spec = SmallSpec();
  spec.algorithms[0].options = {{"batch", -3}};
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
}

// A spec read from a file names it in the registry's errors too; one built in code does not.
TEST(RunExperiment, ErrorsOfResolveNameTheSpecFile) {
  auto spec = SmallSpec();
  spec.algorithms = {{"simulated-annealing"}};
  const std::string bare =
      test_support::ErrorOf([&] { RunExperiment(spec, Registries::Builtin()); });
  EXPECT_EQ(bare.rfind("algorithms[0] (simulated-annealing): unknown algorithm", 0), 0u) << bare;
  spec.source = "my.json";
  const std::string named =
      test_support::ErrorOf([&] { RunExperiment(spec, Registries::Builtin()); });
  EXPECT_EQ(named, "my.json: " + bare);
}

TEST(RunExperiment, BudgetFromGivesEveryAlgorithmOneRunOfTheSource) {
  ExperimentSpec spec;
  spec.problems = {{"sphere"}};
  spec.algorithms = {{"ga", "GA", {{"population", 10}, {"generations", 5}, {"crossovers", 3}}},
                     {"random"}};
  spec.budget_from = "GA";
  const auto records = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(records.size(), 2u);
  for (const auto& record : records) EXPECT_EQ(record.result.evaluations, 10 + 2 * 3 * 5);
  // An algorithm without a count of its own cannot be the source.
  spec.budget_from = "random";
  try {
    RunExperiment(spec, Registries::Builtin());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "budget_from: 'random' runs until its budget is spent and has no evaluation count "
              "of its own");
  }
}

TEST(RunExperiment, ChecksOptionsAgainstEachProblemBeforeAnyTrial) {
  // crs2:population=1 passed the option's own rule and failed in every trial at run time.
  auto spec = SmallSpec();
  spec.algorithms = {{"random"}, {"crs2", "CRS2", {{"population", 3}}}};
  try {
    RunExperiment(spec, Registries::Builtin());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "algorithms[1] (CRS2) on problems[0] (sphere): crs2.population = 3: must be 0 "
                 "(NLopt's default) or >= dimension + 1 = 7 on sphere");
  }
  ScratchDir dir;
  EXPECT_THROW(RunExperimentToFolder(spec, Registries::Builtin(), dir.path, {.quiet = true}),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path));  // refused before the folder is made
  // Staged refinement checks the algorithm it wraps; a population that fits is accepted.
  spec.algorithms = {{"crs2", "CRS2", {{"population", 3}}}};
  spec.algorithms[0].staged = nlohmann::json::object();
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
  spec.algorithms = {{"crs2", "CRS2", {{"population", 7}}}};
  spec.trials = 1;
  EXPECT_EQ(RunExperiment(spec, Registries::Builtin()).size(), 2u);
}

TEST(RunExperiment, RefusesAPagmoPopulationLargerThanTheBudgetBeforeAnyTrial) {
  // Once refused only at each trial's start (a failed trial per seed); now before the folder.
  auto spec = SmallSpec();
  spec.budget = 30;
  spec.algorithms = {{"random"}, {"pagmo-sade", "SaDE", {{"population", 50}}}};
  const std::string expected =
      "algorithms[1] (SaDE) on problems[0] (sphere): pagmo-sade.population = 50: needs a "
      "budget of at least 50 evaluations, and the budget is 30: pagmo evaluates the whole "
      "population before its first generation; lower the population or raise the budget";
  try {
    RunExperiment(spec, Registries::Builtin());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  ScratchDir dir;
  EXPECT_THROW(RunExperimentToFolder(spec, Registries::Builtin(), dir.path, {.quiet = true}),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path));
  // A problem's own budget is the one checked: enough on rastrigin3, too little on sphere.
  spec.budget = 1000;
  spec.problems[0].budget = 49;
  try {
    RunExperiment(spec, Registries::Builtin());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("on problems[0] (sphere): pagmo-sade.population = 50: "
                                         "needs a budget of at least 50 evaluations, and the "
                                         "budget is 49"),
              std::string::npos)
        << e.what();
  }
  // budget_from: the budget it resolves to is the one checked (GA: 10 + 2 * 3 * 5 = 40).
  spec.problems[0].budget = 0;
  spec.algorithms = {{"ga", "GA", {{"population", 10}, {"generations", 5}, {"crossovers", 3}}},
                     {"pagmo-sade", "SaDE", {{"population", 50}}}};
  spec.budget_from = "GA";
  try {
    RunExperiment(spec, Registries::Builtin());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("and the budget is 40:"), std::string::npos) << e.what();
  }
  // Staged: the first stage's share, budget / stages, must hold the population.
  spec.budget_from.clear();
  spec.budget = 150;
  spec.algorithms = {{"pagmo-sade", "SaDE", {{"population", 50}}}};
  spec.algorithms[0].staged = {{"stages", 4}};
  try {
    RunExperiment(spec, Registries::Builtin());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the budget is 37: pagmo evaluates"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(staged.stages = 4: the first stage gets budget / "
                                         "stages = 37 of the 150)"),
              std::string::npos)
        << e.what();
  }
  // A population equal to the budget runs.
  spec.algorithms = {{"pagmo-sade", "SaDE", {{"population", 50}}}};
  spec.budget = 50;
  spec.trials = 1;
  for (const auto& record : RunExperiment(spec, Registries::Builtin()))
    EXPECT_EQ(record.result.evaluations, 50) << record.result.message;
}

TEST(RunExperimentToFolder, WritesManifestAndOneLinePerTrial) {
  ScratchDir dir;
  const RunOutcome outcome =
      RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path, {.quiet = true});
  EXPECT_EQ(outcome.total, 6);
  EXPECT_EQ(outcome.finished, 6);
  EXPECT_FALSE(outcome.stopped);
  const ResultFolder folder = LoadResultFolder(dir.path);
  EXPECT_EQ(folder.trials.size(), 6u);
  EXPECT_EQ(folder.problems, (std::vector<std::string>{"sphere", "rastrigin3"}));
  EXPECT_EQ(folder.best_known.at("sphere"), 0.0);
  EXPECT_EQ(folder.manifest["schema_version"], kResultSchemaVersion);
  EXPECT_EQ(folder.manifest["problem_info"]["rastrigin3"]["dimension"], 3);
  EXPECT_EQ(folder.manifest["spec"]["problems"][1]["options"]["dimension"], 3);
  const auto in_memory = RunExperiment(SmallSpec(), Registries::Builtin());
  for (const auto& record : folder.trials) {
    const auto& twin = in_memory[(record.problem == "sphere" ? 0 : 3) + record.trial];
    EXPECT_EQ(record.result.best_value, twin.result.best_value);
    EXPECT_EQ(record.result.trace, twin.result.trace);
  }
}

// The schedule runs the longest trials first (budget x dimension), so no long trial is left
// running alone at the end; on one thread trials finish in the schedule's order. The order
// changes nothing else: the results equal those of the in-memory run, in the spec's order.
TEST(RunExperimentToFolder, RunsTheLongestTrialsFirst) {
  ScratchDir dir;
  ExperimentSpec spec;
  spec.trials = 2;
  spec.budget = 300;
  spec.threads = 1;
  spec.problems = {{"sphere", "short", {{"dimension", 2}}},         // 2 x 300
                   {"rastrigin", "long", {{"dimension", 4}}, 400},  // 4 x 400
                   {"sphere", "middle", {{"dimension", 3}}}};       // 3 x 300
  spec.algorithms = {{"random"}};
  RunExperimentToFolder(spec, Registries::Builtin(), dir.path, {.quiet = true});
  std::vector<std::string> order;
  const auto records = ReadTrialFile(dir.path / "trials.jsonl").records;
  for (const auto& record : records) order.push_back(record.problem);
  EXPECT_EQ(order,
            (std::vector<std::string>{"long", "long", "middle", "middle", "short", "short"}));
  const auto in_memory = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(in_memory.size(), 6u);
  EXPECT_EQ(in_memory[0].problem, "short");
  for (const auto& record : records) {
    const int p = record.problem == "short" ? 0 : record.problem == "long" ? 1 : 2;
    EXPECT_EQ(record.result.best_value, in_memory[2 * p + record.trial].result.best_value);
  }
}

TEST(RunExperimentToFolder, RefusesAFolderWithResultsUnlessResuming) {
  ScratchDir dir;
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path, {.quiet = true});
  const auto before = Lines(dir.path / "trials.jsonl");
  EXPECT_THROW(RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path, {.quiet = true}),
               InputError);
  auto other = SmallSpec();
  other.seed = 99;
  try {
    RunExperimentToFolder(other, Registries::Builtin(), dir.path, {.resume = true, .quiet = true});
    FAIL() << "a resume with another spec must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("spec hash"), std::string::npos);
  }
  EXPECT_EQ(Lines(dir.path / "trials.jsonl"), before);  // nothing lost or added
}

TEST(RunExperimentToFolder, ResumeFinishesOnlyTheMissingTrialsAndMatchesAFullRun) {
  ScratchDir full, resumed;
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), full.path, {.quiet = true});
  // Simulate a run killed mid-write: keep two whole lines and half of a third.
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), resumed.path, {.quiet = true});
  const auto trials = resumed.path / "trials.jsonl";
  std::vector<std::string> lines;
  {
    std::ifstream in(trials);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  {
    std::ofstream out(trials, std::ios::trunc);
    out << lines[0] << '\n' << lines[1] << '\n' << lines[2].substr(0, lines[2].size() / 2);
  }
  EXPECT_EQ(ReadTrialFile(trials).records.size(), 2u);
  EXPECT_TRUE(ReadTrialFile(trials).had_partial_line);
  auto spec = SmallSpec();
  spec.threads = 2;  // another thread count is the same experiment
  const RunOutcome outcome = RunExperimentToFolder(spec, Registries::Builtin(), resumed.path,
                                                   {.resume = true, .quiet = true});
  EXPECT_EQ(outcome.already_done, 2);
  EXPECT_EQ(outcome.finished, 4);
  EXPECT_EQ(WithoutTimes(trials), WithoutTimes(full.path / "trials.jsonl"));
  EXPECT_FALSE(ReadTrialFile(trials).had_partial_line);
}

TEST(RunExperimentToFolder, StopFlagEndsTheRunAndLeavesOnlyWholeTrials) {
  ScratchDir dir;
  std::atomic<bool> stop{true};
  const RunOutcome outcome = RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path,
                                                   {.quiet = true, .stop = &stop});
  EXPECT_TRUE(outcome.stopped);
  EXPECT_EQ(outcome.finished, 0);
  stop = false;
  const RunOutcome resumed = RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path,
                                                   {.resume = true, .quiet = true, .stop = &stop});
  EXPECT_EQ(resumed.finished, 6);
}

// Isolated trials in worker processes (the trajbench program itself, `trial-worker`), two slots
// at once: the same records as in-process trials. Under `make tsan` this covers the runner's
// threads around the workers.
TEST(RunExperimentToFolder, IsolatedTrialsInWorkersGiveTheSameRecords) {
  ExperimentSpec spec = SmallSpec();
  spec.trials = 4;
  spec.threads = 2;
  ScratchDir in_process, isolated;
  RunExperimentToFolder(spec, Registries::Builtin(), in_process.path, {.quiet = true});
  RunControl control{.quiet = true};
  control.isolation.mode = Isolation::kAlways;
  control.isolation.worker_command = {TRAJBENCH_CLI, "trial-worker"};
  const RunOutcome outcome =
      RunExperimentToFolder(spec, Registries::Builtin(), isolated.path, control);
  EXPECT_EQ(outcome.isolated, 8);
  EXPECT_EQ(outcome.failed, 0);
  EXPECT_GE(outcome.worker_starts, 1);
  EXPECT_LE(outcome.worker_starts, 2);  // one per slot, kept across its trials
  EXPECT_EQ(WithoutTimes(isolated.path / "trials.jsonl"),
            WithoutTimes(in_process.path / "trials.jsonl"));
}

TEST(RunExperimentToFolder, RefusesTrialsWithoutAManifestWithOrWithoutResume) {
  ScratchDir dir;
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path, {.quiet = true});
  std::filesystem::remove(dir.path / "manifest.json");
  const auto before = Lines(dir.path / "trials.jsonl");
  for (const bool resume : {true, false}) {
    try {
      RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path,
                            {.resume = resume, .quiet = true});
      FAIL() << "a folder with trials but no manifest must be refused";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("holds trials.jsonl but no manifest.json"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(Lines(dir.path / "trials.jsonl"), before);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "manifest.json"));
}

TEST(RunExperimentToFolder, RefusesAHugeTrialCountBeforeAnyWork) {
  ScratchDir dir;
  auto spec = SmallSpec();
  spec.trials = 2147483647;
  try {
    RunExperimentToFolder(spec, Registries::Builtin(), dir.path, {.quiet = true});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "trials = 2147483647: must be <= 100000 per problem and algorithm");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path));
  spec.trials = 100000;
  spec.problems.resize(200, spec.problems[0]);
  for (std::size_t i = 0; i < spec.problems.size(); ++i) spec.problems[i].label = std::to_string(i);
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
}

TEST(RunExperimentToFolder, AFolderInUseIsRefusedAndKeepsItsTrials) {
  ScratchDir dir;
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path, {.quiet = true});
  const auto trials = dir.path / "trials.jsonl";
  std::vector<std::string> lines;
  {
    std::ifstream in(trials);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  std::ofstream(trials, std::ios::trunc) << lines[0] << '\n';
  {
    const ResultWriter other_run(dir.path);  // holds the lock as a running `run` would
    try {
      RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path,
                            {.resume = true, .quiet = true});
      FAIL() << "a folder locked by another run must be refused";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by another trajbench run (pid"),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(ReadTrialFile(trials).records.size(), 1u);
  }
  const RunOutcome outcome = RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path,
                                                   {.resume = true, .quiet = true});
  EXPECT_EQ(outcome.finished, 5);
  EXPECT_TRUE(LoadResultFolder(dir.path).complete());
}

TEST(RunExperimentToFolder, ResumeRefusesAFolderWithADuplicateTrial) {
  ScratchDir dir;
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path, {.quiet = true});
  const auto trials = dir.path / "trials.jsonl";
  std::string first;
  std::getline(std::ifstream(trials), first);
  std::ofstream(trials, std::ios::app) << first << '\n';
  const auto before = Lines(trials);
  try {
    RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path,
                          {.resume = true, .quiet = true});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice (first at line 1)"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Lines(trials), before);
}

TEST(RunExperimentToFolder, AnOutputPathThatIsAFileIsAnIoError) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path);
  std::ofstream(dir.path / "file") << "x";
  EXPECT_THROW(
      RunExperimentToFolder(SmallSpec(), Registries::Builtin(), dir.path / "file", {.quiet = true}),
      IoError);
  EXPECT_THROW(
      RunExperimentToFolder(SmallSpec(), Registries::Builtin(), "/dev/null", {.quiet = true}),
      IoError);
}

}  // namespace
}  // namespace trajbench

namespace trajbench {
namespace {

TEST(RunExperiment, StagedEntriesRunStagedAndRecordTheirStaging) {
  ExperimentSpec spec;
  spec.budget = 4000;
  spec.problems = {{"sphere"}};
  AlgorithmSpec pso{"pso", "PSO staged", {{"population", 20}, {"iterations", 24}}};
  pso.staged = {{"stages", 2}, {"shrink", 10}};
  spec.algorithms = {pso};
  const auto records = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(records.size(), 1u);
  // Two stages of one PSO run each: 2 x H (W + 1) = 1000 evaluations.
  EXPECT_EQ(records[0].result.evaluations, 1000);
  EXPECT_EQ(records[0].options["staged"]["stages"], 2);
  EXPECT_EQ(records[0].options["population"], 20);
}

}  // namespace
}  // namespace trajbench
