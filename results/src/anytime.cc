#include "trajbench/results/anytime.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "format.h"
#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/results/statistics.h"
#include "trajbench/results/success.h"

namespace trajbench {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using detail::CsvField;
using detail::CsvNumber;
using detail::JsonNumber;
using detail::Number;
using detail::ShortNumber;

double ParseNumber(std::string_view text, std::string_view whole) {
  const auto trimmed = text.substr(0, text.find_last_not_of(' ') + 1);
  const auto start = trimmed.find_first_not_of(' ');
  const auto token = start == std::string_view::npos ? std::string_view{} : trimmed.substr(start);
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || error != std::errc{} || end != token.data() + token.size()) {
    throw InputError(fmt::format("--targets '{}': '{}' is not a number", whole, text));
  }
  return value;
}

// Log-spaced from `from` to `to` (both > 0), `count` values, the ends exact.
std::vector<double> LogSpaced(double from, double to, int count) {
  std::vector<double> values(count);
  const double a = std::log10(from), b = std::log10(to);
  for (int i = 0; i < count; ++i) values[i] = std::pow(10.0, a + (b - a) * i / (count - 1));
  values.front() = from;
  values.back() = to;
  return values;
}

// The budgets of a problem's ECDF: log-spaced integers from 1 to B, floor(x + 0.5), each once.
std::vector<double> BudgetGrid(std::int64_t budget, int points) {
  std::vector<double> grid;
  const double top = static_cast<double>(std::max<std::int64_t>(budget, 1));
  for (int i = 0; i < points; ++i) {
    const double b = std::floor(std::pow(top, static_cast<double>(i) / (points - 1)) + 0.5);
    if (grid.empty() || b > grid.back()) grid.push_back(b);
  }
  grid.back() = top;
  return grid;
}

// The runtime of `record` to each of `targets` (sorted from the largest down), or -1 when
// unreached: one walk through the trace.
std::vector<std::int64_t> Runtimes(const TrialRecord& record, const std::vector<double>& targets) {
  std::vector<std::int64_t> runtimes(targets.size(), -1);
  const auto& trace = record.result.trace;
  std::size_t i = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    while (i < trace.size() && trace[i].best_value > targets[k]) ++i;
    if (i == trace.size()) break;
    runtimes[k] = trace[i].evaluations;
  }
  return runtimes;
}

// One trial's AUC: each reached pair adds (log B - log r) / log B; 1 per pair when B = 1.
double TrialAuc(const std::vector<std::int64_t>& runtimes, std::int64_t budget) {
  if (runtimes.empty()) return 0;
  const double log_budget = std::log10(static_cast<double>(std::max<std::int64_t>(budget, 1)));
  double sum = 0;
  for (const std::int64_t r : runtimes) {
    if (r < 0) continue;
    sum += log_budget > 0 ? (log_budget - std::log10(static_cast<double>(r))) / log_budget : 1.0;
  }
  return sum / static_cast<double>(runtimes.size());
}

std::uint64_t LabelHash(const std::string& problem, const std::string& algorithm) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a
  for (const std::string* s : {&problem, &algorithm}) {
    for (const char c : *s) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    hash = (hash ^ 0xff) * 1099511628211ull;
  }
  return hash;
}

// A cell's trials by kind: trials with the same runtime to every target and the same
// evaluations count the same in every statistic of the cell, so the bootstrap and the ECDF add
// per kind, not per trial. Kinds are numbered by their first trial.
struct TrialKinds {
  std::vector<std::uint32_t> kind_of;               // per trial, in the cell's trial order
  std::vector<std::vector<std::int64_t>> runtimes;  // per kind, per target; -1 unreached
  std::vector<std::int64_t> evaluations;            // per kind: E
  std::vector<std::int64_t> trials;                 // per kind: how many trials
  std::vector<std::size_t> reached;  // per kind: targets reached (always the easiest ones)
};

