#include "trajbench/results/anytime.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/results/statistics.h"

namespace trajbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TrialRecord Trial(const std::string& problem, const std::string& algorithm, int trial,
                  std::vector<TracePoint> trace, std::int64_t evaluations, int dimension) {
  TrialRecord record;
  record.problem = problem;
  record.algorithm = algorithm;
  record.trial = trial;
  record.result.trace = std::move(trace);
  record.result.evaluations = evaluations;
  record.result.best_value =
      record.result.trace.empty() ? kInf : record.result.trace.back().best_value;
  record.result.best_point.assign(dimension, 0.0);
  return record;
}

// The folder of tests/results/anytime_data/crafted: p (dimension 2) with A (3 trials: one
// improves at its last evaluation, one stops at 60 of 100) and B (2 trials), q (dimension 1)
// with A only.
ResultFolder Crafted() {
  ResultFolder folder;
  folder.path = "crafted";
  folder.problems = {"p", "q"};
  folder.algorithms = {"A", "B"};
  folder.trials = {
      Trial("p", "A", 0, {{1, 10}, {10, 5}, {50, 1}}, 100, 2),
      Trial("p", "B", 0, {{2, 4}, {20, 3}}, 100, 2),
      Trial("p", "A", 1, {{1, 8}, {100, 2}}, 100, 2),
      Trial("p", "B", 1, {{5, 20}}, 100, 2),
      Trial("p", "A", 2, {{1, 9}}, 60, 2),
      Trial("q", "A", 0, {{1, 3}, {4, 0}}, 4, 1),
  };
  return folder;
}

AnytimeOptions Absolute(std::vector<double> targets) {
  AnytimeOptions options;
  options.targets.kind = TargetSpec::Kind::kAbsolute;
  options.targets.values = std::move(targets);
  options.bootstrap_samples = 200;
  return options;
}

TEST(BuildAnytime, ErtByHand) {
  const AnytimeReport report = BuildAnytime(Crafted(), Absolute({1, 0.5, 5, 2}));
  ASSERT_EQ(report.problems.size(), 2u);
  const AnytimeProblem& p = report.problems[0];
  EXPECT_EQ(p.label, "p");
  EXPECT_EQ(p.budget, 100);
  EXPECT_EQ(p.dimension, 2);
  EXPECT_EQ(p.reference_source, "best_found");
  EXPECT_DOUBLE_EQ(p.reference_value, 1);
  ASSERT_EQ(p.targets, (std::vector<double>{5, 2, 1, 0.5}));  // easiest first
  ASSERT_EQ(p.cells.size(), 2u);
  const AnytimeCell& a = p.cells[0];
  // Target 5: runtimes 10 and 100 (at the trial's last evaluation: a tie at the budget
  // counts), the third trial never: (10 + 100 + 60) / 2.
  EXPECT_EQ(a.ert[0].successes, 2);
  EXPECT_DOUBLE_EQ(a.ert[0].ert, 85);
  EXPECT_DOUBLE_EQ(a.ert[1].ert, (50 + 100 + 60) / 2.0);
  EXPECT_EQ(a.ert[2].successes, 1);
  EXPECT_DOUBLE_EQ(a.ert[2].ert, 210);
  EXPECT_EQ(a.ert[3].successes, 0);  // never reached
  EXPECT_EQ(a.ert[3].ert, kInf);
  EXPECT_EQ(a.ert[3].ci_low, kInf);
  EXPECT_DOUBLE_EQ(a.ert[3].evaluations, 260);
  const AnytimeCell& b = p.cells[1];
  EXPECT_DOUBLE_EQ(b.ert[0].ert, 102);
  EXPECT_EQ(b.ert[1].ert, kInf);
  for (const auto& e : a.ert) {
    if (e.successes == 0) continue;
    EXPECT_LE(e.ci_low, e.ert);
    EXPECT_GE(e.ci_high, e.ert);
  }
}

