#include "trajbench/results/ioh_export.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "trajbench/core/error.h"
#include "trajbench/results/anytime.h"

namespace trajbench {
namespace {

// The rules an exported folder must meet, each from what IOHexperimenter's analyzer logger
// (include/ioh/logger/analyzer.hpp, flatfile.hpp, properties.hpp; 0.3.23) writes and what
// IOHanalyzer's reader (R/readFiles.R: read_index_file__json, check_format, read_IOH_v1plus;
// 0.1.8.11) needs. Written from those rules, not from either program's code.

std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> Fields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> fields;
  for (std::string field; in >> field;) fields.push_back(field);
  return fields;
}

// compareVersion(version, "0.3.3") >= 0, the reader's test for the JSON format.
bool AtLeast033(const std::string& version) {
  std::vector<int> parts;
  std::istringstream in(version);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(std::stoi(part));
  const std::vector<int> minimum = {0, 3, 3};
  return !std::lexicographical_compare(parts.begin(), parts.end(), minimum.begin(), minimum.end());
}

bool HasDigit(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// What a checked run holds, for the tests to compare with the trial it came from.
struct CheckedRun {
  nlohmann::json meta;                    // the run's entry in the meta file
  std::vector<std::int64_t> evaluations;  // its .dat rows
  std::vector<double> values;
};

// Checks one meta file and its .dat file field by field; returns the runs in file order.
std::vector<CheckedRun> CheckMetaFile(const std::filesystem::path& meta_path) {
  SCOPED_TRACE(meta_path.string());
  std::vector<CheckedRun> checked;
  const auto meta = nlohmann::json::parse(std::ifstream(meta_path));
  // The logger's keys, each of its type.
  const std::vector<std::string> keys = {
      "version",      "suite",     "function_id",           "function_name",
      "maximization", "algorithm", "experiment_attributes", "run_attributes",
      "attributes",   "scenarios"};
  EXPECT_EQ(meta.size(), keys.size());
  for (const auto& key : keys) EXPECT_TRUE(meta.contains(key)) << key;
  EXPECT_TRUE(meta["version"].is_string());
  EXPECT_TRUE(AtLeast033(meta["version"].get<std::string>())) << meta["version"];
  EXPECT_TRUE(meta["suite"].is_string());
  EXPECT_TRUE(meta["function_id"].is_number_unsigned());
  EXPECT_TRUE(meta["function_name"].is_string());
  EXPECT_EQ(meta["maximization"], false);
  EXPECT_TRUE(meta["algorithm"].is_object());
  EXPECT_EQ(meta["algorithm"].size(), 2u);
  EXPECT_TRUE(meta["algorithm"]["name"].is_string());
  EXPECT_TRUE(meta["algorithm"]["info"].is_string());
  // Experiment attributes: one-key objects with string values.
  for (const auto& attribute : meta["experiment_attributes"]) {
    EXPECT_TRUE(attribute.is_object() && attribute.size() == 1) << attribute;
    EXPECT_TRUE(attribute.begin()->is_string()) << attribute;
  }
  // Run attribute names: strings, sorted (the logger's std::map keys), no repeats.
  const auto& run_attributes = meta["run_attributes"];
  std::vector<std::string> names;
  for (const auto& name : run_attributes) {
    EXPECT_TRUE(name.is_string());
    names.push_back(name.get<std::string>());
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  // The .dat columns: the reader needs "raw_y", and takes "evaluations" from the file.
  EXPECT_EQ(meta["attributes"], nlohmann::json::array({"evaluations", "raw_y"}));

  const auto function_id = meta["function_id"].get<int>();
  for (const auto& scenario : meta["scenarios"]) {
    EXPECT_EQ(scenario.size(), 3u);
    EXPECT_TRUE(scenario["dimension"].is_number_unsigned());
    const int dimension = scenario["dimension"].get<int>();
    const std::string path = scenario["path"].get<std::string>();
    // data_f<id>_<name>/IOHprofiler_f<id>_DIM<d>.dat, relative to the meta file's folder.
    EXPECT_EQ(path.rfind(fmt::format("data_f{}_", function_id), 0), 0u) << path;
    EXPECT_TRUE(path.ends_with(fmt::format("/IOHprofiler_f{}_DIM{}.dat", function_id, dimension)))
        << path;
    const auto dat_path = meta_path.parent_path() / path;
    EXPECT_TRUE(std::filesystem::exists(dat_path)) << dat_path;

    // The .dat file: per run a header line (the attributes, space-separated), then rows of two
    // numbers. The reader finds the headers as the lines whose first field has no digit.
    const auto lines = ReadLines(dat_path);
    std::vector<std::size_t> headers;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (!HasDigit(Fields(lines[i]).at(0))) headers.push_back(i);
    }
    const auto& runs = scenario["runs"];
    EXPECT_EQ(headers.size(), runs.size());
    if (headers.size() != runs.size()) return checked;
    headers.push_back(lines.size());
    for (std::size_t r = 0; r < runs.size(); ++r) {
      SCOPED_TRACE(fmt::format("run {}", r));
      const auto& run = runs[r];
      EXPECT_EQ(lines[headers[r]], "evaluations raw_y");
      EXPECT_GT(headers[r + 1], headers[r] + 1) << "a header with no rows";
      CheckedRun c;
      c.meta = run;
      for (std::size_t i = headers[r] + 1; i < headers[r + 1]; ++i) {
        const auto fields = Fields(lines[i]);
        EXPECT_EQ(fields.size(), 2u) << lines[i];
        if (fields.size() != 2) continue;
        c.evaluations.push_back(std::stoll(fields[0]));
        EXPECT_EQ(std::to_string(c.evaluations.back()), fields[0]) << "an integer count";
        c.values.push_back(fields[1] == "None" ? INFINITY
                                               : std::strtod(fields[1].c_str(), nullptr));
      }
      EXPECT_TRUE(std::is_sorted(c.evaluations.begin(), c.evaluations.end()));
      EXPECT_EQ(std::adjacent_find(c.evaluations.begin(), c.evaluations.end()),
                c.evaluations.end());
      EXPECT_GE(c.evaluations.front(), 1);

      // The run's entry: instance, evals (the last row's count), best {evals, y, x}, then one
      // field per run attribute name.
      EXPECT_EQ(run.size(), 3 + names.size()) << run;
      EXPECT_TRUE(run["instance"].is_number_unsigned());
      EXPECT_EQ(run["evals"], c.evaluations.back());
      const auto& best = run["best"];
      EXPECT_EQ(best.size(), 3u);
      EXPECT_EQ(best["x"].size(), static_cast<std::size_t>(dimension));
      // best.y is the file's minimum, first reached at best.evals.
      const auto first_min = std::min_element(c.values.begin(), c.values.end());
      EXPECT_EQ(best["y"].get<double>(), *first_min);
      EXPECT_EQ(best["evals"], c.evaluations[first_min - c.values.begin()]);
      for (const auto& name : names) EXPECT_TRUE(run.contains(name)) << name;
      checked.push_back(std::move(c));
    }
  }
  return checked;
}

// The trials, as trajbench's anytime analysis reads them, against the runs the checker read.
void ExpectRunsAreTheTrials(const std::vector<CheckedRun>& runs,
                            const std::vector<const TrialRecord*>& trials) {
  ASSERT_EQ(runs.size(), trials.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const TrialRecord& t = *trials[i];
    const CheckedRun& run = runs[i];
    SCOPED_TRACE(fmt::format("trial {}", t.trial));
    EXPECT_EQ(run.meta["trial"], t.trial);
    // The seed as decimal text: a 64-bit value a double would round.
    EXPECT_EQ(run.meta["seed"], std::to_string(t.seed));
    EXPECT_EQ(run.meta["termination"], ToString(t.result.termination));
    EXPECT_EQ(run.meta["evals"], t.result.evaluations);
    // Each improvement is a row with its value read back exactly, then the last evaluation.
    const auto& trace = t.result.trace;
    ASSERT_GE(run.evaluations.size(), trace.size());
    for (std::size_t k = 0; k < trace.size(); ++k) {
      EXPECT_EQ(run.evaluations[k], trace[k].evaluations);
      EXPECT_EQ(run.values[k], trace[k].best_value);
    }
    EXPECT_EQ(run.evaluations.size(),
              trace.size() + (trace.back().evaluations < t.result.evaluations ? 1 : 0));
  }
}

std::filesystem::path Scratch(const std::string& name) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("trajbench_ioh_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  return out;
}

TrialRecord Trial(const std::string& problem, const std::string& algorithm, int trial) {
  TrialRecord record;
  record.problem = problem;
  record.algorithm = algorithm;
  record.trial = trial;
  record.seed = 2138519807339489987ull + trial;  // above 2^53: no double holds it
  record.result.best_point = {0.5, 0.25};
  record.result.best_value = 2.0 - trial;
  record.result.evaluations = 100;
  record.result.termination = Termination::kBudgetExhausted;
  record.result.trace = {{1, 10.0}, {40, 2.0 - trial}};
  return record;
}

TEST(ExportIoh, WritesTheLoggersFormatPerAlgorithmAndProblem) {
  ResultFolder folder;
  folder.problems = {"delta2d", "maze 2d"};
  folder.algorithms = {"GA", "PSO"};
  folder.info.spec_hash = "abc";
  for (int t = 0; t < 2; ++t) {
    folder.trials.push_back(Trial("delta2d", "GA", t));
    folder.trials.push_back(Trial("maze 2d", "PSO", t));
  }
  folder.trials.back().result.evaluations = 40;  // stopped at its last improvement
  const auto out = Scratch("format");
  const IohExportSummary summary = ExportIoh(folder, out);
  EXPECT_EQ(summary.runs, 4);
  EXPECT_EQ(summary.trials_left_out, 0);

  const auto meta_path = out / "PSO" / "IOHprofiler_f2_maze_2d.json";
  ASSERT_TRUE(std::filesystem::exists(meta_path));
  EXPECT_FALSE(std::filesystem::exists(out / "PSO" / "IOHprofiler_f1_delta2d.json"));
  const auto runs = CheckMetaFile(meta_path);
  ExpectRunsAreTheTrials(runs, folder.TrialsOf("maze 2d", "PSO"));
  ExpectRunsAreTheTrials(CheckMetaFile(out / "GA" / "IOHprofiler_f1_delta2d.json"),
                         folder.TrialsOf("delta2d", "GA"));

  const auto meta = nlohmann::json::parse(std::ifstream(meta_path));
  EXPECT_EQ(meta["version"], "0.3.23");
  EXPECT_EQ(meta["function_id"], 2);
  EXPECT_EQ(meta["function_name"], "maze 2d");
  EXPECT_EQ(meta["algorithm"]["name"], "PSO");
  EXPECT_EQ(meta["scenarios"][0]["path"], "data_f2_maze_2d/IOHprofiler_f2_DIM2.dat");
  EXPECT_EQ(meta["run_attributes"], nlohmann::json::array({"seed", "termination", "trial"}));
  EXPECT_EQ(meta["experiment_attributes"],
            nlohmann::json::parse(R"([{"trajbench_spec_hash": "abc"}, {"reference_value": "1"},
                                      {"reference_source": "best_found"}])"));
  const auto& run = meta["scenarios"][0]["runs"][1];
  EXPECT_EQ(run["seed"], "2138519807339489988");
  EXPECT_EQ(run["termination"], "budget_exhausted");
  EXPECT_EQ(run["best"], nlohmann::json::parse(R"({"evals": 40, "y": 1.0, "x": [0.5, 0.25]})"));
  // The exact text: a header per run, the second run with no row after its last improvement.
  EXPECT_EQ(ReadLines(out / "PSO" / "data_f2_maze_2d" / "IOHprofiler_f2_DIM2.dat"),
            (std::vector<std::string>{"evaluations raw_y", "1 10", "40 2", "100 2",
                                      "evaluations raw_y", "1 10", "40 1"}));
  std::filesystem::remove_all(out);
}

TEST(ExportIoh, WritesValuesThatReadBackExactly) {
  ResultFolder folder;
  folder.problems = {"sphere"};
  folder.algorithms = {"GA"};
  TrialRecord record = Trial("sphere", "GA", 0);
  record.result.trace = {{1, 0.1 + 0.2}, {7, 3.0e-13}, {9, 1.0 / 3.0}};
  record.result.trace[2].best_value = 1e-300;
  record.result.best_value = 1e-300;
  folder.trials.push_back(record);
  const auto out = Scratch("exact");
  ExportIoh(folder, out);
  const auto runs = CheckMetaFile(out / "GA" / "IOHprofiler_f1_sphere.json");
  ExpectRunsAreTheTrials(runs, folder.TrialsOf("sphere", "GA"));
  std::filesystem::remove_all(out);
}

TEST(ExportIoh, CarriesTheReferenceBracketAndEachRunsGap) {
  ResultFolder folder;
  folder.problems = {"delta2d"};
  folder.algorithms = {"GA"};
  folder.info.spec_hash = "abc";
  ReferenceInfo r;
  r.lb = 0.5;
  r.ub = 0.8;
  r.certified = true;
  folder.info.problem_info["delta2d"].reference = r;
  for (int t = 0; t < 2; ++t) folder.trials.push_back(Trial("delta2d", "GA", t));  // 2, 1
  const auto out = Scratch("gap");
  ASSERT_EQ(ExportIoh(folder, out).runs, 2);
  const auto meta_path = out / "GA" / "IOHprofiler_f1_delta2d.json";
  CheckMetaFile(meta_path);
  const auto meta = nlohmann::json::parse(std::ifstream(meta_path));
  EXPECT_EQ(meta["experiment_attributes"], nlohmann::json::parse(R"([
      {"trajbench_spec_hash": "abc"}, {"reference_value": "0.8"},
      {"reference_source": "reference"}, {"reference_lb": "0.5"}, {"reference_ub": "0.8"},
      {"reference_certified": "true"}])"));
  EXPECT_EQ(meta["run_attributes"], nlohmann::json::array({"gap", "seed", "termination", "trial"}));
  const auto& runs = meta["scenarios"][0]["runs"];
  EXPECT_DOUBLE_EQ(runs[0]["gap"].get<double>(), (2.0 - 0.8) / 0.8);
  EXPECT_DOUBLE_EQ(runs[1]["gap"].get<double>(), (1.0 - 0.8) / 0.8);
  std::filesystem::remove_all(out);
}

TEST(ExportIoh, LeavesOutTrialsWithoutATracePoint) {
  ResultFolder folder;
  folder.problems = {"sphere"};
  folder.algorithms = {"GA"};
  folder.trials = {Trial("sphere", "GA", 0), Trial("sphere", "GA", 1)};
  folder.trials[0].result.trace.clear();
  folder.trials[0].result.termination = Termination::kFailed;
  const auto out = Scratch("empty");
  const IohExportSummary summary = ExportIoh(folder, out);
  EXPECT_EQ(summary.runs, 1);
  EXPECT_EQ(summary.trials_left_out, 1);
  const auto runs = CheckMetaFile(out / "GA" / "IOHprofiler_f1_sphere.json");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].meta["trial"], 1);
  std::filesystem::remove_all(out);
}

