// The committed references against every archived and baseline trial: none is below its
// instance's LB (that would be an error in the task or in the bound) and none below its UB (the
// UB is the best point known: `make references` starts it from these trials).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "trajbench/problems/committed_reference.h"
#include "trajbench/results/result_folder.h"

namespace trajbench {
namespace {

TEST(GroundTruth, NoArchivedOrBaselineTrialIsBelowItsReference) {
  const std::filesystem::path root =
      std::filesystem::path(TRAJBENCH_TEST_SOURCE_DIR).parent_path();
  for (const char* dir : {"experiments/archive/trajbench-v1@quick",
                          "experiments/archive/trajbench-v1@full",
                          "experiments/baselines/paper-quick"}) {
    const ResultFolder folder = LoadResultFolder(root / dir);
    std::map<std::string, CommittedReference> references;  // by the problem's label
    for (const auto& p : folder.manifest.at("spec").at("problems")) {
      if (auto reference =
              FindCommittedReference(p.at("name").get<std::string>(), p.at("options"))) {
        references[p.at("label").get<std::string>()] = *reference;
      }
    }
    EXPECT_EQ(references.size(), folder.problems.size()) << dir << ": an instance without one";
    int checked = 0, below = 0;
    std::string first;
    for (const TrialRecord& record : folder.trials) {
      const auto it = references.find(record.problem);
      const double value = record.result.best_value;
      if (it == references.end() || !std::isfinite(value)) continue;
      ++checked;
      const CommittedReference& r = it->second;
      if (value >= r.ub && value >= r.lb) continue;
      if (++below <= 5) {
        first += fmt::format("\n  {} {} trial {}: {:.12g} below the {} of {} ({:.12g})",
                             record.problem, record.algorithm, record.trial, value,
                             value < r.lb ? "LB" : "UB", r.source, value < r.lb ? r.lb : r.ub);
      }
    }
    EXPECT_GT(checked, 0) << dir;
    EXPECT_EQ(below, 0) << dir << ":" << first;
  }
}

}  // namespace
}  // namespace trajbench
