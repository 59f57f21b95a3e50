#include "trajbench/results/compare.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "format.h"
#include "trajbench/results/report.h"
#include "trajbench/core/detail/enum_names.h"
#include "trajbench/core/error.h"
#include "trajbench/results/anytime.h"
#include "trajbench/results/success.h"

namespace trajbench {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Rows of a Markdown table in a CI log: enough to see the pattern, not a wall of text.
constexpr std::size_t kMaxChangeRows = 100;

using detail::Number;
using detail::Probability;

std::string Percent(double fraction) {
  if (std::isinf(fraction)) return fraction > 0 ? "+inf" : "-inf";
  return fmt::format("{:+.2f}%", 100 * fraction);
}

FolderSummary Summarise(const ResultFolder& folder) {
  FolderSummary summary;
  summary.path = folder.path.string();
  summary.spec_hash = folder.info.spec_hash;
  summary.git_commit = folder.info.git_commit;
  summary.spec_name = folder.info.spec_name;
  summary.trials = static_cast<int>(folder.trials.size());
  return summary;
}

std::string TrialsFile(const ResultFolder& folder) {
  return (folder.path / "trials.jsonl").string();
}

// Labels in the order the manifests list them, then any others the trials use.
std::vector<std::string> Labels(const ResultFolder& base, const ResultFolder& candidate,
                                bool problems) {
  std::vector<std::string> labels;
  auto add = [&](const std::string& label) {
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
  };
  for (const auto* folder : {&base, &candidate}) {
    for (const auto& label : problems ? folder->problems : folder->algorithms) add(label);
  }
  for (const auto* folder : {&base, &candidate}) {
    for (const auto& record : folder->trials) add(problems ? record.problem : record.algorithm);
  }
  return labels;
}

using Cells = std::map<std::pair<std::string, std::string>, std::vector<const TrialRecord*>>;

// The folder's cells that have trials, each by trial index (ResultFolder::TrialsOf).
Cells GroupCells(const ResultFolder& folder) {
  Cells cells;
  for (const auto& problem : Labels(folder, folder, true)) {
    for (const auto& algorithm : Labels(folder, folder, false)) {
      auto trials = folder.TrialsOf(problem, algorithm);
      if (!trials.empty()) cells[{problem, algorithm}] = std::move(trials);
    }
  }
  return cells;
}

// Trials by (problem, algorithm, trial); a key twice is a broken folder (two runs appended).
std::map<TrialKey, const TrialRecord*> IndexTrials(const ResultFolder& folder) {
  std::map<TrialKey, const TrialRecord*> index;
  for (const auto& [cell, trials] : GroupCells(folder)) {
    for (const TrialRecord* record : trials) {
      const auto [it, inserted] =
          index.emplace(TrialKey{record->problem, record->algorithm, record->trial}, record);
      if (!inserted) {
        throw InputError(fmt::format("{}: trial {} of {} / {} appears twice", TrialsFile(folder),
                                     record->trial, record->problem, record->algorithm));
      }
    }
  }
  return index;
}

bool SameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::vector<std::string> ChangedFields(const TrialRecord& a, const TrialRecord& b) {
  std::vector<std::string> fields;
  if (a.seed != b.seed) fields.push_back("seed");
  if (!SameValue(a.result.best_value, b.result.best_value)) fields.push_back("best_value");
  const auto& pa = a.result.best_point;
  const auto& pb = b.result.best_point;
  if (pa.size() != pb.size() || !std::equal(pa.begin(), pa.end(), pb.begin(), SameValue)) {
    fields.push_back("best_point");
  }
  if (a.result.evaluations != b.result.evaluations) fields.push_back("evaluations");
  if (a.feasible != b.feasible) fields.push_back("feasible");
  if (a.result.termination != b.result.termination) fields.push_back("termination");
  return fields;
}

ExactComparison CompareExact(const ResultFolder& base, const ResultFolder& candidate) {
  ExactComparison exact;
  exact.base_trials = static_cast<int>(base.trials.size());
  exact.new_trials = static_cast<int>(candidate.trials.size());
  const auto base_index = IndexTrials(base);
  const auto new_index = IndexTrials(candidate);
  std::set<TrialKey> keys;
  for (const auto& [key, record] : base_index) keys.insert(key);
  for (const auto& [key, record] : new_index) keys.insert(key);
  for (const auto& key : keys) {
    const std::pair<std::string, std::string> cell{std::get<0>(key), std::get<1>(key)};
    if (exact.cells.empty() || exact.cells.back() != cell) exact.cells.push_back(cell);
    const auto b = base_index.find(key);
    const auto n = new_index.find(key);
    TrialChange change{std::get<0>(key), std::get<1>(key), std::get<2>(key)};
    change.base_value = b != base_index.end() ? b->second->result.best_value : kNaN;
    change.new_value = n != new_index.end() ? n->second->result.best_value : kNaN;
    if (n == new_index.end()) {
      change.kind = TrialChangeKind::kOnlyInBase;
    } else if (b == base_index.end()) {
      change.kind = TrialChangeKind::kOnlyInNew;
    } else {
      change.fields = ChangedFields(*b->second, *n->second);
      if (change.fields.empty()) {
        ++exact.identical;
        continue;
      }
    }
    exact.changes.push_back(std::move(change));
  }
  return exact;
}

std::string CellList(const Cells& cells) {
  std::vector<std::string> names;
  for (const auto& [key, trials] : cells) names.push_back(key.first + " / " + key.second);
  return fmt::format("{}", fmt::join(names, ", "));
}

std::vector<double> BestValues(const std::vector<const TrialRecord*>& trials) {
  std::vector<double> values;
  for (const auto* record : trials) values.push_back(record->result.best_value);
  return values;
}

double MedianChange(double base, double candidate) {
  if (candidate == base) return 0;  // also both +inf
  if (std::isinf(base) || std::isinf(candidate) || base == 0) {
    return candidate > base ? kInfinity : -kInfinity;
  }
  return (candidate - base) / std::fabs(base);
}

// 1 / C(n1 + n2, n1): the exact one-sided U test's p when every value of one sample lies
// beyond every value of the other; also the one-sided Fisher test's p of n1/n1 against 0/n2.
double SmallestPValue(int n1, int n2) {
  const double log_choose =
      std::lgamma(n1 + n2 + 1.0) - std::lgamma(n1 + 1.0) - std::lgamma(n2 + 1.0);
  return std::exp(-log_choose);
}

// The anytime check's samples: each trial's AUC over the default relative targets and the
// larger budget of both folders, so that both sides are measured on the same axis.
AnytimeComparison CompareAnytime(const std::vector<const TrialRecord*>& base_trials,
                                 const std::vector<const TrialRecord*>& new_trials,
                                 double reference, std::int64_t budget) {
  AnytimeComparison a;
  const auto has_trace = [](const TrialRecord* r) { return !r->result.trace.empty(); };
  if (!std::isfinite(reference)) {
    a.note = "no finite reference value";
    return a;
  }
  if (!std::any_of(base_trials.begin(), base_trials.end(), has_trace) ||
      !std::any_of(new_trials.begin(), new_trials.end(), has_trace)) {
    a.note = "no traces";
    return a;
  }
  const auto targets = AbsoluteTargets(DefaultTargets(), reference);
  const auto base_auc = TrialAucs(base_trials, targets, budget);
  const auto new_auc = TrialAucs(new_trials, targets, budget);
  a.tested = true;
  a.base_auc = Describe(base_auc);
  a.new_auc = Describe(new_auc);
  a.drop_test = MannWhitneyU(new_auc, base_auc, Alternative::kLess);
  a.effect = VarghaDelaneyA12(new_auc, base_auc);
  return a;
}

RateComparison Rate(int base_count, int base_trials, int new_count, int new_trials) {
  RateComparison rate{base_count, base_trials, new_count, new_trials};
  rate.p_value = RateDropTest(base_count, base_trials, new_count, new_trials).p_value;
  return rate;
}

StatisticalComparison CompareStatistical(const ResultFolder& base, const ResultFolder& candidate,
                                         const CompareOptions& options) {
  StatisticalComparison result;
  const Cells base_cells = GroupCells(base);
  const Cells new_cells = GroupCells(candidate);
  for (const auto& problem : Labels(base, candidate, true)) {
    const ResultFolder* folders[] = {&base, &candidate};
    const SuccessCriterion success(ReferenceOf(folders, problem), options.success);
    const double reference = success.reference.value;
    std::int64_t budget = 1;
    for (const Cells* cells : {&base_cells, &new_cells}) {
      for (const auto& [key, trials] : *cells) {
        if (key.first != problem) continue;
        for (const auto* record : trials) budget = std::max(budget, record->result.evaluations);
      }
    }
    for (const auto& algorithm : Labels(base, candidate, false)) {
      const auto b = base_cells.find({problem, algorithm});
      const auto n = new_cells.find({problem, algorithm});
      const bool in_base = b != base_cells.end(), in_new = n != new_cells.end();
      if (in_base != in_new) {
        (in_base ? result.only_in_base : result.only_in_new).push_back(problem + " / " + algorithm);
      }
      if (!in_base || !in_new) continue;
      CellComparison cell;
      cell.problem = problem;
      cell.algorithm = algorithm;
      cell.reference_value = reference;
      std::vector<double> base_values, new_values;
      int base_feasible = 0, new_feasible = 0, base_success = 0, new_success = 0;
      for (const auto* record : b->second) {
        cell.base_failed += record->result.termination == Termination::kFailed ? 1 : 0;
        base_values.push_back(record->result.best_value);
        base_feasible += record->feasible ? 1 : 0;
        base_success += success.Succeeds(record->result.best_value) ? 1 : 0;
      }
      for (const auto* record : n->second) {
        if (record->result.termination == Termination::kFailed) {
          ++cell.new_failed;
          KeepFailureMessage(cell.new_failure_messages, record->result.message);
        }
        new_values.push_back(record->result.best_value);
        new_feasible += record->feasible ? 1 : 0;
        new_success += success.Succeeds(record->result.best_value) ? 1 : 0;
      }
      const int nb = static_cast<int>(base_values.size());
      const int nn = static_cast<int>(new_values.size());
      cell.base_values = Describe(base_values);
      cell.new_values = Describe(new_values);
      cell.median_change = MedianChange(cell.base_values.median, cell.new_values.median);
      cell.worse_test = MannWhitneyU(new_values, base_values, Alternative::kGreater);
      cell.better_test = MannWhitneyU(new_values, base_values, Alternative::kLess);
      cell.effect = VarghaDelaneyA12(new_values, base_values);
      cell.min_p_value = SmallestPValue(nb, nn);
      cell.feasibility = Rate(base_feasible, nb, new_feasible, nn);
      cell.success = Rate(base_success, nb, new_success, nn);
      cell.anytime = CompareAnytime(b->second, n->second, reference, budget);
      result.cells.push_back(std::move(cell));
    }
  }
  if (result.cells.empty()) {
    throw InputError(fmt::format(
        "nothing to compare: no problem / algorithm has trials in both folders; {} has {}; {} "
        "has {}",
        TrialsFile(base), CellList(base_cells), TrialsFile(candidate), CellList(new_cells)));
  }

  // One Holm family per question asked of every cell: worse, better, feasibility, success.
  auto adjust = [&](auto p_of, auto set_holm) {
    std::vector<double> p;
    for (const auto& cell : result.cells) p.push_back(p_of(cell));
    const std::vector<double> holm = HolmAdjust(p);
    for (std::size_t i = 0; i < holm.size(); ++i) set_holm(result.cells[i], holm[i]);
  };
  adjust([](const CellComparison& c) { return c.worse_test.p_value; },
         [](CellComparison& c, double p) { c.worse_p_holm = p; });
  adjust([](const CellComparison& c) { return c.better_test.p_value; },
         [](CellComparison& c, double p) { c.better_p_holm = p; });
  adjust([](const CellComparison& c) { return c.feasibility.p_value; },
         [](CellComparison& c, double p) { c.feasibility.p_holm = p; });
  adjust([](const CellComparison& c) { return c.success.p_value; },
         [](CellComparison& c, double p) { c.success.p_holm = p; });

  {  // The anytime check: its own Holm family, over the cells it could test.
    std::vector<double> p;
    for (const auto& cell : result.cells) {
      if (cell.anytime.tested) p.push_back(cell.anytime.drop_test.p_value);
    }
    const std::vector<double> holm = HolmAdjust(p);
    std::size_t i = 0;
    for (auto& cell : result.cells) {
      if (!cell.anytime.tested) continue;
      auto& a = cell.anytime;
      a.p_holm = holm[i++];
      a.regression =
          a.p_holm < options.alpha && (a.effect.a12 <= 1 - options.a12_threshold ||
                                       a.base_auc.mean - a.new_auc.mean > options.auc_loss);
    }
  }

  const double m = static_cast<double>(result.cells.size());
  result.underpowered = true;
  for (auto& cell : result.cells) {
    if (cell.min_p_value * m < options.alpha) result.underpowered = false;
    cell.quality_regression =
        cell.worse_p_holm < options.alpha &&
        (cell.effect.a12 >= options.a12_threshold || cell.median_change > options.median_loss);
    cell.quality_improvement =
        cell.better_p_holm < options.alpha &&
        (cell.effect.a12 <= 1 - options.a12_threshold || cell.median_change < -options.median_loss);
    cell.feasibility.regression = cell.feasibility.p_holm < options.alpha;
    cell.success.regression = cell.success.p_holm < options.alpha;
    if (cell.quality_regression || cell.feasibility.regression || cell.success.regression ||
        cell.anytime.regression) {
      cell.verdict = CellVerdict::kRegression;
    } else if (cell.quality_improvement) {
      cell.verdict = CellVerdict::kImprovement;
    }
  }
  return result;
}

std::vector<CellGap> Gaps(const ResultFolder& base, const ResultFolder& candidate) {
  std::vector<CellGap> gaps;
  for (const auto& problem : Labels(base, candidate, true)) {
    const ProblemReference base_ref = ReferenceOf(base, problem);
    const ProblemReference new_ref = ReferenceOf(candidate, problem);
    if (!base_ref.bracket && !new_ref.bracket) continue;
    for (const auto& algorithm : Labels(base, candidate, false)) {
      const auto base_trials = base.TrialsOf(problem, algorithm);
      const auto new_trials = candidate.TrialsOf(problem, algorithm);
      if (base_trials.empty() && new_trials.empty()) continue;
      CellGap gap{problem, algorithm, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
      const auto side = [](const ProblemReference& reference,
                           const std::vector<const TrialRecord*>& trials, double& ub,
                           double& median, double& best) {
        if (!reference.bracket) return;
        ub = reference.bracket->ub;
        if (trials.empty()) return;
        const Descriptive values = Describe(BestValues(trials));
        median = reference.GapOf(values.median);
        best = reference.GapOf(values.min);
      };
      side(base_ref, base_trials, gap.base_ub, gap.base_gap_median, gap.base_gap_best);
      side(new_ref, new_trials, gap.new_ub, gap.new_gap_median, gap.new_gap_best);
      gaps.push_back(std::move(gap));
    }
  }
  return gaps;
}

std::string Gap(double gap) { return std::isnan(gap) ? "-" : fmt::format("{:.3e}", gap); }

std::string FormatGaps(const Comparison& c) {
  if (c.gaps.empty()) return "";
  std::string out =
      "\n## Gap to the reference\n\nThe relative gap (f - UB) / UB of each side's median and "
      "best final value, UB the value of the reference trajectory in that side's own manifest "
      "(`trajbench reference`; `-`: no reference or no trials on that side).\n\n"
      "| problem | algorithm | UB base | UB new | median gap base | median gap new | best gap "
      "base | best gap new |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& g : c.gaps) {
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", g.problem, g.algorithm,
                       std::isnan(g.base_ub) ? "-" : fmt::format("{:.9g}", g.base_ub),
                       std::isnan(g.new_ub) ? "-" : fmt::format("{:.9g}", g.new_ub),
                       Gap(g.base_gap_median), Gap(g.new_gap_median), Gap(g.base_gap_best),
                       Gap(g.new_gap_best));
  }
  return out;
}