// The committed quick baseline (3 problems x 3 algorithms, real traces): every file of its
// export meets the format, and every run is its trial.
TEST(ExportIoh, TheQuickBaselineExportsInTheLoggersFormat) {
  const ResultFolder folder =
      LoadResultFolder(TRAJBENCH_TEST_SOURCE_DIR "/../experiments/baselines/paper-quick");
  const auto out = Scratch("baseline");
  const IohExportSummary summary = ExportIoh(folder, out);
  EXPECT_EQ(summary.runs + summary.trials_left_out, static_cast<int>(folder.trials.size()));
  int files = 0, runs = 0;
  for (const auto& algorithm : folder.algorithms) {
    for (std::size_t p = 0; p < folder.problems.size(); ++p) {
      std::string safe = folder.problems[p];
      for (char& c : safe) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
      }
      std::string safe_algorithm = algorithm;
      for (char& c : safe_algorithm) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
      }
      const auto path = out / safe_algorithm / fmt::format("IOHprofiler_f{}_{}.json", p + 1, safe);
      std::vector<const TrialRecord*> trials;
      for (const auto* t : folder.TrialsOf(folder.problems[p], algorithm)) {
        if (!t->result.trace.empty()) trials.push_back(t);
      }
      if (trials.empty()) continue;
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      const auto checked = CheckMetaFile(path);
      ExpectRunsAreTheTrials(checked, trials);
      ++files;
      runs += static_cast<int>(checked.size());
    }
  }
  EXPECT_GE(files, 9);
  EXPECT_EQ(runs, summary.runs);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace trajbench