TrialKinds KindsOf(const std::vector<const TrialRecord*>& trials,
                   const std::vector<double>& targets) {
  TrialKinds kinds;
  kinds.kind_of.reserve(trials.size());
  // By a hash of (runtimes, E); equal hashes are told apart by the runtimes themselves.
  std::unordered_multimap<std::uint64_t, std::uint32_t> by_hash;
  for (const TrialRecord* record : trials) {
    std::vector<std::int64_t> runtimes = Runtimes(*record, targets);
    const std::int64_t evaluations = record->result.evaluations;
    std::uint64_t hash = 14695981039346656037ull ^ static_cast<std::uint64_t>(evaluations);
    for (const std::int64_t r : runtimes) {
      hash = (hash ^ static_cast<std::uint64_t>(r)) * 1099511628211ull;
    }
    std::optional<std::uint32_t> kind;
    const auto [first, last] = by_hash.equal_range(hash);
    for (auto it = first; it != last && !kind; ++it) {
      if (kinds.evaluations[it->second] == evaluations && kinds.runtimes[it->second] == runtimes) {
        kind = it->second;
      }
    }
    if (!kind) {
      kind = static_cast<std::uint32_t>(kinds.runtimes.size());
      by_hash.emplace(hash, *kind);
      kinds.reached.push_back(static_cast<std::size_t>(
          std::find(runtimes.begin(), runtimes.end(), -1) - runtimes.begin()));
      kinds.runtimes.push_back(std::move(runtimes));
      kinds.evaluations.push_back(evaluations);
      kinds.trials.push_back(0);
    }
    ++kinds.trials[*kind];
    kinds.kind_of.push_back(*kind);
  }
  return kinds;
}

// What a trial of kind `g` spent on target `k`: its runtime, or E when it never reached it.
std::int64_t Spent(const TrialKinds& kinds, std::size_t g, std::size_t k) {
  const std::int64_t r = kinds.runtimes[g][k];
  return r >= 0 ? r : kinds.evaluations[g];
}

// Whether every sum of the spent evaluations of n trials of `kinds` is an integer below 2^53:
// exact in double and in std::int64_t, and the same in any order.
bool SumsAreExact(const TrialKinds& kinds, std::size_t n) {
  const std::int64_t longest =
      *std::max_element(kinds.evaluations.begin(), kinds.evaluations.end());
  return static_cast<double>(n) * static_cast<double>(std::max<std::int64_t>(longest, 1)) <
         9007199254740992.0;
}

// The runtimes of a cell's reached (trial, target) pairs, by distinct value: counts[i] pairs
// reached at runtimes[i], ascending; `pairs` counts the unreached ones too (trials x targets).
struct ReachedRuntimes {
  std::vector<std::int64_t> runtimes;
  std::vector<std::int64_t> counts;
  double pairs = 0;
};

ReachedRuntimes ReachedOf(const TrialKinds& kinds, std::size_t trials, std::size_t targets) {
  std::map<std::int64_t, std::int64_t> histogram;
  for (std::size_t g = 0; g < kinds.runtimes.size(); ++g) {
    for (std::size_t k = 0; k < kinds.reached[g]; ++k) {
      histogram[kinds.runtimes[g][k]] += kinds.trials[g];
    }
  }
  ReachedRuntimes reached;
  for (const auto& [runtime, count] : histogram) {
    reached.runtimes.push_back(runtime);
    reached.counts.push_back(count);
  }
  reached.pairs = static_cast<double>(trials * targets);
  return reached;
}

