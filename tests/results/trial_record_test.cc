#include "trajbench/results/trial_record.h"

#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <unistd.h>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

TrialRecord Example() {
  TrialRecord record;
  record.problem = "d3";
  record.problem_name = "delta3d";
  record.algorithm = "PSO";
  record.algorithm_name = "pso";
  record.options = {{"population", 250}};
  record.trial = 4;
  record.seed = 0xfedcba9876543210ULL;  // above 2^53: must survive exactly
  record.feasible = false;
  record.result.best_point = {0.1, -2.5};
  record.result.best_value = 144.25;
  record.result.evaluations = 1000;
  record.result.wall_seconds = 0.5;
  record.result.termination = Termination::kIterationLimit;
  record.result.trace = {{1, std::numeric_limits<double>::infinity()}, {7, 150.0}, {900, 144.25}};
  return record;
}

TEST(TrialRecord, RoundTripsThroughJsonExactly) {
  const TrialRecord record = Example();
  const auto json = ToJson(record);
  EXPECT_TRUE(json["trace"][0][1].is_null());  // JSON has no infinity
  const TrialRecord back = TrialRecordFromJson(nlohmann::json::parse(json.dump()));
  EXPECT_EQ(back.seed, record.seed);
  EXPECT_EQ(back.result.trace, record.result.trace);
  EXPECT_EQ(back.result.best_point, record.result.best_point);
  EXPECT_EQ(back.result.termination, Termination::kIterationLimit);
  EXPECT_EQ(back.options, record.options);
  EXPECT_FALSE(back.feasible);
}

TEST(TrialRecord, MissingFieldsAreNamed) {
  auto json = ToJson(Example());
  json.erase("seed");
  try {
    TrialRecordFromJson(json);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "trial record has no field 'seed'");
  }
}

TEST(ReadTrialFile, SkipsALastLineCutShortAndNamesABrokenOne) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("trajbench_trials_" + std::to_string(::getpid()) + ".jsonl");
  const std::string line = ToJson(Example()).dump();
  {
    std::ofstream out(path);
    out << line << '\n' << line << '\n' << line.substr(0, 40);
  }
  const TrialFile file = ReadTrialFile(path);
  EXPECT_EQ(file.records.size(), 2u);
  EXPECT_TRUE(file.had_partial_line);
  EXPECT_EQ(file.valid_bytes, 2 * (line.size() + 1));
  {
    std::ofstream out(path);
    out << line << '\n' << "{\"problem\": 3}\n";
  }
  try {
    ReadTrialFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: "), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_TRUE(ReadTrialFile(path).records.empty());  // a missing file reads as empty
}

}  // namespace
}  // namespace trajbench
