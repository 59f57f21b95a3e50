#include "trajbench/results/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "format.h"
#include "reference_gap.h"
#include "text_files.h"
#include "trajbench/core/detail/enum_names.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

using detail::CsvField;
using detail::CsvNumber;
using detail::JsonNumber;
using detail::Number;
using detail::Probability;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A message inside a Markdown code span: on one line, its backticks as quotes.
std::string MarkdownCode(std::string text) {
  for (char& c : text) {
    if (c == '`') c = '\'';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

std::vector<double> BestValues(const std::vector<const TrialRecord*>& trials) {
  std::vector<double> values;
  for (const auto* record : trials) values.push_back(record->result.best_value);
  return values;
}

ProblemReport BuildProblem(const ResultFolder& folder, const TrialsByCell& cells,
                           const std::string& label, const ReportOptions& options) {
  ProblemReport problem;
  problem.label = label;
  std::vector<std::vector<double>> samples;
  for (const auto& algorithm : folder.algorithms) {
    const auto& trials = cells.Of(label, algorithm);
    if (trials.empty()) continue;
    samples.push_back(BestValues(trials));
    CellReport cell;
    cell.algorithm = algorithm;
    cell.values = Describe(samples.back());
    cell.final_values = samples.back();
    double evaluations = 0, seconds = 0;
    for (const auto* record : trials) {
      if (record->result.termination == Termination::kFailed) {
        ++cell.failed;
        KeepFailureMessage(cell.failure_messages, record->result.message);
      }
      cell.feasible += record->feasible ? 1 : 0;
      evaluations += static_cast<double>(record->result.evaluations);
      seconds += record->result.wall_seconds;
    }
    const double n = static_cast<double>(trials.size());
    cell.feasibility_rate = cell.feasible / n;
    cell.mean_evaluations = evaluations / n;
    cell.mean_seconds = seconds / n;
    problem.cells.push_back(cell);
  }
  const SuccessCriterion success(ReferenceOf(folder, label), options.success);
  problem.reference_value = success.reference.value;
  problem.reference_source = success.reference.source;
  problem.reference = success.reference.bracket;
  problem.below_ub = success.reference.below_ub;
  problem.reference_refused = success.reference.refused;
  for (std::size_t i = 0; i < problem.cells.size(); ++i) {
    auto& cell = problem.cells[i];
    for (double v : samples[i]) cell.successes += success.Succeeds(v) ? 1 : 0;
    cell.success_rate = static_cast<double>(cell.successes) / cell.values.n;
    cell.gap_median = success.reference.GapOf(cell.values.median);
    cell.gap_best = success.reference.GapOf(cell.values.min);
  }
  if (problem.cells.empty()) return problem;

  // The best algorithm: lowest median, then lowest mean, then the first listed.
  std::size_t best = 0;
  for (std::size_t i = 1; i < problem.cells.size(); ++i) {
    const auto& a = problem.cells[i].values;
    const auto& b = problem.cells[best].values;
    if (a.median < b.median || (a.median == b.median && a.mean < b.mean)) best = i;
  }
  problem.best_algorithm = problem.cells[best].algorithm;

  std::vector<double> p_values;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (std::size_t j = i + 1; j < samples.size(); ++j) {
      PairComparison pair;
      pair.first = problem.cells[i].algorithm;
      pair.second = problem.cells[j].algorithm;
      pair.test = MannWhitneyU(samples[i], samples[j]);
      pair.effect = VarghaDelaneyA12(samples[i], samples[j]);
      p_values.push_back(pair.test.p_value);
      pairs.emplace_back(i, j);
      problem.comparisons.push_back(pair);
    }
  }
  const auto adjusted = HolmAdjust(p_values);
  for (std::size_t k = 0; k < adjusted.size(); ++k) problem.comparisons[k].p_holm = adjusted[k];
  for (std::size_t i = 0; i < problem.cells.size(); ++i) {
    auto& cell = problem.cells[i];
    if (i == best) {
      cell.versus_best = VersusBest::kBest;
      continue;
    }
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [a, b] = pairs[k];
      if (!((a == i && b == best) || (a == best && b == i))) continue;
      const double a12_of_cell =
          a == i ? problem.comparisons[k].effect.a12 : 1.0 - problem.comparisons[k].effect.a12;
      cell.versus_best = problem.comparisons[k].p_holm < options.alpha && a12_of_cell > 0.5
                             ? VersusBest::kWorse
                             : VersusBest::kNotSignificant;
    }
  }
  return problem;
}

