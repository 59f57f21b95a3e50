#include "trajbench/results/result_folder.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <tuple>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trial_fixture.h"

namespace trajbench {
namespace {

// A scratch folder, made at once, removed at the end of the test.
struct ScratchDir : ::trajbench::test_support::ScratchDir {
  ScratchDir() : ::trajbench::test_support::ScratchDir(/*create=*/true) {}
};

// A manifest of one problem "p" (sphere, budget 100) and algorithms "A" (random) and "B" (pso),
// 3 trials each, seed 7.
nlohmann::json ManifestJson() {
  return {
      {"schema_version", 1},
      {"trajbench_version", "test"},
      {"git_commit", "0123abc"},
      {"host", "here"},
      {"spec_hash", "00000000000000ff"},
      {"spec",
       {{"name", "unit"},
        {"seed", 7},
        {"trials", 3},
        {"budget", 100},
        {"threads", 1},
        {"problems",
         {{{"name", "sphere"},
           {"label", "p"},
           {"options", nlohmann::json::object()},
           {"budget", 100}}}},
        {"algorithms",
         {{{"name", "random"}, {"label", "A"}, {"options", nlohmann::json::object()}},
          {{"name", "pso"}, {"label", "B"}, {"options", nlohmann::json::object()}}}}}},
      {"problem_info",
       {{"p",
         {{"name", "sphere"},
          {"dimension", 2},
          {"lower", {-5, -5}},
          {"upper", {5, 5}},
          {"best_known_value", 0.0},
          {"parameters", nlohmann::json::array()},
          {"reference",
           {{"lb", -0.5},
            {"ub", 0.25},
            {"gap", 0.75},
            {"certified", true},
            {"upper_method", "grid"},
            {"lower_method", "interval"},
            {"source", "unit test"}}}}}}},
  };
}

TrialRecord Record(const std::string& algorithm, int trial) {
  TrialRecord record;
  record.problem = "p";
  record.problem_name = "sphere";
  record.algorithm = algorithm;
  record.algorithm_name = algorithm == "A" ? "random" : "pso";
  record.trial = trial;
  record.seed = DeriveSeed(7, "p", algorithm, static_cast<std::uint64_t>(trial));
  record.result.best_point = {0.5, 0.5};
  record.result.best_value = 0.5 + trial;
  record.result.evaluations = 100;
  record.result.termination = Termination::kBudgetExhausted;
  return record;
}

void Write(const std::filesystem::path& dir, const nlohmann::json& manifest,
           const std::vector<nlohmann::json>& lines) {
  std::ofstream(dir / "manifest.json") << manifest.dump(2) << '\n';
  std::ofstream out(dir / "trials.jsonl");
  for (const auto& line : lines) out << line.dump() << '\n';
}

std::string LoadError(const std::filesystem::path& dir) {
  try {
    LoadResultFolder(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<nlohmann::json> FullFolder() {
  std::vector<nlohmann::json> lines;
  for (const char* algorithm : {"A", "B"})
    for (int t = 0; t < 3; ++t) lines.push_back(ToJson(Record(algorithm, t)));
  return lines;
}

TEST(TrialsByCell, GivesEachCellAsTrialsOfDoes) {
  ResultFolder folder;
  folder.problems = {"p", "q"};
  folder.algorithms = {"A", "B"};
  // Interleaved cells, trials out of order.
  for (const auto& [problem, algorithm, trial] :
       std::vector<std::tuple<std::string, std::string, int>>{
           {"p", "A", 2}, {"p", "A", 0}, {"q", "A", 1}, {"p", "B", 0}, {"p", "A", 1}, {"q", "A", 0}}) {
    folder.trials.push_back(fixture::MakeTrial(problem, algorithm, trial, trial));
  }
  const TrialsByCell cells(folder);
  for (const auto& problem : folder.problems) {
    for (const auto& algorithm : folder.algorithms) {
      EXPECT_EQ(cells.Of(problem, algorithm), folder.TrialsOf(problem, algorithm))
          << problem << " / " << algorithm;
    }
  }
  ASSERT_EQ(cells.Of("p", "A").size(), 3u);
  EXPECT_EQ(cells.Of("p", "A")[0]->trial, 0);
  EXPECT_EQ(cells.Of("p", "A")[2]->trial, 2);
  EXPECT_TRUE(cells.Of("q", "B").empty());
  EXPECT_TRUE(cells.Of("nowhere", "A").empty());
}

TEST(LoadResultFolder, NamesAFolderWithoutManifest) {
  EXPECT_NE(LoadError("/nonexistent/trajbench").find("has no manifest.json"), std::string::npos);
}

TEST(LoadResultFolder, ReadsATypedManifestWithItsReferenceBracket) {
  ScratchDir dir;
  Write(dir.path, ManifestJson(), FullFolder());
  const ResultFolder folder = LoadResultFolder(dir.path);
  EXPECT_EQ(folder.info.spec_name, "unit");
  EXPECT_EQ(folder.info.spec_hash, "00000000000000ff");
  EXPECT_EQ(folder.info.trials, 3);
  EXPECT_EQ(folder.info.budgets, std::vector<std::int64_t>{100});
  EXPECT_EQ(folder.problems, std::vector<std::string>{"p"});
  EXPECT_EQ(folder.algorithms, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(folder.best_known.at("p"), 0.0);
  const ProblemInfo& info = folder.info.problem_info.at("p");
  EXPECT_EQ(info.dimension, 2);
  ASSERT_TRUE(info.reference.has_value());
  EXPECT_EQ(info.reference->lb, -0.5);
  EXPECT_EQ(info.reference->ub, 0.25);
  EXPECT_TRUE(info.reference->certified);
  EXPECT_EQ(info.reference->lower_method, "interval");
  EXPECT_EQ(folder.trials.size(), 6u);
  EXPECT_TRUE(folder.complete());
  EXPECT_EQ(DescribeMissing(folder), "");
}

TEST(LoadResultFolder, AReferenceIsOptional) {
  ScratchDir dir;
  auto manifest = ManifestJson();
  manifest["problem_info"]["p"].erase("reference");
  Write(dir.path, manifest, FullFolder());
  EXPECT_FALSE(LoadResultFolder(dir.path).info.problem_info.at("p").reference.has_value());
}

TEST(LoadResultFolder, KnowsWhichTrialsAreMissing) {
  ScratchDir dir;
  auto lines = FullFolder();
  lines.erase(lines.begin() + 4, lines.end());  // B's trials 1 and 2
  lines.erase(lines.begin());                   // A's trial 0
  Write(dir.path, ManifestJson(), lines);
  const ResultFolder folder = LoadResultFolder(dir.path);
  EXPECT_EQ(folder.missing, (std::vector<TrialKey>{{"p", "A", 0}, {"p", "B", 1}, {"p", "B", 2}}));
  EXPECT_EQ(folder.expected_trials(), 6);
  EXPECT_EQ(DescribeMissing(folder),
            "partial folder: 3 of 6 trials; missing: p / A trial 0; p / B trials 1-2");
}

TEST(LoadResultFolder, RefusesADuplicateTrialNamingBothLines) {
  ScratchDir dir;
  auto lines = FullFolder();
  lines.push_back(lines[1]);
  Write(dir.path, ManifestJson(), lines);
  const std::string error = LoadError(dir.path);
  EXPECT_NE(
      error.find(
          "trials.jsonl line 7 (trial 1 of p / A): field trial: appears twice (first at line 2)"),
      std::string::npos)
      << error;
}

TEST(LoadResultFolder, RefusesTrialIndicesOutsideTheSpec) {
  for (const int trial : {99, 3, -1}) {
    ScratchDir dir;
    auto lines = FullFolder();
    auto record = Record("A", 0);
    record.trial = trial;
    record.seed = DeriveSeed(7, "p", "A", static_cast<std::uint64_t>(trial));
    lines.push_back(ToJson(record));
    Write(dir.path, ManifestJson(), lines);
    EXPECT_NE(LoadError(dir.path).find(fmt::format(
                  "line 7 (trial {0} of p / A): field trial: {0} is outside the spec's trials 0..2",
                  trial)),
              std::string::npos)
        << LoadError(dir.path);
  }
}

TEST(LoadResultFolder, RefusesUnknownLabelsAndNames) {
  ScratchDir dir;
  auto lines = FullFolder();
  lines[2]["algorithm"] = "C";
  Write(dir.path, ManifestJson(), lines);
  EXPECT_NE(LoadError(dir.path).find(
                "line 3 (trial 2 of p / C): field algorithm: 'C' is not an algorithm label of the "
                "manifest's spec"),
            std::string::npos);
  lines = FullFolder();
  lines[0]["problem"] = "q";
  Write(dir.path, ManifestJson(), lines);
  EXPECT_NE(LoadError(dir.path).find(
                "line 1 (trial 0 of q / A): field problem: 'q' is not a problem label of the "
                "manifest's spec"),
            std::string::npos);
  lines = FullFolder();
  lines[0]["algorithm_name"] = "ga";
  Write(dir.path, ManifestJson(), lines);
  EXPECT_NE(LoadError(dir.path).find(
                "line 1 (trial 0 of p / A): field algorithm_name: 'ga', but the manifest's "
                "algorithm 'A' is 'random'"),
            std::string::npos);
}

TEST(LoadResultFolder, RefusesImpossibleEvaluationCountsAndSeeds) {
  ScratchDir dir;
  for (const std::int64_t evaluations : {-1, 101}) {
    auto lines = FullFolder();
    lines[5]["evaluations"] = evaluations;
    Write(dir.path, ManifestJson(), lines);
    EXPECT_NE(
        LoadError(dir.path).find(fmt::format(
            "line 6 (trial 2 of p / B): field evaluations: {} must be in [0, 100] (the budget)",
            evaluations)),
        std::string::npos)
        << LoadError(dir.path);
  }
  auto lines = FullFolder();
  lines[0]["seed"] = 12345;
  Write(dir.path, ManifestJson(), lines);
  EXPECT_NE(LoadError(dir.path).find(
                "line 1 (trial 0 of p / A): field seed: 12345 is not the trial's seed"),
            std::string::npos);
}

TEST(LoadResultFolder, RefusesMalformedManifestsNamingTheField) {
  ScratchDir dir;
  auto manifest = ManifestJson();
  manifest["spec"]["name"] = 5;
  Write(dir.path, manifest, {});
  EXPECT_NE(LoadError(dir.path).find("manifest.json.spec.name: must be a string"),
            std::string::npos)
      << LoadError(dir.path);
  manifest = ManifestJson();
  manifest["schema_version"] = 2;
  Write(dir.path, manifest, {});
  EXPECT_NE(LoadError(dir.path).find("schema_version 2 is newer"), std::string::npos);
  manifest = ManifestJson();
  manifest["spec"]["trials"] = 2147483647;
  Write(dir.path, manifest, {});
  EXPECT_NE(LoadError(dir.path).find("spec.trials: 2147483647 must be an integer in [1, 100000]"),
            std::string::npos)
      << LoadError(dir.path);
  manifest = ManifestJson();
  manifest["problem_info"]["p"]["reference"]["lb"] = "low";
  Write(dir.path, manifest, {});
  EXPECT_NE(LoadError(dir.path).find("problem_info.p.reference.lb: \"low\" must be a number"),
            std::string::npos)
      << LoadError(dir.path);
  std::ofstream(dir.path / "manifest.json") << "{\"schema_version\": 1e400}";
  EXPECT_NE(LoadError(dir.path).find("manifest.json: not valid JSON"), std::string::npos);
}

TEST(ResultWriter, TheLockNamesItsHolderAndIsReleasedAtTheEnd) {
  ScratchDir dir;
  {
    ResultWriter first(dir.path / "run");
    try {
      ResultWriter second(dir.path / "run");
      FAIL() << "a second writer took the lock";
    } catch (const IoError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("is in use by another trajbench run (pid " +
                             std::to_string(::getpid()) + " on host "),
                std::string::npos)
          << message;
      EXPECT_NE(message.find("trajbench.lock"), std::string::npos) << message;
    }
  }
  EXPECT_NO_THROW(ResultWriter again(dir.path / "run"));
}

TEST(RefuseIfLocked, NamesTheHolderAndTakesNoLock) {
  ScratchDir dir;
  EXPECT_NO_THROW(RefuseIfLocked(dir.path / "none"));  // no folder: nothing to say
  EXPECT_FALSE(std::filesystem::exists(dir.path / "none"));
  {
    ResultWriter holder(dir.path / "run");
    try {
      RefuseIfLocked(dir.path / "run");
      FAIL() << "a locked folder passed";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by another trajbench run (pid " +
                                           std::to_string(::getpid())),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(RefuseIfLocked(dir.path / "run"));
  EXPECT_NO_THROW(ResultWriter again(dir.path / "run"));  // the look left no lock behind
}

TEST(ResultWriter, AppendsWholeLinesAfterCuttingAPartialOne) {
  ScratchDir dir;
  Write(dir.path, ManifestJson(), FullFolder());
  const auto valid = std::filesystem::file_size(dir.path / "trials.jsonl");
  std::ofstream(dir.path / "trials.jsonl", std::ios::app) << "{\"problem\": \"p\", \"alg";
  ResultFolder folder = LoadResultFolder(dir.path);
  EXPECT_TRUE(folder.had_partial_line);
  EXPECT_EQ(folder.valid_bytes, valid);
  {
    ResultWriter writer(dir.path);
    EXPECT_TRUE(writer.has_manifest());
    EXPECT_TRUE(writer.has_trials());
    writer.OpenTrials(folder.valid_bytes);
    auto manifest = ManifestJson();
    manifest["spec"]["trials"] = 4;
    writer.WriteManifest(manifest);
    writer.Append(Record("A", 3));
  }
  folder = LoadResultFolder(dir.path);
  EXPECT_FALSE(folder.had_partial_line);
  EXPECT_EQ(folder.trials.size(), 7u);
  EXPECT_EQ(folder.trials.back().trial, 3);
  EXPECT_EQ(folder.missing, (std::vector<TrialKey>{{"p", "B", 3}}));
}

TEST(ResultWriter, AManifestThatCannotBeWrittenLeavesNoTemporaryFile) {
  ScratchDir dir;
  ResultWriter writer(dir.path);
  auto manifest = ManifestJson();
  manifest["host"] = "h\xff";  // not UTF-8: JSON cannot hold it
  EXPECT_ANY_THROW(writer.WriteManifest(manifest));
  EXPECT_FALSE(std::filesystem::exists(dir.path / "manifest.json.tmp"));
  // The rename fails when manifest.json is a folder that holds a file.
  std::filesystem::create_directories(dir.path / "manifest.json" / "x");
  EXPECT_THROW(writer.WriteManifest(ManifestJson()), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "manifest.json.tmp"));
}

TEST(ResultWriter, APathThatIsAFileIsAnIoError) {
  ScratchDir dir;
  std::ofstream(dir.path / "file") << "x";
  EXPECT_THROW(ResultWriter(dir.path / "file"), IoError);
  EXPECT_THROW(ResultWriter("/dev/null"), IoError);
  EXPECT_THROW(ResultWriter(dir.path / "file" / "below"), IoError);
}

}  // namespace
}  // namespace trajbench