// ERT's bootstrap: `samples` resamples of the trials with replacement (n draws of
// rng.UniformInt(n) each), the same resample for every target; resampled[k][b] is resample b's
// ERT of target k. Every runtime and E is an integer, so where n E stays below 2^53 every sum
// of them is exact in any order: the resample is then added per kind, from the steps of each
// kind's spent evaluations over the targets, O(samples (n + kinds x steps)). Beyond, the sums
// are formed pick by pick, in the order the picks are drawn, O(samples n targets).
std::vector<std::vector<double>> BootstrapErt(const TrialKinds& kinds, std::size_t n,
                                              std::size_t k_count, int samples, Rng& rng) {
  std::vector<std::vector<double>> resampled(k_count, std::vector<double>(samples));
  const std::size_t g_count = kinds.runtimes.size();
  if (!SumsAreExact(kinds, n)) {
    std::vector<std::size_t> pick(n);
    for (int b = 0; b < samples; ++b) {
      for (auto& i : pick) i = kinds.kind_of[static_cast<std::size_t>(rng.UniformInt(n))];
      for (std::size_t k = 0; k < k_count; ++k) {
        double sum = 0;
        int successes = 0;
        for (const std::size_t g : pick) {
          sum += static_cast<double>(Spent(kinds, g, k));
          successes += kinds.runtimes[g][k] >= 0 ? 1 : 0;
        }
        resampled[k][b] = successes > 0 ? sum / successes : kInfinity;
      }
    }
    return resampled;
  }
  // Each kind's spent evaluations as steps over the targets: (target, increase), from 0.
  std::vector<std::size_t> step_begin(g_count + 1, 0);
  std::vector<std::uint32_t> step_target;
  std::vector<std::int64_t> step_size;
  for (std::size_t g = 0; g < g_count; ++g) {
    std::int64_t previous = 0;
    for (std::size_t k = 0; k < k_count; ++k) {
      const std::int64_t spent = Spent(kinds, g, k);
      if (spent != previous) {
        step_target.push_back(static_cast<std::uint32_t>(k));
        step_size.push_back(spent - previous);
        previous = spent;
      }
    }
    step_begin[g + 1] = step_target.size();
  }
  std::vector<std::int64_t> picks(g_count), increase(k_count), unreached_from(k_count + 1);
  for (int b = 0; b < samples; ++b) {
    std::fill(picks.begin(), picks.end(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++picks[kinds.kind_of[static_cast<std::size_t>(rng.UniformInt(n))]];
    }
    std::fill(increase.begin(), increase.end(), 0);
    std::fill(unreached_from.begin(), unreached_from.end(), 0);
    for (std::size_t g = 0; g < g_count; ++g) {
      const std::int64_t c = picks[g];
      if (c == 0) continue;
      for (std::size_t s = step_begin[g]; s < step_begin[g + 1]; ++s) {
        increase[step_target[s]] += c * step_size[s];
      }
      unreached_from[kinds.reached[g]] += c;
    }
    std::int64_t sum = 0, unreached = 0;
    for (std::size_t k = 0; k < k_count; ++k) {
      sum += increase[k];
      unreached += unreached_from[k];
      const std::int64_t successes = static_cast<std::int64_t>(n) - unreached;
      resampled[k][b] =
          successes > 0 ? static_cast<double>(sum) / static_cast<double>(successes) : kInfinity;
    }
  }
  return resampled;
}

AnytimeCell BuildCell(const std::string& problem, const std::string& algorithm,
                      const std::vector<const TrialRecord*>& trials, const AnytimeProblem& p,
                      const std::vector<double>& deltas, const AnytimeOptions& options,
                      ReachedRuntimes& reached) {
  AnytimeCell cell;
  cell.algorithm = algorithm;
  cell.trials = static_cast<int>(trials.size());
  const std::size_t n = trials.size(), k_count = p.targets.size();
  const TrialKinds kinds = KindsOf(trials, p.targets);
  const std::size_t g_count = kinds.runtimes.size();
  std::vector<double> kind_auc(g_count);
  for (std::size_t g = 0; g < g_count; ++g) kind_auc[g] = TrialAuc(kinds.runtimes[g], p.budget);
  cell.trial_auc.reserve(n);
  cell.runtimes.reserve(n);
  for (const std::uint32_t g : kinds.kind_of) {
    cell.trial_auc.push_back(kind_auc[g]);
    cell.runtimes.push_back(kinds.runtimes[g]);
  }
  cell.auc = n > 0 ? std::accumulate(cell.trial_auc.begin(), cell.trial_auc.end(), 0.0) /
                         static_cast<double>(n)
                   : 0;

  // ERT and its bootstrap: B resamples of the trials with replacement, the same resample for
  // every target, percentile interval. A sum of the trials' spent evaluations is a sum of
  // integers: below 2^53 exact in any order, so formed per kind; beyond, in trial order.
  const bool exact = SumsAreExact(kinds, n);
  for (std::size_t k = 0; k < k_count; ++k) {
    TargetErt e;
    e.target = p.targets[k];
    e.delta = deltas.empty() ? kNaN : deltas[k];
    e.trials = static_cast<int>(n);
    if (exact) {
      std::int64_t spent = 0;
      for (std::size_t g = 0; g < g_count; ++g) {
        e.successes += kinds.runtimes[g][k] >= 0 ? static_cast<int>(kinds.trials[g]) : 0;
        spent += kinds.trials[g] * Spent(kinds, g, k);
      }
      e.evaluations = static_cast<double>(spent);
    } else {
      for (const std::uint32_t g : kinds.kind_of) {
        e.successes += kinds.runtimes[g][k] >= 0 ? 1 : 0;
        e.evaluations += static_cast<double>(Spent(kinds, g, k));
      }
    }
    e.ert = e.successes > 0 ? e.evaluations / e.successes : kInfinity;
    cell.ert.push_back(e);
  }
  Rng rng(options.bootstrap_seed ^ LabelHash(problem, algorithm));
  const auto resampled = BootstrapErt(kinds, n, k_count, options.bootstrap_samples, rng);
  const double tail = (1 - options.confidence) / 2;
  for (std::size_t k = 0; k < k_count; ++k) {
    const auto interval = Quantiles(resampled[k], std::vector<double>{tail, 1 - tail});
    cell.ert[k].ci_low = interval[0];
    cell.ert[k].ci_high = interval[1];
  }

  // ECDF at the problem's budget grid: the pairs reached within each budget.
  reached = ReachedOf(kinds, n, k_count);
  std::vector<std::int64_t> at_most(reached.counts.size() + 1, 0);  // pairs below index i
  for (std::size_t i = 0; i < reached.counts.size(); ++i) {
    at_most[i + 1] = at_most[i] + reached.counts[i];
  }
  for (const double b : BudgetGrid(p.budget, options.ecdf_points)) {
    const auto index = std::upper_bound(reached.runtimes.begin(), reached.runtimes.end(), b,
                                        [](double x, std::int64_t v) { return x < v; }) -
                       reached.runtimes.begin();
    cell.ecdf.push_back(
        {b, reached.pairs > 0 ? static_cast<double>(at_most[index]) / reached.pairs : 0});
  }

  // Fixed budget: the best-so-far after floor(fraction * B) evaluations.
  for (const double fraction : options.budget_fractions) {
    FixedBudgetRow row;
    row.fraction = fraction;
    row.evaluations = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::floor(fraction * static_cast<double>(p.budget))));
    std::vector<double> best(n, kInfinity);
    for (std::size_t t = 0; t < n; ++t) {
      for (const auto& point : trials[t]->result.trace) {
        if (point.evaluations > row.evaluations) break;
        best[t] = point.best_value;
      }
    }
    const auto quartiles = Quantiles(best, std::vector<double>{0.5, 0.25, 0.75});
    row.median = quartiles[0];
    row.q1 = quartiles[1];
    row.q3 = quartiles[2];
    cell.fixed_budget.push_back(row);
  }
  return cell;
}