// Where the reference value comes from, for report.md.
std::string ReferenceText(const ProblemReport& problem) {
  switch (problem.reference_source) {
    case ReferenceSource::kReference:
      return problem.below_ub ? "a trial below the UB of the problem's certified reference (a new "
                                "best-known point)"
                              : "the UB of the problem's certified reference";
    case ReferenceSource::kBestKnown:
      return "the problem's best-known value";
    case ReferenceSource::kBestFound:
      break;
  }
  return "the best value found in these trials";
}

void BuildAcross(Report& report) {
  if (report.problems.size() < 2) {
    report.across_note = "one problem only: no comparison across problems";
    return;
  }
  // Algorithms present on every problem.
  std::vector<std::string> algorithms;
  for (const auto& cell : report.problems.front().cells) {
    const bool everywhere =
        std::all_of(report.problems.begin(), report.problems.end(), [&](const ProblemReport& p) {
          return std::any_of(p.cells.begin(), p.cells.end(),
                             [&](const CellReport& c) { return c.algorithm == cell.algorithm; });
        });
    if (everywhere) algorithms.push_back(cell.algorithm);
  }
  if (algorithms.size() < 2) {
    report.across_note = "fewer than two algorithms ran on every problem";
    return;
  }
  Eigen::MatrixXd medians(report.problems.size(), algorithms.size());
  for (std::size_t p = 0; p < report.problems.size(); ++p) {
    for (std::size_t a = 0; a < algorithms.size(); ++a) {
      for (const auto& cell : report.problems[p].cells) {
        if (cell.algorithm == algorithms[a]) medians(p, a) = cell.values.median;
      }
    }
  }
  AcrossProblemsReport across;
  across.algorithms = algorithms;
  across.friedman = FriedmanTest(medians);
  across.alpha = report.options.alpha == 0.10 ? 0.10 : 0.05;
  if (algorithms.size() <= 20) {
    across.critical_difference =
        NemenyiCriticalDifference(static_cast<int>(algorithms.size()),
                                  static_cast<int>(report.problems.size()), across.alpha);
  } else {
    across.critical_difference = std::numeric_limits<double>::quiet_NaN();
    report.across_note = "more than 20 algorithms: no Nemenyi critical difference";
  }
  report.across = across;
}

}  // namespace

constexpr auto kVersusNames = detail::EnumNames<VersusBest>("best", "not_significant", "worse");

std::string_view ToString(VersusBest versus) { return kVersusNames.NameOf(versus); }

void KeepFailureMessage(std::vector<std::string>& messages, const std::string& message) {
  if (messages.size() < kFailureMessagesShown &&
      std::find(messages.begin(), messages.end(), message) == messages.end()) {
    messages.push_back(message);
  }
}