TEST(BuildAnytime, RuntimesPerTrialByHand) {
  const AnytimeReport report = BuildAnytime(Crafted(), Absolute({5, 2, 1, 0.5}));
  // A on p, targets 5, 2, 1, 0.5: trial 0 reaches 5 at 10, 2 and 1 at 50; trial 1 reaches 5
  // and 2 at 100; trial 2 none.
  using Runtimes = std::vector<std::vector<std::int64_t>>;
  EXPECT_EQ(report.problems[0].cells[0].runtimes,
            (Runtimes{{10, 50, 50, -1}, {100, 100, -1, -1}, {-1, -1, -1, -1}}));
  // B: trial 0 reaches 5 at 2 (value 4) and nothing below 3; trial 1 never reaches 5.
  EXPECT_EQ(report.problems[0].cells[1].runtimes,
            (Runtimes{{2, -1, -1, -1}, {-1, -1, -1, -1}}));
  const auto json = ToJson(report);
  EXPECT_EQ(json["problems"][0]["cells"][0]["runtimes"][1][0], 100);
}

TEST(BuildAnytime, EcdfAndAucByHand) {
  const AnytimeReport report = BuildAnytime(Crafted(), Absolute({5, 2, 1, 0.5}));
  const AnytimeCell& a = report.problems[0].cells[0];
  // Reached pairs of A on p: 10, 50, 50 (trial 0), 100, 100 (trial 1), of 12.
  double at99 = -1, at100 = -1, at10 = -1;
  for (const auto& point : a.ecdf) {
    if (point.budget == 10) at10 = point.fraction;
    if (point.budget == 100) at100 = point.fraction;
    if (point.budget < 100) at99 = point.fraction;
  }
  EXPECT_DOUBLE_EQ(at10, 1.0 / 12);
  EXPECT_DOUBLE_EQ(at99, 3.0 / 12);
  EXPECT_DOUBLE_EQ(at100, 5.0 / 12);
  EXPECT_EQ(a.ecdf.front().budget, 1);
  EXPECT_EQ(a.ecdf.back().budget, 100);
  // Each reached pair adds (log B - log r) / log B; trial 0: (0.5 + 2 (2 - log10 50) / 2) / 4.
  const double t0 = (0.5 + (2 - std::log10(50.0))) / 4;
  ASSERT_EQ(a.trial_auc.size(), 3u);
  EXPECT_NEAR(a.trial_auc[0], t0, 1e-15);
  EXPECT_DOUBLE_EQ(a.trial_auc[1], 0);
  EXPECT_DOUBLE_EQ(a.trial_auc[2], 0);
  EXPECT_NEAR(a.auc, t0 / 3, 1e-15);
  EXPECT_NEAR(report.problems[0].cells[1].auc, (2 - std::log10(2.0)) / 2 / 4 / 2, 1e-15);

  // Aggregated on evaluations / dimension from 1/2 to 100/2: A over p and q, B over p only.
  EXPECT_DOUBLE_EQ(report.budget_per_dimension_low, 0.5);
  EXPECT_DOUBLE_EQ(report.budget_per_dimension_high, 50);
  ASSERT_EQ(report.aggregated.size(), 2u);
  const AggregatedEcdf& first = report.aggregated[0];
  EXPECT_EQ(first.algorithm, "A");
  EXPECT_EQ(first.rank, 1);
  EXPECT_EQ(first.problems, 2);
  const double l50 = std::log10(50.0);
  const double on_p = ((l50 - std::log10(5.0)) + 2 * (l50 - std::log10(25.0))) / 2 / 12;
  const double on_q = (l50 + 3 * (l50 - std::log10(4.0))) / 2 / 4;
  EXPECT_NEAR(first.auc, (on_p + on_q) / 2, 1e-15);
  EXPECT_EQ(report.aggregated[1].algorithm, "B");
  EXPECT_EQ(report.aggregated[1].problems, 1);
  EXPECT_NEAR(report.aggregated[1].auc, l50 / 2 / 8, 1e-15);
  EXPECT_DOUBLE_EQ(first.ecdf.back().fraction, (5.0 / 12 + 1.0) / 2);
}