// Aggregated ECDFs and AUCs over problems, on the budget / dimension axis. `reached[p][c]`:
// the reached runtimes of report.problems[p].cells[c].
void Aggregate(AnytimeReport& report, const std::vector<std::string>& algorithms,
               const std::vector<std::vector<ReachedRuntimes>>& reached) {
  double low = kInfinity, high = 0;
  for (const auto& p : report.problems) {
    low = std::min(low, 1.0 / p.dimension);
    high = std::max(high, static_cast<double>(std::max<std::int64_t>(p.budget, 1)) / p.dimension);
  }
  report.budget_per_dimension_low = low;
  report.budget_per_dimension_high = high;
  const std::vector<double> grid =
      high > low ? LogSpaced(low, high, report.options.ecdf_points) : std::vector<double>{low};
  const double log_range = std::log10(high) - std::log10(low);
  for (const auto& algorithm : algorithms) {
    AggregatedEcdf agg;
    agg.algorithm = algorithm;
    std::vector<double> fractions(grid.size(), 0);
    double auc = 0;
    for (std::size_t pi = 0; pi < report.problems.size(); ++pi) {
      const auto& p = report.problems[pi];
      const auto cell = std::find_if(p.cells.begin(), p.cells.end(), [&](const AnytimeCell& c) {
        return c.algorithm == algorithm;
      });
      if (cell == p.cells.end()) continue;
      ++agg.problems;
      // The pairs' runtimes per dimension, ascending, each distinct one with its count.
      const ReachedRuntimes& r = reached[pi][cell - p.cells.begin()];
      std::vector<double> per_dimension;
      std::vector<std::int64_t> at_most = {0};  // pairs below index i
      for (std::size_t i = 0; i < r.runtimes.size(); ++i) {
        per_dimension.push_back(static_cast<double>(r.runtimes[i]) / p.dimension);
        at_most.push_back(at_most.back() + r.counts[i]);
      }
      for (std::size_t g = 0; g < grid.size(); ++g) {
        const auto index = std::upper_bound(per_dimension.begin(), per_dimension.end(), grid[g]) -
                           per_dimension.begin();
        fractions[g] += static_cast<double>(at_most[index]) / r.pairs;
      }
      // Added pair by pair in ascending order, as the sum over the sorted pairs is defined.
      double sum = 0;
      for (std::size_t i = 0; i < per_dimension.size(); ++i) {
        const double x = per_dimension[i];
        const double term = log_range > 0 ? (std::log10(high) - std::log10(x)) / log_range : 1.0;
        for (std::int64_t c = 0; c < r.counts[i]; ++c) sum += term;
      }
      auc += sum / r.pairs;
    }
    if (agg.problems == 0) continue;
    for (std::size_t g = 0; g < grid.size(); ++g) {
      agg.ecdf.push_back({grid[g], fractions[g] / agg.problems});
    }
    agg.auc = auc / agg.problems;
    report.aggregated.push_back(std::move(agg));
  }
  std::stable_sort(report.aggregated.begin(), report.aggregated.end(),
                   [](const AggregatedEcdf& a, const AggregatedEcdf& b) { return a.auc > b.auc; });
  for (std::size_t i = 0; i < report.aggregated.size(); ++i) {
    report.aggregated[i].rank = static_cast<int>(i) + 1;
  }
}

