#include "algorithms/src/population.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <vector>

namespace trajbench::detail {
namespace {

// The rule as the paper states it, one candidate at a time: find the worst (the larger index
// among equals), replace it when the candidate is strictly better.
std::vector<double> ReplaceNaively(std::vector<double> values, const std::vector<double>& offers) {
  for (double offer : offers) {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < values.size(); ++i) {
      if (values[i] >= values[worst]) worst = i;
    }
    if (offer < values[worst]) values[worst] = offer;
  }
  return values;
}

TEST(WorstTracker, ReplacesTheWorstExactlyAsTheNaiveRule) {
  Rng rng(3);
  for (int round = 0; round < 50; ++round) {
    const int size = 1 + static_cast<int>(rng.UniformInt(std::uint64_t{40}));
    Eigen::VectorXd values(size);
    // Few distinct values, so that ties are common.
    for (int i = 0; i < size; ++i)
      values[i] = static_cast<double>(rng.UniformInt(std::uint64_t{8}));
    std::vector<double> offers(60);
    for (double& offer : offers) offer = static_cast<double>(rng.UniformInt(std::uint64_t{8}));

    const std::vector<double> expected =
        ReplaceNaively(std::vector<double>(values.data(), values.data() + size), offers);
    WorstTracker tracker;
    tracker.Reserve(size);
    tracker.Build(values);
    for (double offer : offers) {
      const Eigen::Index replaced = tracker.Offer(offer);
      if (replaced >= 0) values[replaced] = offer;
    }
    EXPECT_EQ(std::vector<double>(values.data(), values.data() + size), expected);
  }
}

// Every offer's replaced index, not only the final values, on sizes that fill the tree's
// levels partly (padding leaves), with ties (-0 and +0 among them), negative and infinite costs,
// over many rounds of offers without a rebuild (the steady state builds the tracker once).
TEST(WorstTracker, ReplacesTheNaiveRulesIndexAtEveryOffer) {
  Rng rng(5);
  for (const int size : {1, 2, 3, 4, 5, 15, 16, 17, 64, 65, 200, 257}) {
    const auto draw = [&rng] {
      const std::uint64_t k = rng.UniformInt(std::uint64_t{12});
      // -0 and +0 compare equal: a tie broken by index, as any other.
      return k == 0    ? -std::numeric_limits<double>::infinity()
             : k == 11 ? std::numeric_limits<double>::infinity()
             : k == 1  ? -0.0
             : k == 2  ? 0.0
                       : static_cast<double>(k) - 5.5;
    };
    std::vector<double> naive(static_cast<std::size_t>(size));
    for (double& v : naive) v = draw();
    Eigen::VectorXd values = Eigen::Map<Eigen::VectorXd>(naive.data(), size);
    WorstTracker tracker;
    tracker.Reserve(size);
    tracker.Build(values);
    for (int offer_index = 0; offer_index < 20 * size + 50; ++offer_index) {
      const double offer = draw();
      std::size_t worst = 0;
      for (std::size_t i = 1; i < naive.size(); ++i) {
        if (naive[i] >= naive[worst]) worst = i;
      }
      const Eigen::Index expected = offer < naive[worst] ? static_cast<Eigen::Index>(worst) : -1;
      if (expected >= 0) naive[worst] = offer;
      ASSERT_EQ(tracker.Offer(offer), expected) << "size " << size << ", offer " << offer_index;
    }
  }
}

TEST(WorstTracker, RefusesACandidateNoBetterThanTheWorst) {
  Eigen::VectorXd values(3);
  values << 1.0, 5.0, 2.0;
  WorstTracker tracker;
  tracker.Build(values);
  EXPECT_EQ(tracker.worst(), 1);
  EXPECT_EQ(tracker.Offer(5.0), -1);
  EXPECT_EQ(tracker.Offer(4.0), 1);
  EXPECT_EQ(tracker.worst_value(), 4.0);
  EXPECT_EQ(tracker.Offer(0.5), 1);
  EXPECT_EQ(tracker.worst(), 2);
}

TEST(BestIndices, ReturnsTheBestFirstWithTiesByIndex) {
  Eigen::VectorXd values(6);
  values << 4.0, 1.0, 3.0, 1.0, 0.5, 9.0;
  std::array<Eigen::Index, 3> best{};
  BestIndices(values, best);
  EXPECT_EQ(best, (std::array<Eigen::Index, 3>{4, 1, 3}));

  Eigen::VectorXd two(2);
  two << 2.0, 1.0;
  BestIndices(two, best);
  EXPECT_EQ(best, (std::array<Eigen::Index, 3>{1, 0, 1}));
}

TEST(SampleUniform, FillsTheBoxColumnByColumn) {
  const Bounds box{{-1, 10}, {1, 10.5}};
  Eigen::MatrixXd points(2, 500);
  Rng rng(1);
  SampleUniform(box, rng, points);
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    EXPECT_TRUE(box.Contains(std::span<const double>(points.col(j).data(), 2)));
  }
  EXPECT_NEAR(points.row(0).mean(), 0.0, 0.1);
  EXPECT_NEAR(points.row(1).mean(), 10.25, 0.03);
  // The draw order is fixed: the first column takes the first two draws.
  Rng again(1);
  EXPECT_EQ(points(0, 0), again.Uniform(-1, 1));
  EXPECT_EQ(points(1, 0), again.Uniform(10, 10.5));
}

}  // namespace
}  // namespace trajbench::detail