Report BuildReport(const ResultFolder& folder, const ReportOptions& options) {
  if (folder.trials.empty()) {
    throw InputError(fmt::format("{}: no finished trial to report on", folder.path.string()));
  }
  options.success.Validate();
  Report report;
  report.name = folder.info.spec_name;
  report.folder = folder.path.string();
  report.trials = static_cast<int>(folder.trials.size());
  report.expected_trials = folder.expected_trials();
  report.partial = DescribeMissing(folder);
  report.options = options;
  const TrialsByCell cells(folder);
  for (const auto& label : folder.problems) {
    ProblemReport problem = BuildProblem(folder, cells, label, options);
    if (!problem.cells.empty()) report.problems.push_back(std::move(problem));
  }
  BuildAcross(report);
  report.convergence = BuildConvergence(folder);
  if (options.anytime) {
    // A folder whose every trial failed before its first improvement has no trace at all: the
    // report then says so instead of refusing the folder, so that its failures can be read.
    const bool all_failed_without_trace =
        std::all_of(folder.trials.begin(), folder.trials.end(), [](const TrialRecord& r) {
          return r.result.termination == Termination::kFailed && r.result.trace.empty();
        });
    const bool no_trace =
        std::all_of(folder.trials.begin(), folder.trials.end(),
                    [](const TrialRecord& r) { return r.result.trace.empty(); });
    if (all_failed_without_trace) {
      report.anytime_note =
          "No anytime analysis: every trial failed before its first evaluation (no trace).";
    } else if (no_trace) {
      // A folder written without traces still has its final values to report.
      report.anytime_note =
          "No anytime analysis: no trial has a trace (field trace), which ERT, the ECDFs and the "
          "fixed-budget values are computed from.";
    } else {
      report.anytime = BuildAnytime(folder, *options.anytime);
    }
  }
  return report;
}