std::string FolderTable(const Comparison& c) {
  std::string out =
      "| | folder | spec | spec_hash | commit | trials |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [side, f] : {std::pair{"base", &c.base}, std::pair{"new", &c.candidate}}) {
    out += fmt::format("| {} | `{}` | {} | {} | {} | {} |\n", side, f->path,
                       f->spec_name.empty() ? "-" : f->spec_name,
                       f->spec_hash.empty() ? "-" : f->spec_hash,
                       f->git_commit.empty() ? "-" : f->git_commit.substr(0, 12), f->trials);
  }
  return out;
}

std::string FormatExact(const Comparison& c) {
  const ExactComparison& e = c.exact;
  int changed = 0, only_base = 0, only_new = 0;
  for (const auto& change : e.changes) {
    switch (change.kind) {
      case TrialChangeKind::kChanged:
        ++changed;
        break;
      case TrialChangeKind::kOnlyInBase:
        ++only_base;
        break;
      case TrialChangeKind::kOnlyInNew:
        ++only_new;
        break;
    }
  }
  std::string out = fmt::format(
      "# trajbench compare: {}\n\n{}\nMode: exact ({}): every trial must repeat bit for bit "
      "(seed, best value, best point, evaluations, feasibility, termination).\n\n"
      "{} identical, {} changed, {} only in base, {} only in new.\n",
      e.changes.empty() ? "no behaviour change" : "BEHAVIOUR CHANGED", FolderTable(c),
      c.mode_reason, e.identical, changed, only_base, only_new);
  if (e.changes.empty()) return out;
  out +=
      "\n| problem | algorithm | trial | change | fields | base best | new best |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < e.changes.size() && i < kMaxChangeRows; ++i) {
    const TrialChange& t = e.changes[i];
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", t.problem, t.algorithm, t.trial,
                       ToString(t.kind),
                       t.fields.empty() ? "-" : fmt::format("{}", fmt::join(t.fields, ", ")),
                       Number(t.base_value), Number(t.new_value));
  }
  if (e.changes.size() > kMaxChangeRows) {
    out += fmt::format("\n... and {} more.\n", e.changes.size() - kMaxChangeRows);
  }
  out +=
      "\nThe same spec gave different results: the code's behaviour changed. If the change is "
      "intended, refresh the baseline (replace BASE by NEW) in the same commit.\n";
  return out;
}