std::string DeltaName(double delta) { return fmt::format("{:.3g}", delta); }

// A fixed-budget row's quartiles, by name: report.json's fields, summary.csv's
// fixed_budget_NAME rows.
constexpr std::pair<const char*, double FixedBudgetRow::*> kFixedBudgetQuartiles[] = {
    {"median", &FixedBudgetRow::median}, {"q1", &FixedBudgetRow::q1}, {"q3", &FixedBudgetRow::q3}};

std::string TargetName(const AnytimeProblem& problem, const TargetErt& e) {
  return std::isnan(e.delta) ? fmt::format("target={}", Number(e.target))
                             : fmt::format("delta={}", DeltaName(e.delta));
  (void)problem;
}

std::string ReferenceText(const AnytimeProblem& p) {
  if (p.reference_source == ToString(ReferenceSource::kReference)) {
    return fmt::format("f_ref = {} (the UB of the problem's certified reference)",
                       Number(p.reference_value));
  }
  return p.reference_source == ToString(ReferenceSource::kBestKnown)
             ? fmt::format("f_ref = {} (the problem's best-known value)", Number(p.reference_value))
             : fmt::format("f_ref = {} (the best value found in this folder: no best-known value)",
                           Number(p.reference_value));
}

}  // namespace

int DimensionOf(const ResultFolder& folder, const std::string& problem,
                const std::vector<const TrialRecord*>& trials) {
  const auto& manifest = folder.manifest;
  if (manifest.is_object() && manifest.contains("problem_info") &&
      manifest["problem_info"].is_object() && manifest["problem_info"].contains(problem)) {
    const auto& info = manifest["problem_info"][problem];
    if (info.is_object() && info.contains("dimension") && info["dimension"].is_number_integer()) {
      return std::max(1, info["dimension"].get<int>());
    }
  }
  for (const auto* record : trials) {
    if (!record->result.best_point.empty()) {
      return static_cast<int>(record->result.best_point.size());
    }
  }
  return 1;
}

std::string_view ToString(TargetSpec::Kind kind) {
  return kind == TargetSpec::Kind::kRelative ? "relative" : "absolute";
}

void TargetSpec::Validate() const {
  if (values.empty()) throw InputError("targets: the list is empty; give at least one target");
  for (const double v : values) {
    if (!std::isfinite(v)) {
      throw InputError(fmt::format("targets: {} is not finite; every target must be", Number(v)));
    }
    if (kind == Kind::kRelative && !(v > 0)) {
      throw InputError(fmt::format("targets: relative delta {} must be > 0", Number(v)));
    }
  }
}

TargetSpec DefaultTargets() {
  TargetSpec spec;
  for (int i = 0; i <= 50; ++i) spec.values.push_back(std::pow(10.0, 1.0 - 0.1 * i));
  return spec;
}

TargetSpec BbobTargets() {
  TargetSpec spec;
  for (int i = 0; i <= 50; ++i) spec.values.push_back(std::pow(10.0, 2.0 - 0.2 * i));
  return spec;
}

