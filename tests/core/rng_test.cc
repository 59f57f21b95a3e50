#include "trajbench/core/rng.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace trajbench {
namespace {

TEST(SplitMix64, MatchesPublishedReferenceValues) {
  // Reference outputs of Vigna's splitmix64.c for seeds 0 and 42.
  SplitMix64 zero(0);
  EXPECT_EQ(zero.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(zero.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(zero.Next(), 0x06c45d188009454fULL);
  SplitMix64 forty_two(42);
  EXPECT_EQ(forty_two.Next(), 0xbdd732262feb6e95ULL);
}

TEST(Rng, IsXoshiro256StarStarSeededBySplitMix64) {
  // xoshiro256** 1.0 with its state filled by four SplitMix64(42) outputs, as computed by an
  // independent reference implementation.
  Rng rng(42);
  EXPECT_EQ(rng.NextU64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.NextU64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.NextU64(), 0xae17533239e499a1ULL);
  EXPECT_EQ(rng.NextU64(), 0xecb8ad4703b360a1ULL);
}

TEST(Rng, DistributionsAreFixedForASeed) {
  // Golden values of this implementation: a change here changes every seeded result.
  Rng golden(2024);
  EXPECT_EQ(golden.Uniform(), 0.055792889110163335);
  EXPECT_EQ(golden.Normal(), -0.57357685390127366);
  EXPECT_EQ(golden.UniformInt(1000), 244u);
  EXPECT_EQ(golden.Normal(), 0.46126021111679971);  // the polar method's second value
  Rng a(2024), b(2024);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.Uniform(), b.Uniform());
    ASSERT_EQ(a.Normal(), b.Normal());
    ASSERT_EQ(a.UniformInt(1000), b.UniformInt(1000));
  }
  // The first uniform of seed 42 is the top 53 bits of the first xoshiro output.
  Rng c(42);
  EXPECT_EQ(c.Uniform(), static_cast<double>(0x15780b2e0c2ec716ULL >> 11) * 0x1.0p-53);
}

TEST(Rng, UniformStaysInItsInterval) {
  Rng rng(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.02);
}

TEST(Rng, UniformIntCoversItsRangeEvenly) {
  Rng rng(3);
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) {
    const std::int64_t v = rng.UniformInt(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    ++counts[v + 3];
  }
  for (int count : counts) EXPECT_NEAR(count, 10000, 500);
}

TEST(Rng, NormalHasUnitMomentsAndNoOutliersBeyondReason) {
  Rng rng(11);
  double sum = 0, squares = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = rng.Normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    squares += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.02);
}

TEST(StableHash, IsFnv1a) {
  EXPECT_EQ(StableHash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(StableHash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(StableHash("foobar"), 0x85944171f73967e8ULL);
}

TEST(DeriveSeed, DependsOnItsFourInputsOnly) {
  const auto seed = DeriveSeed(1, "delta3d", "pso", 0);
  EXPECT_EQ(seed, DeriveSeed(1, "delta3d", "pso", 0));
  EXPECT_NE(seed, DeriveSeed(2, "delta3d", "pso", 0));
  EXPECT_NE(seed, DeriveSeed(1, "delta2d", "pso", 0));
  EXPECT_NE(seed, DeriveSeed(1, "delta3d", "ga", 0));
  EXPECT_NE(seed, DeriveSeed(1, "delta3d", "pso", 1));
  // Swapping names gives another seed.
  EXPECT_NE(DeriveSeed(1, "a", "b", 0), DeriveSeed(1, "b", "a", 0));
}

TEST(DeriveSeed, IsStableAcrossReleases) {
  // Golden: changing DeriveSeed changes every published result, so it must never change.
  const std::uint64_t golden = DeriveSeed(20221, "delta2d", "ga", 3);
  EXPECT_EQ(golden, 0x1d4bd1b48d5a8082ULL) << std::hex << golden;
}

TEST(DeriveSeed, GivesDistinctSeedsAcrossManyTrials) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t trial = 0; trial < 10000; ++trial) {
    seeds.insert(DeriveSeed(1, "maze2d", "gwo", trial));
  }
  EXPECT_EQ(seeds.size(), 10000u);
}

}  // namespace
}  // namespace trajbench