std::string RateText(const RateComparison& r) {
  return fmt::format("{}/{} → {}/{}{}", r.base_count, r.base_trials, r.new_count, r.new_trials,
                     r.regression ? fmt::format(" (p {})", Probability(r.p_holm)) : "");
}

std::string VerdictText(const CellComparison& cell, const CompareOptions& options) {
  if (cell.verdict == CellVerdict::kRegression) {
    std::vector<std::string> what;
    if (cell.quality_regression) what.push_back("quality");
    if (cell.feasibility.regression) what.push_back("feasibility");
    if (cell.success.regression) what.push_back("success");
    if (cell.anytime.regression) what.push_back("anytime");
    return fmt::format("**REGRESSION**: {}", fmt::join(what, ", "));
  }
  if (cell.verdict == CellVerdict::kImprovement) return "improvement";
  if (cell.worse_p_holm < options.alpha) return "worse, below the practical thresholds";
  return "-";
}

std::string FormatStatistical(const Comparison& c) {
  const StatisticalComparison& s = c.statistical;
  const CompareOptions& o = c.options;
  int regressions = 0, improvements = 0;
  for (const auto& cell : s.cells) {
    regressions += cell.verdict == CellVerdict::kRegression ? 1 : 0;
    improvements += cell.verdict == CellVerdict::kImprovement ? 1 : 0;
  }
  std::string out = fmt::format(
      "# trajbench compare: {}\n\n{}\nMode: statistical ({}). A cell regresses when NEW's best "
      "values are worse by a one-sided Mann-Whitney U test (Holm over {} cells, alpha {:g}) and "
      "the effect is practically large: A12(new, base) >= {:g} or the median worse by more than "
      "{:g}%; or when its feasibility or success rate drops (one-sided Fisher exact test, Holm "
      "over the cells, alpha {:g}); or when its trials' ECDF areas drop (anytime: one-sided "
      "Mann-Whitney U test on each trial's AUC over 51 targets, Holm over the cells, and A12 <= "
      "{:g} or the mean AUC lower by more than {:g}).\n\n{} of {} cells regressed, {} "
      "improved.\n\n",
      regressions > 0 ? fmt::format("REGRESSION in {} of {} cells", regressions, s.cells.size())
                      : "no regression",
      FolderTable(c), c.mode_reason, s.cells.size(), o.alpha, o.a12_threshold, 100 * o.median_loss,
      o.alpha, 1 - o.a12_threshold, o.auc_loss, regressions, s.cells.size(), improvements);
  out +=
      "| problem | algorithm | n base/new | median base | median new | change | A12 | "
      "p worse (Holm) | feasible | success | AUC base → new (p Holm) | verdict |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& cell : s.cells) {
    const auto& a = cell.anytime;
    const std::string auc = a.tested ? fmt::format("{:.3f} → {:.3f} ({})", a.base_auc.mean,
                                                   a.new_auc.mean, Probability(a.p_holm))
                                     : "- (" + a.note + ")";
    out +=
        fmt::format("| {} | {} | {}/{} | {} | {} | {} | {:.3f} | {} | {} | {} | {} | {} |\n",
                    cell.problem, cell.algorithm, cell.base_values.n, cell.new_values.n,
                    Number(cell.base_values.median), Number(cell.new_values.median),
                    Percent(cell.median_change), cell.effect.a12, Probability(cell.worse_p_holm),
                    RateText(cell.feasibility), RateText(cell.success), auc, VerdictText(cell, o));
  }
  for (const auto& cell : s.cells) {
    if (cell.base_failed == 0 && cell.new_failed == 0) continue;
    out += fmt::format("\n**Failed trials** in {} / {}: {} of {} in base, {} of {} in new (in the "
                       "values at their best before failing, +inf without a point)",
                       cell.problem, cell.algorithm, cell.base_failed, cell.base_values.n,
                       cell.new_failed, cell.new_values.n);
    out += cell.new_failure_messages.empty()
               ? ".\n"
               : fmt::format("; new's first: `{}`.\n", fmt::join(cell.new_failure_messages, "`, `"));
  }
  if (!s.only_in_base.empty()) {
    out += fmt::format("\nOnly in base (not compared): {}.\n", fmt::join(s.only_in_base, ", "));
  }
  if (!s.only_in_new.empty()) {
    out += fmt::format("\nOnly in new (not compared): {}.\n", fmt::join(s.only_in_new, ", "));
  }
  if (s.underpowered) {
    out += fmt::format(
        "\n**Warning: this comparison cannot detect a regression.** With these numbers of "
        "trials the smallest one-sided p any cell can reach, times the {} cells of Holm's "
        "adjustment, is not below alpha {:g}. Run more trials per cell.\n",
        s.cells.size(), o.alpha);
  }
  out +=
      "\nchange: (new median - base median) / |base median|, positive is worse. A12 > 0.5: NEW "
      "tends to be worse. feasible, success: trials base → new.\n";
  return out;
}

}  // namespace