TargetSpec ParseTargets(std::string_view text) {
  if (text == "bbob") return BbobTargets();
  TargetSpec spec;
  std::string_view body;
  if (text.starts_with("rel:")) {
    spec.kind = TargetSpec::Kind::kRelative;
  } else if (text.starts_with("abs:")) {
    spec.kind = TargetSpec::Kind::kAbsolute;
  } else {
    throw InputError(fmt::format(
        "--targets '{}': must start with 'rel:' (relative deltas) or 'abs:' (target values), "
        "or be 'bbob' (COCO's), e.g. rel:10..1e-4:51 or abs:170,165",
        text));
  }
  body = text.substr(4);
  if (const auto dots = body.find(".."); dots != std::string_view::npos) {
    const auto colon = body.find(':', dots);
    if (colon == std::string_view::npos) {
      throw InputError(fmt::format("--targets '{}': a range is FROM..TO:COUNT", text));
    }
    const double from = ParseNumber(body.substr(0, dots), text);
    const double to = ParseNumber(body.substr(dots + 2, colon - dots - 2), text);
    const double count = ParseNumber(body.substr(colon + 1), text);
    if (!(from > 0) || !(to > 0) || !std::isfinite(from) || !std::isfinite(to)) {
      throw InputError(fmt::format("--targets '{}': a range's ends must be finite and > 0", text));
    }
    if (!(count >= 2 && count <= 10000) || count != std::floor(count)) {
      throw InputError(fmt::format("--targets '{}': COUNT must be an integer in [2, 10000]", text));
    }
    spec.values = LogSpaced(from, to, static_cast<int>(count));
  } else {
    std::size_t start = 0;
    while (start <= body.size()) {
      const auto comma = body.find(',', start);
      const auto end = comma == std::string_view::npos ? body.size() : comma;
      if (end > start) spec.values.push_back(ParseNumber(body.substr(start, end - start), text));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  }
  spec.Validate();
  return spec;
}

void AnytimeOptions::Validate() const {
  targets.Validate();
  if (bootstrap_samples < 1 || bootstrap_samples > 1000000) {
    throw InputError(
        fmt::format("anytime.bootstrap_samples = {}: must be in [1, 1000000]", bootstrap_samples));
  }
  if (!(confidence > 0 && confidence < 1)) {
    throw InputError(fmt::format("anytime.confidence = {}: must be in (0, 1)", confidence));
  }
  if (ecdf_points < 2) {
    throw InputError(fmt::format("anytime.ecdf_points = {}: must be >= 2", ecdf_points));
  }
  for (const double f : budget_fractions) {
    if (!(f > 0 && f <= 1)) {
      throw InputError(fmt::format("anytime.budget_fractions: {} must be in (0, 1]", f));
    }
  }
}

std::vector<double> AbsoluteTargets(const TargetSpec& spec, double reference_value) {
  std::vector<double> targets;
  for (const double v : spec.values) {
    if (spec.kind == TargetSpec::Kind::kAbsolute) {
      targets.push_back(v);
    } else {
      const double scale = reference_value == 0 ? 1.0 : std::fabs(reference_value);
      targets.push_back(reference_value + v * scale);
    }
  }
  return targets;
}

std::vector<double> TrialAucs(const std::vector<const TrialRecord*>& trials,
                              const std::vector<double>& targets, std::int64_t budget) {
  std::vector<double> sorted = targets;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  std::vector<double> aucs;
  for (const auto* record : trials) aucs.push_back(TrialAuc(Runtimes(*record, sorted), budget));
  return aucs;
}

AnytimeReport BuildAnytime(const ResultFolder& folder, const AnytimeOptions& options) {
  options.Validate();
  const std::string where = (folder.path / "trials.jsonl").string();
  if (folder.trials.empty()) {
    throw InputError(fmt::format("{}: no finished trial: no anytime performance", where));
  }
  bool any_trace = false;
  for (const auto& record : folder.trials) any_trace = any_trace || !record.result.trace.empty();
  if (!any_trace) {
    throw InputError(fmt::format(
        "{}: no trial has a trace (field trace): the anytime analysis needs the improvement "
        "traces",
        where));
  }
  AnytimeReport report;
  report.options = options;
  std::vector<std::vector<ReachedRuntimes>> reached;  // per reported problem, per cell
  const TrialsByCell by_cell(folder);
  for (const auto& label : folder.problems) {
    AnytimeProblem p;
    p.label = label;
    std::vector<std::pair<std::string, std::vector<const TrialRecord*>>> cells;
    for (const auto& algorithm : folder.algorithms) {
      auto trials = by_cell.Of(label, algorithm);
      if (trials.empty()) continue;
      for (const auto* record : trials) p.budget = std::max(p.budget, record->result.evaluations);
      cells.emplace_back(algorithm, std::move(trials));
    }
    if (cells.empty()) continue;
    p.dimension = DimensionOf(folder, label, cells.front().second);
    const ProblemReference reference = ReferenceOf(folder, label);  // success.h
    p.reference_value = reference.value;
    p.reference_source = ToString(reference.source);
    if (options.targets.kind == TargetSpec::Kind::kRelative && !std::isfinite(p.reference_value)) {
      throw InputError(
          fmt::format("{}: problem {}: reference value {} is not finite: no relative "
                      "targets (give absolute ones with --targets abs:...)",
                      where, label, Number(p.reference_value)));
    }
    // Targets from the easiest (largest) down; deltas in the same order.
    std::vector<double> deltas;
    std::vector<std::size_t> order(options.targets.values.size());
    std::iota(order.begin(), order.end(), 0);
    const auto absolute = AbsoluteTargets(options.targets, p.reference_value);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return absolute[a] > absolute[b]; });
    for (const std::size_t i : order) {
      p.targets.push_back(absolute[i]);
      if (options.targets.kind == TargetSpec::Kind::kRelative) {
        deltas.push_back(options.targets.values[i]);
      }
    }
    auto& problem_reached = reached.emplace_back(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      p.cells.push_back(BuildCell(label, cells[c].first, cells[c].second, p, deltas, options,
                                  problem_reached[c]));
    }
    report.problems.push_back(std::move(p));
  }
  Aggregate(report, folder.algorithms, reached);
  return report;
}

