#include "trajbench/harness/merge.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "trajbench/core/error.h"
#include "trajbench/harness/runner.h"

namespace trajbench {
namespace {

ExperimentSpec SmallSpec() {
  ExperimentSpec spec;
  spec.trials = 3;
  spec.budget = 300;
  spec.problems = {{"sphere"}, {"rastrigin", "rastrigin3", {{"dimension", 3}}}};
  spec.algorithms = {{"random"}};
  return spec;
}

// A scratch folder removed at the end of the test.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    path = std::filesystem::temp_directory_path() /
           ("trajbench_merge_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
};

// The shards of SmallSpec in dir/s0 .. dir/s{count-1}.
std::vector<std::filesystem::path> RunShards(const std::filesystem::path& dir, int count,
                                             ExperimentSpec spec = SmallSpec()) {
  std::vector<std::filesystem::path> shards;
  for (int k = 0; k < count; ++k) {
    shards.push_back(dir / fmt::format("s{}", k));
    RunControl control{.quiet = true};
    control.shard = Shard{k, count};
    RunExperimentToFolder(spec, Registries::Builtin(), shards.back(), control);
  }
  return shards;
}

std::vector<std::string> WithoutTimes(const ResultFolder& folder) {
  std::vector<std::string> out;
  for (const auto& record : folder.trials) {
    auto json = ToJson(record);
    json.erase("wall_seconds");
    out.push_back(json.dump());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string MergeError(const std::filesystem::path& out,
                       const std::vector<std::filesystem::path>& inputs) {
  try {
    MergeResultFolders(out, inputs, false);
  } catch (const InputError& e) {
    EXPECT_FALSE(std::filesystem::exists(out / "manifest.json")) << "written before the error";
    return e.what();
  }
  return "";
}

TEST(RunShard, ShardsSplitTheTrialsAndRecordTheShard) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  int trials = 0;
  for (int k = 0; k < 2; ++k) {
    const ResultFolder folder = LoadResultFolder(shards[static_cast<std::size_t>(k)]);
    ASSERT_TRUE(folder.info.shard);
    EXPECT_EQ(*folder.info.shard, (Shard{k, 2}));
    trials += static_cast<int>(folder.trials.size());
    // Expected costs 1800 (sphere, 6-D) x3 and 900 (rastrigin3) x3: shard 0 gets two spheres and
    // a rastrigin3, shard 1 one sphere and two (3600 each).
    EXPECT_EQ(folder.trials.size(), 3u);
  }
  EXPECT_EQ(trials, 6);
}

TEST(RunShard, ResumeRefusesAnotherShard) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  RunControl control{.resume = true, .quiet = true};
  control.shard = Shard{1, 2};
  try {
    RunExperimentToFolder(SmallSpec(), Registries::Builtin(), shards[0], control);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("as shard 0/2, and this run is as shard 1/2"),
              std::string::npos)
        << e.what();
  }
  control.shard = Shard{0, 2};
  EXPECT_EQ(RunExperimentToFolder(SmallSpec(), Registries::Builtin(), shards[0], control).finished,
            0);
}

TEST(Merge, ShardsMergeIntoTheSingleRunsResults) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 4);
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), scratch.path / "single",
                        {.quiet = true});
  const MergeOutcome outcome = MergeResultFolders(scratch.path / "out", shards, false);
  EXPECT_TRUE(outcome.written);
  EXPECT_EQ(outcome.trials, 6);
  EXPECT_EQ(outcome.duplicates, 0);
  const ResultFolder merged = LoadResultFolder(scratch.path / "out");
  const ResultFolder single = LoadResultFolder(scratch.path / "single");
  EXPECT_TRUE(merged.complete());
  EXPECT_FALSE(merged.info.shard);
  EXPECT_EQ(merged.info.spec_hash, single.info.spec_hash);
  EXPECT_EQ(merged.manifest.at("merged_from").size(), 4u);
  EXPECT_EQ(WithoutTimes(merged), WithoutTimes(single));
  // In the spec's order: sphere's trials first.
  EXPECT_EQ(merged.trials.front().problem, "sphere");
  EXPECT_EQ(merged.trials.back().problem, "rastrigin3");
}

TEST(Merge, IdenticalDuplicatesAreWrittenOnce) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), scratch.path / "single",
                        {.quiet = true});
  const MergeOutcome outcome = MergeResultFolders(
      scratch.path / "out", {shards[0], scratch.path / "single", shards[1]}, false);
  EXPECT_EQ(outcome.trials, 6);
  EXPECT_EQ(outcome.duplicates, 6);
  EXPECT_EQ(LoadResultFolder(scratch.path / "out").trials.size(), 6u);
}

