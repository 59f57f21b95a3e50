// The comparison's verdict for machines: JSON (`trajbench compare --json`) and JUnit XML
// (`--junit`), so that CI systems list each problem x algorithm as a test case.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <map>

#include "format.h"
#include "trajbench/results/compare.h"

namespace trajbench {
namespace {

using detail::JsonNumber;
using detail::Number;

using detail::ToJson;

nlohmann::json ToJson(const MannWhitneyResult& test, double p_holm) {
  return {{"u", test.u},
          {"p_value", test.p_value},
          {"p_holm", p_holm},
          {"method", std::string(ToString(test.method))}};
}

nlohmann::json ToJson(const RateComparison& r) {
  return {{"base", r.base_count},       {"base_trials", r.base_trials}, {"new", r.new_count},
          {"new_trials", r.new_trials}, {"p_value", r.p_value},         {"p_holm", r.p_holm},
          {"regression", r.regression}};
}

nlohmann::json ToJson(const FolderSummary& f) {
  return {{"path", f.path},
          {"spec_name", f.spec_name},
          {"spec_hash", f.spec_hash},
          {"git_commit", f.git_commit},
          {"trials", f.trials}};
}

std::string Xml(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// What regressed in a statistical cell, one clause per test that failed.
std::string RegressionText(const CellComparison& c) {
  std::string text;
  const auto add = [&](const std::string& clause) { text += (text.empty() ? "" : "; ") + clause; };
  if (c.quality_regression) {
    add(fmt::format("quality: median {} -> {}, A12 {:.3f}, p (Holm) {:.3g}",
                    Number(c.base_values.median), Number(c.new_values.median), c.effect.a12,
                    c.worse_p_holm));
  }
  if (c.feasibility.regression) {
    add(fmt::format("feasibility {}/{} -> {}/{}, p (Holm) {:.3g}", c.feasibility.base_count,
                    c.feasibility.base_trials, c.feasibility.new_count, c.feasibility.new_trials,
                    c.feasibility.p_holm));
  }
  if (c.success.regression) {
    add(fmt::format("success {}/{} -> {}/{}, p (Holm) {:.3g}", c.success.base_count,
                    c.success.base_trials, c.success.new_count, c.success.new_trials,
                    c.success.p_holm));
  }
  if (c.anytime.regression) {
    add(fmt::format("anytime: mean AUC {:.4f} -> {:.4f}, A12 {:.3f}, p (Holm) {:.3g}",
                    c.anytime.base_auc.mean, c.anytime.new_auc.mean, c.anytime.effect.a12,
                    c.anytime.p_holm));
  }
  return text;
}

}  // namespace

nlohmann::json ToJson(const Comparison& c) {
  const CompareOptions& o = c.options;
  nlohmann::json out = {
      {"verdict", c.Failed()
                      ? (c.mode == CompareMode::kExact ? "behaviour_changed" : "regression")
                      : (c.mode == CompareMode::kExact ? "no_behaviour_change" : "no_regression")},
      {"exit_code", c.ExitCode()},
      {"mode", std::string(ToString(c.mode))},
      {"mode_reason", c.mode_reason},
      {"base", ToJson(c.base)},
      {"new", ToJson(c.candidate)},
      {"options",
       {{"alpha", o.alpha},
        {"a12_threshold", o.a12_threshold},
        {"median_loss", o.median_loss},
        {"auc_loss", o.auc_loss},
        {"success_relative", o.success.relative},
        {"success_absolute", o.success.absolute}}}};
  nlohmann::json gaps = nlohmann::json::array();
  for (const auto& g : c.gaps) {
    gaps.push_back({{"problem", g.problem},
                    {"algorithm", g.algorithm},
                    {"base_ub", JsonNumber(g.base_ub)},
                    {"new_ub", JsonNumber(g.new_ub)},
                    {"base_gap_median", JsonNumber(g.base_gap_median)},
                    {"new_gap_median", JsonNumber(g.new_gap_median)},
                    {"base_gap_best", JsonNumber(g.base_gap_best)},
                    {"new_gap_best", JsonNumber(g.new_gap_best)}});
  }
  out["gaps"] = gaps;
  if (c.mode == CompareMode::kExact) {
    nlohmann::json changes = nlohmann::json::array();
    for (const auto& t : c.exact.changes) {
      changes.push_back({{"problem", t.problem},
                         {"algorithm", t.algorithm},
                         {"trial", t.trial},
                         {"kind", std::string(ToString(t.kind))},
                         {"fields", t.fields},
                         {"base_value", JsonNumber(t.base_value)},
                         {"new_value", JsonNumber(t.new_value)}});
    }
    out["exact"] = {{"base_trials", c.exact.base_trials},
                    {"new_trials", c.exact.new_trials},
                    {"identical", c.exact.identical},
                    {"changes", changes}};
    return out;
  }
  const StatisticalComparison& s = c.statistical;
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& cell : s.cells) {
    const auto& a = cell.anytime;
    nlohmann::json anytime = {{"tested", a.tested}, {"note", a.note}};
    if (a.tested) {
      anytime.update({{"base_auc", ToJson(a.base_auc)},
                      {"new_auc", ToJson(a.new_auc)},
                      {"drop_test", ToJson(a.drop_test, a.p_holm)},
                      {"a12", a.effect.a12},
                      {"magnitude", std::string(ToString(a.effect.magnitude))},
                      {"regression", a.regression}});
    }
    cells.push_back({{"problem", cell.problem},
                     {"algorithm", cell.algorithm},
                     {"verdict", std::string(ToString(cell.verdict))},
                     {"reference_value", JsonNumber(cell.reference_value)},
                     {"base_values", ToJson(cell.base_values)},
                     {"new_values", ToJson(cell.new_values)},
                     {"median_change", JsonNumber(cell.median_change)},
                     {"worse_test", ToJson(cell.worse_test, cell.worse_p_holm)},
                     {"better_test", ToJson(cell.better_test, cell.better_p_holm)},
                     {"a12", cell.effect.a12},
                     {"magnitude", std::string(ToString(cell.effect.magnitude))},
                     {"min_p_value", cell.min_p_value},
                     {"quality_regression", cell.quality_regression},
                     {"quality_improvement", cell.quality_improvement},
                     {"feasibility", ToJson(cell.feasibility)},
                     {"success", ToJson(cell.success)},
                     {"anytime", anytime},
                     {"base_failed", cell.base_failed},
                     {"new_failed", cell.new_failed},
                     {"new_failure_messages", cell.new_failure_messages}});
  }
  out["statistical"] = {{"cells", cells},
                        {"only_in_base", s.only_in_base},
                        {"only_in_new", s.only_in_new},
                        {"underpowered", s.underpowered}};
  return out;
}

std::string FormatJunit(const Comparison& c) {
  struct Case {
    std::string problem, algorithm, failure, detail;
  };
  std::vector<Case> cases;
  if (c.mode == CompareMode::kExact) {
    // One case per problem x algorithm of either folder; a failure lists its changed trials.
    std::map<std::pair<std::string, std::string>, std::vector<const TrialChange*>> changes;
    for (const auto& t : c.exact.changes) changes[{t.problem, t.algorithm}].push_back(&t);
    for (const auto& key : c.exact.cells) {
      Case k{key.first, key.second, "", ""};
      if (const auto it = changes.find(key); it != changes.end()) {
        k.failure = fmt::format("{} trial(s) changed or missing", it->second.size());
        for (const auto* t : it->second) {
          k.detail += fmt::format(
              "trial {}: {}{}\n", t->trial, ToString(t->kind),
              t->fields.empty() ? "" : ": " + fmt::format("{}", fmt::join(t->fields, ", ")));
        }
      }
      cases.push_back(std::move(k));
    }
  } else {
    for (const auto& cell : c.statistical.cells) {
      Case k{cell.problem, cell.algorithm, "", ""};
      if (cell.verdict == CellVerdict::kRegression) {
        k.failure = "regression";
        k.detail = RegressionText(cell);
      }
      cases.push_back(std::move(k));
    }
  }
  int failures = 0;
  for (const auto& k : cases) failures += k.failure.empty() ? 0 : 1;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"trajbench compare\" tests=\"{0}\" failures=\"{1}\">\n"
      "  <testsuite name=\"trajbench compare ({2})\" tests=\"{0}\" failures=\"{1}\" errors=\"0\" "
      "skipped=\"0\">\n",
      cases.size(), failures, ToString(c.mode));
  out += fmt::format(
      "    <properties>\n      <property name=\"base\" value=\"{}\"/>\n"
      "      <property name=\"new\" value=\"{}\"/>\n"
      "      <property name=\"mode_reason\" value=\"{}\"/>\n    </properties>\n",
      Xml(c.base.path), Xml(c.candidate.path), Xml(c.mode_reason));
  for (const auto& k : cases) {
    out += fmt::format("    <testcase classname=\"trajbench.compare.{}\" name=\"{} / {}\"",
                       Xml(k.problem), Xml(k.problem), Xml(k.algorithm));
    if (k.failure.empty()) {
      out += "/>\n";
    } else {
      out += fmt::format(
          ">\n      <failure message=\"{}\" type=\"{}\">{}</failure>\n    </testcase>\n",
          Xml(k.detail.empty() ? k.failure : k.detail), Xml(k.failure), Xml(k.detail));
    }
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace trajbench