std::string FormatAnytimeMarkdown(const AnytimeReport& report) {
  const auto& o = report.options;
  std::string out = fmt::format(
      "\n## Anytime performance\n\n"
      "From the trials' improvement traces. Targets: {}. ERT = evaluations spent by all trials "
      "until they reached the target (their whole run when they never did) / successes; the "
      "interval is a {:g}% bootstrap percentile interval over {} resamples of the trials (seed "
      "{}). AUC: the area under the runtime ECDF of (trial, target) pairs over log10(evaluations) "
      "from 1 to the problem's budget B, normalised to [0, 1].\n",
      o.targets.kind == TargetSpec::Kind::kRelative
          ? fmt::format("{} relative deltas from {} to {}: f_ref + delta |f_ref|",
                        o.targets.values.size(), DeltaName(o.targets.values.front()),
                        DeltaName(o.targets.values.back()))
          : fmt::format("{} absolute values", o.targets.values.size()),
      100 * o.confidence, o.bootstrap_samples, o.bootstrap_seed);
  for (const auto& p : report.problems) {
    out +=
        fmt::format("\n### {}: fixed-target ERT\n\n{}; budget B = {} evaluations; dimension {}.\n",
                    p.label, ReferenceText(p), p.budget, p.dimension);
    // A readable subset of the targets: about six, evenly through the list, the last always.
    std::vector<std::size_t> shown;
    const std::size_t k = p.targets.size(), step = std::max<std::size_t>(1, (k + 4) / 6);
    for (std::size_t i = 0; i < k; i += step) shown.push_back(i);
    if (shown.back() != k - 1) shown.push_back(k - 1);
    out += "\n| algorithm | AUC |";
    std::string rule = "|---|---:|";
    for (const std::size_t i : shown) {
      const auto& e = p.cells.front().ert[i];
      out += std::isnan(e.delta) ? fmt::format(" f <= {} |", Number(e.target))
                                 : fmt::format(" delta {} |", DeltaName(e.delta));
      rule += "---:|";
    }
    out += "\n" + rule + "\n";
    for (const auto& cell : p.cells) {
      out += fmt::format("| {} | {:.3f} |", cell.algorithm, cell.auc);
      for (const std::size_t i : shown) {
        const auto& e = cell.ert[i];
        out += e.successes == 0 ? fmt::format(" inf (0/{}) |", e.trials)
                                : fmt::format(" {} [{}, {}] ({}/{}) |", ShortNumber(e.ert),
                                              ShortNumber(e.ci_low), ShortNumber(e.ci_high),
                                              e.successes, e.trials);
      }
      out += "\n";
    }
    out += "\nFixed budget: median [q1, q3] of the best-so-far value.\n\n| algorithm |";
    rule = "|---|";
    for (const auto& row : p.cells.front().fixed_budget) {
      out += fmt::format(" {:g}% B ({} evals) |", 100 * row.fraction, row.evaluations);
      rule += "---:|";
    }
    out += "\n" + rule + "\n";
    for (const auto& cell : p.cells) {
      out += fmt::format("| {} |", cell.algorithm);
      for (const auto& row : cell.fixed_budget) {
        out += fmt::format(" {} [{}, {}] |", Number(row.median), Number(row.q1), Number(row.q3));
      }
      out += "\n";
    }
  }
  out += fmt::format(
      "\n### AUC ranking over problems\n\n"
      "Area under the ECDF aggregated over problems (each problem weighted equally), on "
      "log10(evaluations / dimension) from {} to {}, normalised to [0, 1]; targets relative to "
      "each problem's f_ref as stated above.\n\n| rank | algorithm | problems | AUC |\n"
      "|---:|---|---:|---:|\n",
      Number(report.budget_per_dimension_low), Number(report.budget_per_dimension_high));
  for (const auto& agg : report.aggregated) {
    out +=
        fmt::format("| {} | {} | {} | {:.4f} |\n", agg.rank, agg.algorithm, agg.problems, agg.auc);
  }
  return out;
}

