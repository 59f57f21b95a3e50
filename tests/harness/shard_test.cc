#include "trajbench/harness/shard.h"

#include <gtest/gtest.h>

#include <map>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseShard(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseShard, ReadsKOfN) {
  EXPECT_EQ(ParseShard("0/4"), (Shard{0, 4}));
  EXPECT_EQ(ParseShard("3/4"), (Shard{3, 4}));
  EXPECT_EQ(ParseShard("0/1"), (Shard{0, 1}));
}

TEST(ParseShard, RefusesWhatIsNotAShardWithTheRule) {
  EXPECT_NE(ErrorOf("3/2").find("K = 3 must be in [0, 1]"), std::string::npos) << ErrorOf("3/2");
  EXPECT_NE(ErrorOf("2/2").find("K = 2"), std::string::npos);
  EXPECT_NE(ErrorOf("0/0").find("N = 0 must be in [1, "), std::string::npos) << ErrorOf("0/0");
  EXPECT_NE(ErrorOf("-1/3").find("K = -1"), std::string::npos);
  for (const char* bad : {"x", "", "1", "1/", "/2", "1/2/3", "a/b", "1 /2", "1/2x"}) {
    EXPECT_NE(ErrorOf(bad).find("must be K/N"), std::string::npos) << bad << ": " << ErrorOf(bad);
  }
  EXPECT_NE(ErrorOf("0/99999999999").find("N = 99999999999"), std::string::npos);
}

TEST(ShardFromSlurm, TakesTheArrayTaskAndCount) {
  std::map<std::string, std::string> env = {{"SLURM_ARRAY_TASK_ID", "2"},
                                            {"SLURM_ARRAY_TASK_COUNT", "4"}};
  const auto lookup = [&](const char* name) -> std::optional<std::string> {
    const auto it = env.find(name);
    return it == env.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
  EXPECT_EQ(ShardFromSlurm(lookup), (Shard{2, 4}));
  env = {{"SLURM_ARRAY_TASK_ID", "4"},
         {"SLURM_ARRAY_TASK_COUNT", "4"},  // --array=1-4
         {"SLURM_ARRAY_TASK_MIN", "1"}};
  EXPECT_EQ(ShardFromSlurm(lookup), (Shard{3, 4}));
  env.at("SLURM_ARRAY_TASK_ID").replace(0, 1, "5");
  EXPECT_THROW(ShardFromSlurm(lookup), InputError);
  env.erase("SLURM_ARRAY_TASK_COUNT");
  try {
    ShardFromSlurm(lookup);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SLURM_ARRAY_TASK_COUNT is not set"), std::string::npos);
  }
  env.emplace("SLURM_ARRAY_TASK_COUNT", "four");
  EXPECT_THROW(ShardFromSlurm(lookup), InputError);
  // ID - MIN beyond int64 (once a signed overflow, UBSan under fuzz_shard): refused, and the
  // message shows both values as given, without a wrapped difference.
  env = {{"SLURM_ARRAY_TASK_ID", "-9000000000000000000"},
         {"SLURM_ARRAY_TASK_MIN", "9000000000000000000"},
         {"SLURM_ARRAY_TASK_COUNT", "4"}};
  try {
    ShardFromSlurm(lookup);
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("SLURM_ARRAY_TASK_ID -9000000000000000000 - SLURM_ARRAY_TASK_MIN "
                           "9000000000000000000 is not a shard"),
              std::string::npos)
        << message;
  }
  env.at("SLURM_ARRAY_TASK_ID") = "9223372036854775807";
  env.at("SLURM_ARRAY_TASK_MIN") = "-1";
  EXPECT_THROW(ShardFromSlurm(lookup), InputError);
}

TEST(AssignShards, GivesEachTaskOneShardAndBalancesTheExpectedCost) {
  // Costs 5, 4, 3, 3, 2, 1 (sum 18) on 3 shards: longest first, each to the least loaded:
  // 5 -> 0, 4 -> 1, 3 -> 2, 3 -> 2 (load 3 < 4), 2 -> 1 (4 < 5), 1 -> 0; loads 6, 6, 6.
  const std::vector<double> costs = {3, 5, 1, 4, 2, 3};
  const auto shard = AssignShards(costs, 3);
  EXPECT_EQ(shard, (std::vector<int>{2, 0, 0, 1, 1, 2}));
  std::vector<double> load(3);
  for (std::size_t i = 0; i < costs.size(); ++i)
    load[static_cast<std::size_t>(shard[i])] += costs[i];
  EXPECT_EQ(load, (std::vector<double>{6, 6, 6}));
}

TEST(AssignShards, EqualCostsGoRoundRobinAndMoreShardsThanTasksLeaveSomeEmpty) {
  EXPECT_EQ(AssignShards({1, 1, 1, 1, 1}, 2), (std::vector<int>{0, 1, 0, 1, 0}));
  EXPECT_EQ(AssignShards({1, 1}, 4), (std::vector<int>{0, 1}));
  EXPECT_TRUE(AssignShards({}, 3).empty());
}

}  // namespace
}  // namespace trajbench