TEST(BuildAnytime, FixedBudgetByHand) {
  const AnytimeReport report = BuildAnytime(Crafted(), Absolute({5}));
  const AnytimeCell& a = report.problems[0].cells[0];
  ASSERT_EQ(a.fixed_budget.size(), 3u);
  EXPECT_EQ(a.fixed_budget[0].evaluations, 1);  // 1% of 100
  EXPECT_DOUBLE_EQ(a.fixed_budget[0].median, 9);
  EXPECT_DOUBLE_EQ(a.fixed_budget[1].median, 8);  // at 10: 5, 8, 9
  EXPECT_DOUBLE_EQ(a.fixed_budget[1].q1, 6.5);
  EXPECT_DOUBLE_EQ(a.fixed_budget[2].median, 2);  // at 100: 1, 2, 9
  EXPECT_DOUBLE_EQ(a.fixed_budget[2].q3, 5.5);
  const AnytimeCell& b = report.problems[0].cells[1];
  EXPECT_EQ(b.fixed_budget[0].median, kInf);  // no trace point by evaluation 1
}

TEST(BuildAnytime, RelativeTargetsFromTheReference) {
  ResultFolder folder = Crafted();
  folder.best_known["p"] = 0.5;
  const AnytimeReport report = BuildAnytime(folder);
  const AnytimeProblem& p = report.problems[0];
  EXPECT_EQ(p.reference_source, "best_known");
  ASSERT_EQ(p.targets.size(), 51u);
  EXPECT_DOUBLE_EQ(p.targets.front(), 0.5 + 10 * 0.5);
  EXPECT_DOUBLE_EQ(p.targets.back(), 0.5 + 1e-4 * 0.5);
  EXPECT_DOUBLE_EQ(p.cells[0].ert.front().delta, 10);
  // q's reference is 0 (its best found): the deltas are absolute precisions, as COCO's.
  EXPECT_DOUBLE_EQ(report.problems[1].targets.back(), 1e-4);
  EXPECT_EQ(report.problems[1].cells[0].ert.back().successes, 1);
}

TEST(BuildAnytime, BootstrapIsSeededAndCollapsesOnEqualTrials) {
  ResultFolder folder;
  folder.path = "same";
  folder.problems = {"p"};
  folder.algorithms = {"A"};
  for (int t = 0; t < 5; ++t) folder.trials.push_back(Trial("p", "A", t, {{1, 3}, {7, 1}}, 10, 1));
  folder.trials.push_back(Trial("p", "A", 5, {{1, 3}}, 10, 1));
  const auto options = Absolute({1});
  const AnytimeReport one = BuildAnytime(folder, options);
  const AnytimeReport two = BuildAnytime(folder, options);
  const TargetErt& e = one.problems[0].cells[0].ert[0];
  EXPECT_DOUBLE_EQ(e.ert, (5 * 7 + 10) / 5.0);
  EXPECT_EQ(e.ci_low, two.problems[0].cells[0].ert[0].ci_low);
  EXPECT_EQ(e.ci_high, two.problems[0].cells[0].ert[0].ci_high);
  EXPECT_LT(e.ci_low, e.ert);  // resamples with fewer failures are faster
  EXPECT_GT(e.ci_high, e.ert);
  EXPECT_GE(e.ci_low, 7);

  folder.trials.pop_back();
  const AnytimeReport without_failure = BuildAnytime(folder, options);
  const TargetErt& all = without_failure.problems[0].cells[0].ert[0];
  EXPECT_DOUBLE_EQ(all.ci_low, 7);
  EXPECT_DOUBLE_EQ(all.ci_high, 7);
}