std::string FormatAnytimeCsvRows(const AnytimeReport& report) {
  std::string out;
  for (const auto& p : report.problems) {
    for (const auto& cell : p.cells) {
      const auto row = [&](const std::string& statistic, double value) {
        out += fmt::format("{},{},{},{}\n", CsvField(p.label), CsvField(cell.algorithm), statistic,
                           CsvNumber(value));
      };
      row("ecdf_auc", cell.auc);
      for (const auto& e : cell.ert) {
        const std::string t = TargetName(p, e);
        row(fmt::format("ert[{}]", t), e.ert);
        row(fmt::format("ert_ci_low[{}]", t), e.ci_low);
        row(fmt::format("ert_ci_high[{}]", t), e.ci_high);
        row(fmt::format("ert_successes[{}]", t), e.successes);
      }
      for (const auto& point : cell.ecdf)
        row(fmt::format("ecdf[budget={}]", point.budget), point.fraction);
      for (const auto& fb : cell.fixed_budget) {
        for (const auto& [name, field] : kFixedBudgetQuartiles)
          row(fmt::format("fixed_budget_{}[budget={}]", name, fb.evaluations), fb.*field);
      }
    }
  }
  for (const auto& agg : report.aggregated) {
    out +=
        fmt::format("all,{},ecdf_auc_aggregated,{}\n", CsvField(agg.algorithm), CsvNumber(agg.auc));
    out += fmt::format("all,{},ecdf_auc_rank,{}\n", CsvField(agg.algorithm), agg.rank);
  }
  return out;
}

nlohmann::json ToJson(const AnytimeReport& report) {
  const auto& o = report.options;
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& p : report.problems) {
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& cell : p.cells) {
      nlohmann::json ert = nlohmann::json::array();
      for (const auto& e : cell.ert) {
        ert.push_back({{"target", e.target},
                       {"delta", JsonNumber(e.delta)},
                       {"successes", e.successes},
                       {"trials", e.trials},
                       {"evaluations", e.evaluations},
                       {"ert", JsonNumber(e.ert)},
                       {"ci_low", JsonNumber(e.ci_low)},
                       {"ci_high", JsonNumber(e.ci_high)}});
      }
      nlohmann::json ecdf = nlohmann::json::array();
      for (const auto& point : cell.ecdf) ecdf.push_back({point.budget, point.fraction});
      nlohmann::json fixed = nlohmann::json::array();
      for (const auto& row : cell.fixed_budget) {
        nlohmann::json entry = {{"fraction", row.fraction}, {"evaluations", row.evaluations}};
        for (const auto& [name, field] : kFixedBudgetQuartiles)
          entry[name] = JsonNumber(row.*field);
        fixed.push_back(std::move(entry));
      }
      cells.push_back({{"algorithm", cell.algorithm},
                       {"trials", cell.trials},
                       {"auc", cell.auc},
                       {"trial_auc", cell.trial_auc},
                       {"runtimes", cell.runtimes},
                       {"ert", ert},
                       {"ecdf", ecdf},
                       {"fixed_budget", fixed}});
    }
    problems.push_back({{"label", p.label},
                        {"dimension", p.dimension},
                        {"reference_value", JsonNumber(p.reference_value)},
                        {"reference_source", p.reference_source},
                        {"budget", p.budget},
                        {"targets", p.targets},
                        {"cells", cells}});
  }
  nlohmann::json aggregated = nlohmann::json::array();
  for (const auto& agg : report.aggregated) {
    nlohmann::json ecdf = nlohmann::json::array();
    for (const auto& point : agg.ecdf) ecdf.push_back({point.budget, point.fraction});
    aggregated.push_back({{"algorithm", agg.algorithm},
                          {"problems", agg.problems},
                          {"auc", agg.auc},
                          {"rank", agg.rank},
                          {"ecdf", ecdf}});
  }
  return {
      {"targets", {{"kind", std::string(ToString(o.targets.kind))}, {"values", o.targets.values}}},
      {"bootstrap",
       {{"samples", o.bootstrap_samples},
        {"seed", o.bootstrap_seed},
        {"confidence", o.confidence}}},
      {"budget_fractions", o.budget_fractions},
      {"ecdf_budget", "evaluations per problem; evaluations / dimension aggregated"},
      {"budget_per_dimension", {report.budget_per_dimension_low, report.budget_per_dimension_high}},
      {"problems", problems},
      {"aggregated", aggregated}};
}

}  // namespace trajbench