constexpr auto kModeNames = detail::EnumNames<CompareMode>("auto", "exact", "statistical");
constexpr auto kChangeNames =
    detail::EnumNames<TrialChangeKind>("changed", "only in base", "only in new");
constexpr auto kVerdictNames =
    detail::EnumNames<CellVerdict>("unchanged", "improvement", "regression");

std::string_view ToString(CompareMode mode) { return kModeNames.NameOf(mode, "?"); }

CompareMode CompareModeFromString(std::string_view text) {
  if (const auto mode = kModeNames.ValueOf(text)) return *mode;
  throw InputError(
      fmt::format("unknown compare mode '{}'; valid: {}", text, kModeNames.NameList()));
}

std::string_view ToString(TrialChangeKind kind) { return kChangeNames.NameOf(kind, "?"); }

std::string_view ToString(CellVerdict verdict) { return kVerdictNames.NameOf(verdict, "?"); }

void CompareOptions::Validate() const {
  if (!(alpha > 0 && alpha < 1)) {
    throw InputError(fmt::format("compare.alpha = {}: must be in (0, 1)", alpha));
  }
  if (!(a12_threshold >= 0.5 && a12_threshold <= 1)) {
    throw InputError(fmt::format("compare.a12 = {}: must be in [0.5, 1]", a12_threshold));
  }
  if (!(auc_loss >= 0 && auc_loss <= 1)) {
    throw InputError(fmt::format("compare.auc_loss = {}: must be in [0, 1]", auc_loss));
  }
  if (!(median_loss >= 0)) {
    throw InputError(fmt::format("compare.median_loss = {}: must be >= 0", median_loss));
  }
  success.Validate();
}