// ERT's bootstrap, ECDF and AUCs as they are defined, pair by pair and pick by pick, for the
// folder of one cell: the report adds per kind of trial and must give the same numbers, bit for
// bit, with evaluations small (exact integer sums) and large (n E beyond 2^53: sums in double).
struct Definition {
  std::vector<double> ert, ci_low, ci_high, ecdf;
  double auc = 0;
};

Definition ByDefinition(const std::vector<TrialRecord>& trials, const std::vector<double>& targets,
                        const std::vector<double>& grid, const AnytimeOptions& options) {
  const std::size_t n = trials.size(), k_count = targets.size();
  std::vector<std::vector<double>> spent(n, std::vector<double>(k_count));
  std::vector<std::vector<bool>> hit(n, std::vector<bool>(k_count));
  std::vector<std::int64_t> reached;
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t k = 0; k < k_count; ++k) {
      spent[t][k] = static_cast<double>(trials[t].result.evaluations);
      for (const auto& point : trials[t].result.trace) {
        if (point.best_value <= targets[k]) {
          spent[t][k] = static_cast<double>(point.evaluations);
          hit[t][k] = true;
          reached.push_back(point.evaluations);
          break;
        }
      }
    }
  }
  Definition d;
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a of "p", 0xff, "A", 0xff
  for (const char c : std::string("p\xff" "A\xff")) {
    hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  Rng rng(options.bootstrap_seed ^ hash);
  std::vector<std::vector<double>> resampled(k_count);
  std::vector<std::size_t> pick(n);
  for (int b = 0; b < options.bootstrap_samples; ++b) {
    for (auto& i : pick) i = static_cast<std::size_t>(rng.UniformInt(n));
    for (std::size_t k = 0; k < k_count; ++k) {
      double sum = 0;
      int successes = 0;
      for (const std::size_t i : pick) {
        sum += spent[i][k];
        successes += hit[i][k] ? 1 : 0;
      }
      resampled[k].push_back(successes > 0 ? sum / successes : kInf);
    }
  }
  const double tail = (1 - options.confidence) / 2;
  for (std::size_t k = 0; k < k_count; ++k) {
    double sum = 0;
    int successes = 0;
    for (std::size_t t = 0; t < n; ++t) {
      sum += spent[t][k];
      successes += hit[t][k] ? 1 : 0;
    }
    d.ert.push_back(successes > 0 ? sum / successes : kInf);
    d.ci_low.push_back(Quantile(resampled[k], tail));
    d.ci_high.push_back(Quantile(resampled[k], 1 - tail));
  }
  std::sort(reached.begin(), reached.end());
  for (const double b : grid) {
    const auto count = std::count_if(reached.begin(), reached.end(),
                                     [&](std::int64_t r) { return static_cast<double>(r) <= b; });
    d.ecdf.push_back(static_cast<double>(count) / static_cast<double>(n * k_count));
  }
  return d;
}

