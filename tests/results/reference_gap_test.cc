// results/src/reference_gap.h: report.md's "Gap to the certified optimum" and the bracket's JSON.
#include "reference_gap.h"

#include <gtest/gtest.h>

namespace trajbench::detail {
namespace {

Report TwoProblems() {
  Report report;
  ProblemReport with, without;
  with.label = "delta2d";
  with.reference_source = ReferenceSource::kReference;
  ReferenceInfo r;
  r.lb = 159.354337;
  r.ub = 159.35854;
  r.gap = 2.6e-5;
  r.certified = true;
  r.upper_method = "dp + polish";
  r.lower_method = "shortest path";
  r.source = "problems/references/delta2d.json";
  with.reference = r;
  CellReport cell;
  cell.algorithm = "GA";
  cell.gap_median = 0.0125;
  cell.gap_best = 3.5e-4;
  with.cells = {cell};
  without.label = "sphere";
  without.reference_source = ReferenceSource::kBestKnown;
  report.problems = {with, without};
  return report;
}

TEST(FormatReferenceGapsMarkdown, GivesTheBracketAndEachCellsGaps) {
  const std::string md = FormatReferenceGapsMarkdown(TwoProblems());
  EXPECT_NE(md.find("## Gap to the certified optimum"), std::string::npos);
  EXPECT_NE(md.find("LB = 159.354337, UB = 159.35854, gap (UB - LB) / UB = 2.6e-05, certified "
                    "(`problems/references/delta2d.json`)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| GA | 1.250e-02 | 3.500e-04 |"), std::string::npos) << md;
  EXPECT_NE(md.find("sphere: no certified reference; its success rate is against the problem's "
                    "best-known value."),
            std::string::npos)
      << md;
}

TEST(FormatReferenceGapsMarkdown, NamesANewBestKnownPointAndARefusedReference) {
  Report report = TwoProblems();
  report.problems[0].below_ub = TrialPoint{159.3585, "runs/mine", "DE", 4};
  std::string md = FormatReferenceGapsMarkdown(report);
  EXPECT_NE(md.find("**New best-known point**: trial 4 of DE in `runs/mine`, 159.3585, below the "
                    "UB by 2.51e-07 (relative). `trajbench reference NAME --improve-from "
                    "runs/mine` takes it into the reference."),
            std::string::npos)
      << md;
  report.problems[1].reference_refused = "trial 2 of GA in runs/mine has -1, below the LB";
  md = FormatReferenceGapsMarkdown(report);
  EXPECT_NE(md.find("**sphere: the reference is refused**: trial 2 of GA in runs/mine has -1, "
                    "below the LB."),
            std::string::npos)
      << md;
  report.problems.erase(report.problems.begin());  // no bracket left: the refusal still shows
  EXPECT_NE(FormatReferenceGapsMarkdown(report).find("the reference is refused"),
            std::string::npos);
}

TEST(FormatReferenceGapsMarkdown, SaysSoWhenNoProblemHasAReference) {
  Report report = TwoProblems();
  report.problems.erase(report.problems.begin());
  const std::string md = FormatReferenceGapsMarkdown(report);
  EXPECT_NE(md.find("No problem of this folder has a certified reference"), std::string::npos);
  EXPECT_EQ(md.find("| algorithm |"), std::string::npos);
}

TEST(ReferenceJson, CarriesTheWholeBracket) {
  const auto json = ToJson(*TwoProblems().problems[0].reference);
  EXPECT_EQ(json["lb"], 159.354337);
  EXPECT_EQ(json["ub"], 159.35854);
  EXPECT_EQ(json["certified"], true);
  EXPECT_EQ(json["lower_method"], "shortest path");
  EXPECT_EQ(json["source"], "problems/references/delta2d.json");
}

}  // namespace
}  // namespace trajbench::detail