bool Comparison::Failed() const {
  if (mode == CompareMode::kExact) return !exact.changes.empty();
  return std::any_of(statistical.cells.begin(), statistical.cells.end(),
                     [](const auto& cell) { return cell.verdict == CellVerdict::kRegression; });
}

Comparison CompareFolders(const ResultFolder& base, const ResultFolder& candidate,
                          const CompareOptions& options) {
  options.Validate();
  for (const auto* folder : {&base, &candidate}) {
    if (folder->trials.empty()) {
      throw InputError(fmt::format("{}: no finished trial to compare", TrialsFile(*folder)));
    }
  }
  Comparison c;
  c.base = Summarise(base);
  c.candidate = Summarise(candidate);
  c.options = options;
  const std::string& hb = c.base.spec_hash;
  const std::string& hn = c.candidate.spec_hash;
  const bool same_spec = !hb.empty() && hb == hn;
  const auto hash_text = [](const std::string& hash) {
    return hash.empty() ? std::string("none") : hash;
  };
  switch (options.mode) {
    case CompareMode::kAuto:
      c.mode = same_spec ? CompareMode::kExact : CompareMode::kStatistical;
      c.mode_reason = same_spec ? fmt::format("both ran spec_hash {}", hb)
                                : fmt::format("the spec_hash differs: {} against {}", hash_text(hb),
                                              hash_text(hn));
      break;
    case CompareMode::kExact:
      if (!same_spec) {
        throw InputError(fmt::format(
            "exact mode needs both folders to have run the same spec: {} has spec_hash {}, {} "
            "has {}; refresh the baseline, or compare with --mode statistical",
            (base.path / "manifest.json").string(), hash_text(hb),
            (candidate.path / "manifest.json").string(), hash_text(hn)));
      }
      c.mode = CompareMode::kExact;
      c.mode_reason = fmt::format("asked for; both ran spec_hash {}", hb);
      break;
    case CompareMode::kStatistical:
      c.mode = CompareMode::kStatistical;
      c.mode_reason = same_spec ? "asked for, on the same spec" : "asked for";
      break;
  }
  if (c.mode == CompareMode::kExact) {
    c.exact = CompareExact(base, candidate);
  } else {
    c.statistical = CompareStatistical(base, candidate, options);
  }
  c.gaps = Gaps(base, candidate);
  return c;
}

Comparison CompareResultFolders(const std::filesystem::path& base_dir,
                                const std::filesystem::path& new_dir,
                                const CompareOptions& options) {
  options.Validate();
  std::vector<ResultFolder> folders;
  for (const auto& dir : {base_dir, new_dir}) {
    if (!std::filesystem::is_directory(dir)) {
      throw InputError(fmt::format("{}: no such folder", dir.string()));
    }
    folders.push_back(LoadResultFolder(dir));  // names a missing or broken manifest.json
    if (!std::filesystem::exists(dir / "trials.jsonl")) {
      throw InputError(fmt::format("{}: missing: the folder holds no trial results",
                                   (dir / "trials.jsonl").string()));
    }
  }
  return CompareFolders(folders[0], folders[1], options);
}

std::string FormatMarkdown(const Comparison& comparison) {
  return (comparison.mode == CompareMode::kExact ? FormatExact(comparison)
                                                 : FormatStatistical(comparison)) +
         FormatGaps(comparison);
}

}  // namespace trajbench