TEST(BuildAnytime, PerKindSumsAreThePickByPickDefinition) {
  for (const std::int64_t scale : {std::int64_t{1}, (std::int64_t{1} << 46) + 12345}) {
    ResultFolder folder;
    folder.path = "kinds";
    folder.problems = {"p"};
    folder.algorithms = {"A"};
    Rng draws(scale);
    for (int t = 0; t < 300; ++t) {
      // Traces of 0 to 4 improvements in a few patterns, so that kinds repeat and differ.
      std::vector<TracePoint> trace;
      std::int64_t e = 0;
      double f = 10;
      const int points = static_cast<int>(draws.UniformInt(5));
      for (int i = 0; i < points; ++i) {
        e += static_cast<std::int64_t>(1 + draws.UniformInt(3)) * scale;
        f -= static_cast<double>(1 + draws.UniformInt(4));
        trace.push_back({e, f});
      }
      const std::int64_t evaluations = (20 + static_cast<std::int64_t>(draws.UniformInt(2))) * scale;
      folder.trials.push_back(Trial("p", "A", t, std::move(trace), evaluations, 1));
    }
    AnytimeOptions options = Absolute({9, 7.5, 6, 4, 2, 1});
    options.bootstrap_samples = 300;
    const AnytimeReport report = BuildAnytime(folder, options);
    const AnytimeProblem& p = report.problems.at(0);
    std::vector<double> grid;
    for (const auto& point : p.cells.at(0).ecdf) grid.push_back(point.budget);
    const Definition d = ByDefinition(folder.trials, p.targets, grid, options);
    const AnytimeCell& cell = p.cells[0];
    ASSERT_EQ(cell.ert.size(), d.ert.size());
    for (std::size_t k = 0; k < d.ert.size(); ++k) {
      EXPECT_EQ(cell.ert[k].ert, d.ert[k]) << "scale " << scale << " target " << k;
      EXPECT_EQ(cell.ert[k].ci_low, d.ci_low[k]) << "scale " << scale << " target " << k;
      EXPECT_EQ(cell.ert[k].ci_high, d.ci_high[k]) << "scale " << scale << " target " << k;
    }
    EXPECT_LT(cell.ert[2].ci_low, cell.ert[2].ci_high);  // a real interval, not a collapse
    ASSERT_EQ(cell.ecdf.size(), d.ecdf.size());
    for (std::size_t i = 0; i < d.ecdf.size(); ++i) EXPECT_EQ(cell.ecdf[i].fraction, d.ecdf[i]);
    EXPECT_EQ(cell.trial_auc, TrialAucs([&] {
                std::vector<const TrialRecord*> trials;
                for (const auto& r : folder.trials) trials.push_back(&r);
                return trials;
              }(), p.targets, p.budget));
  }
}

TEST(BuildAnytime, RefusesAFolderWithoutTraces) {
  ResultFolder folder = Crafted();
  for (auto& record : folder.trials) record.result.trace.clear();
  try {
    BuildAnytime(folder);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("crafted/trials.jsonl: no trial has a trace (field trace)"),
        std::string::npos)
        << e.what();
  }
}

TEST(Targets, ParsesListsAndRanges) {
  const TargetSpec list = ParseTargets("rel:1, 0.1,1e-3");
  EXPECT_EQ(list.kind, TargetSpec::Kind::kRelative);
  EXPECT_EQ(list.values, (std::vector<double>{1, 0.1, 1e-3}));
  const TargetSpec abs = ParseTargets("abs:170,-2.5");
  EXPECT_EQ(abs.kind, TargetSpec::Kind::kAbsolute);
  EXPECT_EQ(abs.values, (std::vector<double>{170, -2.5}));
  const TargetSpec range = ParseTargets("rel:10..1e-4:51");
  ASSERT_EQ(range.values.size(), 51u);
  const TargetSpec defaults = DefaultTargets();
  for (std::size_t i = 0; i < 51; ++i)
    EXPECT_NEAR(range.values[i], defaults.values[i], 1e-13 * defaults.values[i]);
  EXPECT_DOUBLE_EQ(defaults.values[10], 1);
  EXPECT_DOUBLE_EQ(defaults.values.back(), 1e-4);
}