TEST(Merge, ConflictingRecordsAreRefusedNamingBothFolders) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  // A copy of shard 0 whose first trial found another value.
  const auto forged = scratch.path / "forged";
  std::filesystem::create_directories(forged);
  std::filesystem::copy_file(shards[0] / "manifest.json", forged / "manifest.json");
  const TrialFile file = ReadTrialFile(shards[0] / "trials.jsonl");
  {
    std::ofstream out(forged / "trials.jsonl");
    TrialRecord record = file.records.front();
    record.result.best_value += 1.0;
    out << ToJson(record).dump() << "\n";
  }
  const std::string error = MergeError(scratch.path / "out", {shards[0], shards[1], forged});
  EXPECT_NE(error.find("with different results"), std::string::npos) << error;
  EXPECT_NE(error.find(shards[0].string()), std::string::npos);
  EXPECT_NE(error.find(forged.string()), std::string::npos);
}

TEST(Merge, AnotherSpecIsRefusedNamingTheFolder) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  auto other = SmallSpec();
  other.seed = 7;
  RunExperimentToFolder(other, Registries::Builtin(), scratch.path / "other", {.quiet = true});
  const std::string error = MergeError(scratch.path / "out", {shards[0], scratch.path / "other"});
  EXPECT_NE(error.find((scratch.path / "other").string() + " was written by another spec"),
            std::string::npos)
      << error;
}

TEST(Merge, MissingTrialsWriteNothingUnlessAllowed) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 3);
  const MergeOutcome refused =
      MergeResultFolders(scratch.path / "out", {shards[0], shards[2]}, false);
  EXPECT_FALSE(refused.written);
  EXPECT_EQ(refused.missing.size(), 2u);
  EXPECT_NE(refused.missing_text.find("4 of 6 trials"), std::string::npos) << refused.missing_text;
  EXPECT_FALSE(std::filesystem::exists(scratch.path / "out"));
  const MergeOutcome allowed =
      MergeResultFolders(scratch.path / "out", {shards[0], shards[2]}, true);
  EXPECT_TRUE(allowed.written);
  const ResultFolder merged = LoadResultFolder(scratch.path / "out");
  EXPECT_EQ(merged.trials.size(), 4u);
  EXPECT_EQ(merged.missing, refused.missing);
}

TEST(Merge, APartialLastLineIsSkippedAsReadersDo) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  std::ofstream(shards[1] / "trials.jsonl", std::ios::app) << "{\"problem\": \"sph";
  const MergeOutcome outcome = MergeResultFolders(scratch.path / "out", shards, false);
  EXPECT_TRUE(outcome.written);
  ASSERT_EQ(outcome.partial_lines.size(), 1u);
  EXPECT_EQ(outcome.partial_lines[0], shards[1]);
  EXPECT_EQ(LoadResultFolder(scratch.path / "out").trials.size(), 6u);
}

TEST(Merge, RefusesAnOutputThatHoldsResultsOrIsAnInput) {
  ScratchDir scratch;
  const auto shards = RunShards(scratch.path, 2);
  const auto before = ReadTrialFile(shards[1] / "trials.jsonl").valid_bytes;
  try {
    MergeResultFolders(shards[1], shards, false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is also an input"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadTrialFile(shards[1] / "trials.jsonl").valid_bytes, before);
  RunExperimentToFolder(SmallSpec(), Registries::Builtin(), scratch.path / "single",
                        {.quiet = true});
  try {
    MergeResultFolders(scratch.path / "single", shards, false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("already holds results"), std::string::npos);
  }
  EXPECT_THROW(MergeResultFolders(scratch.path / "out", {scratch.path / "none"}, false),
               InputError);
  // Any other file in OUT, too.
  std::filesystem::create_directories(scratch.path / "busy");
  std::ofstream(scratch.path / "busy" / "notes.txt") << "mine\n";
  EXPECT_NE(MergeError(scratch.path / "busy", shards).find("is not an empty folder"),
            std::string::npos);
  std::filesystem::create_directories(scratch.path / "empty");
  EXPECT_TRUE(MergeResultFolders(scratch.path / "empty", shards, false).written);
}

// More shards than trials: a shard with none is a valid, empty folder that merges.
TEST(Merge, AnEmptyShardIsAValidFolderThatMerges) {
  ScratchDir scratch;
  ExperimentSpec spec = SmallSpec();
  spec.problems.resize(1);
  spec.trials = 2;
  const auto shards = RunShards(scratch.path, 3, spec);
  std::size_t empty = 0;
  for (const auto& shard : shards) {
    const ResultFolder folder = LoadResultFolder(shard);
    empty += folder.trials.empty() ? 1 : 0;
  }
  EXPECT_EQ(empty, 1u);
  const MergeOutcome outcome = MergeResultFolders(scratch.path / "out", shards, false);
  EXPECT_TRUE(outcome.written);
  EXPECT_EQ(outcome.trials, 2);
}

}  // namespace
}  // namespace trajbench