std::string FormatMarkdown(const Report& report) {
  std::string out =
      fmt::format("# trajbench report: {}\n\n", report.name.empty() ? "experiment" : report.name);
  out += fmt::format(
      "{} trials from `{}`. A trial succeeds within max({:g} x |reference|, {:g}) of the "
      "problem's reference value. Marks compare each algorithm with the problem's best (lowest "
      "median) by a two-sided Mann-Whitney U test, Holm-adjusted over the problem's pairs, at "
      "alpha = {:g}.\n",
      report.trials, report.folder, report.options.success.relative,
      report.options.success.absolute, report.options.alpha);
  if (!report.partial.empty()) {
    out += fmt::format("\n**Incomplete**: {} (`trajbench run --resume` finishes it).\n",
                       report.partial);
  }
  for (const auto& problem : report.problems) {
    out += fmt::format("\n## {}\n\nReference value {} ({}).\n\n", problem.label,
                       Number(problem.reference_value), ReferenceText(problem));
    out +=
        "| algorithm | n | mean | std | median | q1 | q3 | best | worst | feasible | success | "
        "evaluations | seconds | vs best |\n";
    out += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    double min_mean = kInfinity, min_median = kInfinity, min_best = kInfinity;
    for (const auto& cell : problem.cells) {
      min_mean = std::min(min_mean, cell.values.mean);
      min_median = std::min(min_median, cell.values.median);
      min_best = std::min(min_best, cell.values.min);
    }
    const auto bold = [](double value, double best) {
      return value == best ? "**" + Number(value) + "**" : Number(value);
    };
    for (const auto& cell : problem.cells) {
      const auto& v = cell.values;
      const char* mark = cell.versus_best == VersusBest::kBest    ? "best"
                         : cell.versus_best == VersusBest::kWorse ? "worse"
                                                                  : "≈";
      out += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.0f}% | {:.0f}% | {:.0f} | "
          "{:.3f} | {} |\n",
          cell.failed ? fmt::format("{} ⚠ {} failed", cell.algorithm, cell.failed)
                      : cell.algorithm,
          v.n, bold(v.mean, min_mean), Number(v.stddev), bold(v.median, min_median),
          Number(v.q1), Number(v.q3), bold(v.min, min_best), Number(v.max),
          100 * cell.feasibility_rate, 100 * cell.success_rate, cell.mean_evaluations,
          cell.mean_seconds, mark);
    }
    for (const auto& cell : problem.cells) {
      if (cell.failed == 0) continue;
      out += fmt::format("\n**Failed trials: {} of {} of {}** (in the statistics with their best "
                         "value before failing, +inf without one). First messages:\n",
                         cell.failed, cell.values.n, cell.algorithm);
      for (const auto& message : cell.failure_messages) {
        out += fmt::format("- `{}`\n", MarkdownCode(message));
      }
    }
    if (!problem.comparisons.empty()) {
      out += "\n| A | B | U | p | p (Holm) | A12 | effect |\n|---|---|---:|---:|---:|---:|---|\n";
      for (const auto& pair : problem.comparisons) {
        out += fmt::format("| {} | {} | {:g} | {} | {}{} | {:.3f} | {} |\n", pair.first,
                           pair.second, pair.test.u, Probability(pair.test.p_value),
                           Probability(pair.p_holm), pair.p_holm < report.options.alpha ? " *" : "",
                           pair.effect.a12, ToString(pair.effect.magnitude));
      }
    }
  }
  out += "\n## Across problems\n\n";
  if (report.across) {
    const auto& a = *report.across;
    out += fmt::format(
        "Friedman test over {} problems on the median final values (rank 1 = "
        "best).\n\n| algorithm | mean rank |\n|---|---:|\n",
        a.friedman.blocks);
    std::vector<std::size_t> order(a.algorithms.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return a.friedman.mean_ranks[x] < a.friedman.mean_ranks[y];
    });
    for (std::size_t i : order) {
      out += fmt::format("| {} | {:.3f} |\n", a.algorithms[i], a.friedman.mean_ranks[i]);
    }
    // F is undefined when every problem ranks the algorithms alike (chi2 = N (k - 1)).
    const std::string iman_davenport =
        std::isnan(a.friedman.iman_davenport_f)
            ? std::string("Iman-Davenport F undefined (every problem ranks the algorithms alike)")
            : fmt::format("Iman-Davenport F = {:.4f}, p = {}", a.friedman.iman_davenport_f,
                          Probability(a.friedman.iman_davenport_p_value));
    out += fmt::format(
        "\nFriedman chi2 = {:.4f}, p = {}; {}; Nemenyi critical difference (alpha {:g}) = "
        "{:.3f}.\n",
        a.friedman.chi_square, Probability(a.friedman.p_value), iman_davenport, a.alpha,
        a.critical_difference);
    std::vector<std::string> different;
    for (std::size_t i = 0; i < a.algorithms.size(); ++i) {
      for (std::size_t j = i + 1; j < a.algorithms.size(); ++j) {
        if (std::fabs(a.friedman.mean_ranks[i] - a.friedman.mean_ranks[j]) >= a.critical_difference)
          different.push_back(a.algorithms[i] + " vs " + a.algorithms[j]);
      }
    }
    out += different.empty()
               ? "No pair of algorithms differs by the critical difference.\n"
               : fmt::format("Pairs that differ by at least the critical difference: {}.\n",
                             fmt::join(different, ", "));
  }
  if (!report.across_note.empty()) out += report.across_note + ".\n";
  out +=
      "\n### Legend\n\n"
      "- **bold**: the lowest mean, median or best value of the problem.\n"
      "- vs best: `best` has the lowest median; `≈` is not significantly different from it; "
      "`worse` is significantly worse (Holm-adjusted p < alpha).\n"
      "- `*`: Holm-adjusted p < alpha. A12 is the Vargha-Delaney effect size of A against B: "
      "above 0.5, A tends to the larger (worse) costs; effect labels after Vargha and Delaney "
      "(2000).\n"
      "- feasible: trials whose best point meets the problem's constraints; success: trials "
      "within the tolerance of the reference value.\n";
  if (std::any_of(report.problems.begin(), report.problems.end(), [](const ProblemReport& p) {
        return std::any_of(p.cells.begin(), p.cells.end(),
                           [](const CellReport& c) { return c.failed > 0; });
      })) {
    out +=
        "- ⚠ k failed: k of the cell's trials ended as failed; they are included in every "
        "statistic with the best value they reached before failing (+inf, the worst, when they "
        "evaluated no point).\n";
  }
  if (report.anytime) out += FormatAnytimeMarkdown(*report.anytime);
  if (!report.anytime_note.empty()) out += "\n" + report.anytime_note + "\n";
  return out + detail::FormatReferenceGapsMarkdown(report);
}