// COCO's bbob ECDF targets, cocopp testbedsettings.py: pprldmany_target_values =
// 10 ** np.arange(2, -8.2, -0.2). Golden values from numpy's rule (arange fills start + i *
// (second - start)), python3: [math.pow(10, 2 + i * ((2 - 0.2) - 2)) for i in range(51)];
// they differ from 10^(2 - 0.2 i) by at most a relative 8.3e-15.
TEST(Targets, BbobIsCocosEcdfTargetRange) {
  const TargetSpec bbob = ParseTargets("bbob");
  EXPECT_EQ(bbob.kind, TargetSpec::Kind::kRelative);
  ASSERT_EQ(bbob.values.size(), 51u);
  const double step = (2 - 0.2) - 2;
  for (std::size_t i = 0; i < 51; ++i) {
    const double numpy = std::pow(10.0, 2 + static_cast<double>(i) * step);
    EXPECT_NEAR(bbob.values[i], numpy, 1e-14 * numpy) << i;
  }
  EXPECT_EQ(bbob.values.front(), 100);
  EXPECT_EQ(bbob.values[10], 1);
  EXPECT_EQ(bbob.values[35], 1e-5);
  EXPECT_EQ(bbob.values.back(), 1e-8);
  EXPECT_EQ(bbob.values, BbobTargets().values);
  // On a problem with f_ref = 0 they are COCO's f_opt + delta: the deltas themselves.
  EXPECT_EQ(AbsoluteTargets(bbob, 0.0), bbob.values);
  // The same range written out.
  const TargetSpec range = ParseTargets("rel:100..1e-8:51");
  for (std::size_t i = 0; i < 51; ++i) {
    EXPECT_NEAR(range.values[i], bbob.values[i], 1e-13 * bbob.values[i]) << i;
  }
}

TEST(Targets, RefusesEmptyNonFiniteAndMalformed) {
  for (const char* text :
       {"rel:", "abs:", "rel:1,inf", "abs:nan", "rel:-1", "rel:0", "1,2", "rel:1,x", "rel:10..1e-4",
        "rel:10..0:5", "rel:10..1:1", "rel:1..2:2.5", "BBOB", "bbob:", "rel:bbob"}) {
    EXPECT_THROW(ParseTargets(text), InputError) << text;
  }
  AnytimeOptions options;
  options.targets.values.clear();
  EXPECT_THROW(BuildAnytime(Crafted(), options), InputError);
  options.targets.values = {std::numeric_limits<double>::infinity()};
  EXPECT_THROW(BuildAnytime(Crafted(), options), InputError);
}

TEST(TrialAucs, MatchTheReportsOwn) {
  const ResultFolder folder = Crafted();
  const AnytimeReport report = BuildAnytime(folder, Absolute({5, 2, 1, 0.5}));
  std::vector<const TrialRecord*> trials = {&folder.trials[0], &folder.trials[2],
                                            &folder.trials[4]};
  EXPECT_EQ(TrialAucs(trials, {0.5, 1, 2, 5}, 100), report.problems[0].cells[0].trial_auc);
}

TEST(AnytimeOutput, StatesTheReferenceAndWritesEveryTable) {
  const AnytimeReport report = BuildAnytime(Crafted());
  const std::string markdown = FormatAnytimeMarkdown(report);
  EXPECT_NE(markdown.find("f_ref = 1 (the best value found in this folder: no best-known value)"),
            std::string::npos);
  EXPECT_NE(markdown.find("1000 resamples"), std::string::npos);
  EXPECT_NE(markdown.find("| 1 | A | 2 |"), std::string::npos);
  const std::string csv = FormatAnytimeCsvRows(report);
  EXPECT_NE(csv.find("p,A,ert[delta=10],"), std::string::npos);
  EXPECT_NE(csv.find("p,A,ert_successes[delta=0.0001],1\n"), std::string::npos);  // f_ref + 1e-4
  EXPECT_NE(csv.find("p,B,ert_successes[delta=0.0001],0\n"), std::string::npos);
  EXPECT_NE(csv.find("all,A,ecdf_auc_rank,1\n"), std::string::npos);
  const nlohmann::json json = ToJson(report);
  EXPECT_EQ(json["problems"][0]["cells"][0]["ert"].size(), 51u);
  EXPECT_TRUE(json["problems"][0]["cells"][1]["ert"][50]["ert"].is_null());  // +inf
  EXPECT_EQ(json["bootstrap"]["samples"], 1000);
}

}  // namespace
}  // namespace trajbench
