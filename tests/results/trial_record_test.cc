#include "trajbench/results/trial_record.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>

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

TEST(TrialRecord, RefusesIntegersThatDoNotFit) {
  const auto error_of = [](const nlohmann::json& json) -> std::string {
    try {
      TrialRecordFromJson(json);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  auto json = ToJson(Example());
  json["trial"] = 4294967296ll;  // read as trial 0 before
  EXPECT_EQ(error_of(json),
            "trial record field 'trial' = 4294967296: must be an integer in [-2147483648, "
            "2147483647]");
  json["trial"] = 1.5;
  EXPECT_NE(error_of(json), "");
  json = ToJson(Example());
  json["seed"] = -1;
  EXPECT_EQ(error_of(json), "trial record field 'seed' = -1: must be an integer in [0, 2^64 - 1]");
  json = ToJson(Example());
  json["evaluations"] = 18446744073709551615ull;
  EXPECT_EQ(error_of(json),
            "trial record field 'evaluations' = 18446744073709551615: must be an integer in "
            "[-2^63, 2^63 - 1]");
  json = ToJson(Example());
  json["trace"][1][0] = 1e102;  // found by fuzz_trial_record: converted to int64 before (UB)
  EXPECT_EQ(error_of(json),
            "trial record field 'trace' evaluations = " + json["trace"][1][0].dump() +
                ": must be an integer in [-2^63, 2^63 - 1]");
}

TEST(ReadTrialFile, RefusesALineNestedTooDeepNamingIt) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("trajbench_deep_" + std::to_string(::getpid()) + ".jsonl");
  auto json = ToJson(Example());
  std::string line = json.dump();
  // options nested 200,000 deep crashed report, compare, export-ioh and --resume.
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const std::string options = "\"options\":{\"population\":250}";
  ASSERT_NE(line.find(options), std::string::npos);
  const std::string bad = line.substr(0, line.find(options)) + "\"options\":" + deep +
                          line.substr(line.find(options) + options.size());
  {
    std::ofstream out(path);
    out << line << '\n' << bad << '\n';
  }
  try {
    ReadTrialFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + " line 2: nested deeper than 64 levels");
  }
  std::filesystem::remove(path);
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
    EXPECT_NE(std::string(e.what()).find(" line 2: "), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_TRUE(ReadTrialFile(path).records.empty());  // a missing file reads as empty
}

}  // namespace
}  // namespace trajbench