namespace {

// A cell's numbers that summary.csv and report.json both carry besides its sample's
// (kDescriptiveFields), by their name in both files.
constexpr std::pair<const char*, double CellReport::*> kCellRates[] = {
    {"feasibility_rate", &CellReport::feasibility_rate},
    {"success_rate", &CellReport::success_rate},
    {"mean_evaluations", &CellReport::mean_evaluations},
    {"mean_seconds", &CellReport::mean_seconds}};

// ... and its gap to the certified optimum, (f - UB) / |UB| (NaN without a reference).
constexpr std::pair<const char*, double CellReport::*> kCellGaps[] = {
    {"gap_median", &CellReport::gap_median}, {"gap_best", &CellReport::gap_best}};

}  // namespace

std::string FormatCsv(const Report& report) {
  std::string out = "problem,algorithm,statistic,value\n";
  for (const auto& problem : report.problems) {
    for (const auto& cell : problem.cells) {
      const auto row = [&](const char* statistic, double value) {
        out += fmt::format("{},{},{},{}\n", CsvField(problem.label), CsvField(cell.algorithm),
                           statistic, CsvNumber(value));
      };
      row("n", cell.values.n);
      row("failed", cell.failed);
      for (const auto& [statistic, field] : detail::kDescriptiveFields)
        row(statistic, cell.values.*field);
      for (const auto& [statistic, field] : kCellRates) row(statistic, cell.*field);
      if (problem.reference) {
        row("reference_lb", problem.reference->lb);
        row("reference_ub", problem.reference->ub);
        for (const auto& [statistic, field] : kCellGaps) row(statistic, cell.*field);
      }
    }
  }
  if (report.anytime) out += FormatAnytimeCsvRows(*report.anytime);
  return out;
}

