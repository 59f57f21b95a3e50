#include "trajbench/results/ioh_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "format.h"
#include "text_files.h"
#include "trajbench/core/error.h"
#include "trajbench/results/anytime.h"
#include "trajbench/results/success.h"

namespace trajbench {
namespace {

// IOHanalyzer reads names from file paths: keep them to safe characters.
std::string SafeName(const std::string& name) {
  std::string safe = name;
  for (char& c : safe) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  }
  return safe;
}

// A .dat value: the shortest text that reads back to the same double. The logger writes
// "{:.10f}", which would turn a value below 5e-11 into 0 and so move which targets a run
// reaches; IOHanalyzer reads either form as a number. An infinite value is "None", as the
// logger writes a missing one.
std::string DatNumber(double value) {
  return std::isfinite(value) ? fmt::format("{}", value) : std::string("None");
}

// An experiment attribute: the logger keeps them as strings (std::map<string, string>).
std::string AttributeText(double value) { return fmt::format("{}", value); }

}  // namespace

IohExportSummary ExportIoh(const ResultFolder& folder, const std::filesystem::path& out) {
  IohExportSummary summary;
  for (const auto& algorithm : folder.algorithms) {
    const auto algorithm_dir = out / SafeName(algorithm);
    for (std::size_t p = 0; p < folder.problems.size(); ++p) {
      const std::string& problem = folder.problems[p];
      std::vector<const TrialRecord*> trials;
      for (const TrialRecord* record : folder.TrialsOf(problem, algorithm)) {
        // The logger writes a run only once it has logged an evaluation; IOHanalyzer's reader
        // misreads a header with no rows under it.
        if (record->result.trace.empty()) {
          ++summary.trials_left_out;
        } else {
          trials.push_back(record);
        }
      }
      if (trials.empty()) continue;
      const int function_id = static_cast<int>(p) + 1;
      const int dimension = DimensionOf(folder, problem, trials);
      const std::string data_dir = fmt::format("data_f{}_{}", function_id, SafeName(problem));
      const std::string data_file =
          fmt::format("IOHprofiler_f{}_DIM{}.dat", function_id, dimension);
      std::error_code error;
      std::filesystem::create_directories(algorithm_dir / data_dir, error);
      if (error) {
        throw IoError(fmt::format("cannot create {}: {}", (algorithm_dir / data_dir).string(),
                                  error.message()));
      }

      // Experiment attributes, as the logger writes them: a list of one-key objects whose
      // values are strings. The reference is the one the report's targets are relative to.
      const ProblemReference reference = ReferenceOf(folder, problem);
      nlohmann::ordered_json attributes = nlohmann::ordered_json::array();
      const auto add_attribute = [&](const std::string& name, const std::string& value) {
        attributes.push_back({{name, value}});
      };
      add_attribute("trajbench_spec_hash", folder.info.spec_hash);
      add_attribute("reference_value", AttributeText(reference.value));
      add_attribute("reference_source", std::string(ToString(reference.source)));
      if (reference.bracket) {
        add_attribute("reference_lb", AttributeText(reference.bracket->lb));
        add_attribute("reference_ub", AttributeText(reference.bracket->ub));
        add_attribute("reference_certified", reference.bracket->certified ? "true" : "false");
      }
      // Run attributes in the logger's order (the keys of a std::map: sorted by name).
      std::vector<std::string> run_attributes = {"seed", "termination", "trial"};
      if (reference.bracket) run_attributes.push_back("gap");
      std::sort(run_attributes.begin(), run_attributes.end());

      // Per run a header line, then a row per improvement; the last row is at the run's last
      // evaluation, as the logger writes it, so IOHanalyzer sees the run's full length.
      std::string dat;
      nlohmann::ordered_json runs = nlohmann::ordered_json::array();
      for (const TrialRecord* record : trials) {
        const RunResult& r = record->result;
        dat += fmt::format("{} {}\n", kIohColumns[0], kIohColumns[1]);
        for (const auto& point : r.trace) {
          dat += fmt::format("{} {}\n", point.evaluations, DatNumber(point.best_value));
        }
        if (r.trace.back().evaluations < r.evaluations) {
          dat += fmt::format("{} {}\n", r.evaluations, DatNumber(r.trace.back().best_value));
        }
        nlohmann::ordered_json run = {
            {"instance", 1},
            {"evals", r.evaluations},
            {"best",
             {{"evals", r.trace.back().evaluations},
              {"y", detail::JsonNumber(r.trace.back().best_value)},
              {"x", r.best_point}}},
        };
        for (const std::string& name : run_attributes) {
          if (name == "gap") {
            run[name] = detail::JsonNumber(reference.GapOf(r.best_value));
          } else if (name == "seed") {
            run[name] = std::to_string(record->seed);  // JSON readers make numbers doubles
          } else if (name == "termination") {
            run[name] = std::string(ToString(r.termination));
          } else {
            run[name] = record->trial;
          }
        }
        runs.push_back(std::move(run));
        ++summary.runs;
      }
      detail::WriteTextFile(algorithm_dir / data_dir / data_file, dat);

      nlohmann::ordered_json meta;
      meta["version"] = kIohFormatVersion;
      meta["suite"] = "trajbench";
      meta["function_id"] = function_id;
      meta["function_name"] = problem;
      meta["maximization"] = false;
      meta["algorithm"] = {{"name", algorithm}, {"info", trials.front()->options.dump()}};
      meta["experiment_attributes"] = std::move(attributes);
      meta["run_attributes"] = run_attributes;
      meta["attributes"] = {kIohColumns[0], kIohColumns[1]};
      meta["scenarios"] = nlohmann::ordered_json::array({{{"dimension", dimension},
                                                          {"path", data_dir + "/" + data_file},
                                                          {"runs", std::move(runs)}}});
      detail::WriteTextFile(
          algorithm_dir / fmt::format("IOHprofiler_f{}_{}.json", function_id, SafeName(problem)),
          meta.dump(2) + "\n");
    }
  }
  return summary;
}

}  // namespace trajbench