nlohmann::json ToJson(const Report& report) {
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& problem : report.problems) {
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& cell : problem.cells) {
      nlohmann::json json = detail::ToJson(cell.values);  // n, mean, ..., max
      for (const auto& [name, field] : kCellRates) json[name] = cell.*field;
      for (const auto& [name, field] : kCellGaps) json[name] = JsonNumber(cell.*field);
      json.update({{"algorithm", cell.algorithm},
                   {"feasible", cell.feasible},
                   {"successes", cell.successes},
                   {"failed", cell.failed},
                   {"failure_messages", cell.failure_messages},
                   {"versus_best", std::string(ToString(cell.versus_best))}});
      nlohmann::json finals = nlohmann::json::array();
      for (const double value : cell.final_values) finals.push_back(JsonNumber(value));
      json["final_values"] = std::move(finals);
      cells.push_back(std::move(json));
    }
    nlohmann::json comparisons = nlohmann::json::array();
    for (const auto& pair : problem.comparisons) {
      comparisons.push_back({{"first", pair.first},
                             {"second", pair.second},
                             {"u", pair.test.u},
                             {"p_value", pair.test.p_value},
                             {"p_holm", pair.p_holm},
                             {"method", std::string(ToString(pair.test.method))},
                             {"a12", pair.effect.a12},
                             {"magnitude", std::string(ToString(pair.effect.magnitude))}});
    }
    problems.push_back({{"label", problem.label},
                        {"reference_value", JsonNumber(problem.reference_value)},
                        {"reference_source", std::string(ToString(problem.reference_source))},
                        {"reference", problem.reference ? ToJson(*problem.reference)
                                                        : nlohmann::json(nullptr)},
                        {"new_best_known",
                         problem.below_ub
                             ? nlohmann::json{{"value", problem.below_ub->value},
                                              {"folder", problem.below_ub->folder},
                                              {"algorithm", problem.below_ub->algorithm},
                                              {"trial", problem.below_ub->trial}}
                             : nlohmann::json(nullptr)},
                        {"reference_refused", problem.reference_refused.empty()
                                                  ? nlohmann::json(nullptr)
                                                  : nlohmann::json(problem.reference_refused)},
                        {"best_algorithm", problem.best_algorithm},
                        {"cells", cells},
                        {"comparisons", comparisons}});
  }
  nlohmann::json across = nullptr;
  if (report.across) {
    const auto& a = *report.across;
    across = {{"algorithms", a.algorithms},
              {"blocks", a.friedman.blocks},
              {"mean_ranks", a.friedman.mean_ranks},
              {"chi_square", a.friedman.chi_square},
              {"p_value", a.friedman.p_value},
              {"iman_davenport_f", JsonNumber(a.friedman.iman_davenport_f)},
              {"iman_davenport_p_value", JsonNumber(a.friedman.iman_davenport_p_value)},
              {"critical_difference", JsonNumber(a.critical_difference)},
              {"alpha", a.alpha}};
  }
  nlohmann::json convergence = nlohmann::json::array();
  for (const auto& curve : report.convergence) {
    const auto numbers = [](const std::vector<double>& values) {
      nlohmann::json json = nlohmann::json::array();
      for (const double value : values) json.push_back(JsonNumber(value));
      return json;
    };
    convergence.push_back({{"problem", curve.problem},
                           {"algorithm", curve.algorithm},
                           {"trials", curve.trials},
                           {"evaluations", curve.evaluations},
                           {"median", numbers(curve.median)},
                           {"q1", numbers(curve.q1)},
                           {"q3", numbers(curve.q3)}});
  }
  return {{"name", report.name},
          {"folder", report.folder},
          {"trials", report.trials},
          {"expected_trials", report.expected_trials},
          {"partial", report.partial},
          {"options",
           {{"success_relative", report.options.success.relative},
            {"success_absolute", report.options.success.absolute},
            {"alpha", report.options.alpha}}},
          {"problems", problems},
          {"across", across},
          {"across_note", report.across_note},
          {"convergence", convergence},
          {"anytime", report.anytime ? ToJson(*report.anytime) : nlohmann::json(nullptr)},
          {"anytime_note", report.anytime_note}};
}

std::string FormatTerminalTable(const Report& report) {
  std::size_t problem_width = 7, algorithm_width = 9;
  for (const auto& problem : report.problems) {
    problem_width = std::max(problem_width, problem.label.size());
    for (const auto& cell : problem.cells)
      algorithm_width = std::max(algorithm_width, cell.algorithm.size());
  }
  std::string out = fmt::format(
      "{:<{}}  {:<{}}  {:>3}  {:>12}  {:>10}  {:>12}  {:>12}  {:>8}  {:>8}  {:>10}  {:>8}  {}\n",
      "problem", problem_width, "algorithm", algorithm_width, "n", "mean", "std", "median", "best",
      "feasible", "success", "evals", "seconds", "vs best");
  for (const auto& problem : report.problems) {
    for (const auto& c : problem.cells) {
      out += fmt::format(
          "{:<{}}  {:<{}}  {:>3}  {:>12}  {:>10}  {:>12}  {:>12}  {:>7.0f}%  {:>7.0f}%  {:>10.0f}  "
          "{:>8.3f}  {}\n",
          problem.label, problem_width, c.algorithm, algorithm_width, c.values.n,
          Number(c.values.mean), Number(c.values.stddev), Number(c.values.median),
          Number(c.values.min), 100 * c.feasibility_rate, 100 * c.success_rate, c.mean_evaluations,
          c.mean_seconds,
          c.versus_best == VersusBest::kBest    ? "best"
          : c.versus_best == VersusBest::kWorse ? "worse"
                                                : "~");
    }
  }
  for (const auto& problem : report.problems) {
    for (const auto& c : problem.cells) {
      if (c.failed == 0) continue;
      out += fmt::format("failed: {} trials of {} on {} (in the statistics, +inf without a point); "
                         "first: {}\n",
                         c.failed, c.algorithm, problem.label, c.failure_messages.front());
    }
  }
  if (!report.partial.empty()) out += fmt::format("warning: {}\n", report.partial);
  return out;
}

std::vector<ConvergenceCurve> BuildConvergence(const ResultFolder& folder, int points) {
  std::vector<ConvergenceCurve> curves;
  const TrialsByCell cells(folder);
  for (const auto& problem : folder.problems) {
    std::int64_t longest = 1;
    for (const auto& record : folder.trials) {
      if (record.problem == problem) longest = std::max(longest, record.result.evaluations);
    }
    // Log-spaced counts from 1 to the longest run, each once.
    std::vector<std::int64_t> counts;
    for (int i = 0; i < points; ++i) {
      const double exponent =
          points > 1 ? std::log10(static_cast<double>(longest)) * i / (points - 1) : 0;
      const auto count = static_cast<std::int64_t>(std::llround(std::pow(10.0, exponent)));
      if (counts.empty() || count > counts.back()) counts.push_back(count);
    }
    counts.back() = longest;
    for (const auto& algorithm : folder.algorithms) {
      const auto& trials = cells.Of(problem, algorithm);
      if (trials.empty()) continue;
      ConvergenceCurve curve;
      curve.problem = problem;
      curve.algorithm = algorithm;
      curve.trials = static_cast<int>(trials.size());
      curve.evaluations = counts;
      // One walk through each trace: the best-so-far after `count` evaluations is the last
      // improvement at or before it.
      std::vector<std::vector<double>> best(counts.size(),
                                            std::vector<double>(trials.size(), kInfinity));
      for (std::size_t t = 0; t < trials.size(); ++t) {
        const auto& trace = trials[t]->result.trace;
        std::size_t next = 0;
        double value = kInfinity;
        for (std::size_t c = 0; c < counts.size(); ++c) {
          while (next < trace.size() && trace[next].evaluations <= counts[c]) {
            value = trace[next++].best_value;
          }
          best[c][t] = value;
        }
      }
      for (const auto& values : best) {
        const auto quartiles = Quantiles(values, std::vector<double>{0.5, 0.25, 0.75});
        curve.median.push_back(quartiles[0]);
        curve.q1.push_back(quartiles[1]);
        curve.q3.push_back(quartiles[2]);
      }
      curves.push_back(std::move(curve));
    }
  }
  return curves;
}

std::string FormatConvergenceCsv(const std::vector<ConvergenceCurve>& curves) {
  std::string out = "problem,algorithm,evaluations,trials,median,q1,q3\n";
  for (const auto& curve : curves) {
    for (std::size_t c = 0; c < curve.evaluations.size(); ++c) {
      out += fmt::format("{},{},{},{},{},{},{}\n", CsvField(curve.problem),
                         CsvField(curve.algorithm), curve.evaluations[c], curve.trials,
                         Number(curve.median[c]), Number(curve.q1[c]), Number(curve.q3[c]));
    }
  }
  return out;
}

std::string FormatConvergenceCsv(const ResultFolder& folder, int points) {
  return FormatConvergenceCsv(BuildConvergence(folder, points));
}

std::vector<std::filesystem::path> WriteReportFiles(const Report& report,
                                                    const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw IoError(fmt::format("cannot create {}: {}", dir.string(),
                              error ? error.message() : "it exists and is not a folder"));
  }
  return detail::WriteTextFiles(dir, {{"report.md", FormatMarkdown(report)},
                                      {"summary.csv", FormatCsv(report)},
                                      {"report.json", ToJson(report).dump(2) + "\n"},
                                      {"convergence.csv", FormatConvergenceCsv(report.convergence)}});
}

}  // namespace trajbench
