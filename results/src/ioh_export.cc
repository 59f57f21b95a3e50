#include "trajbench/results/ioh_export.h"

#include <fmt/format.h>

#include "format.h"
#include "text_files.h"
#include "trajbench/core/error.h"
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

}  // namespace

int ExportIoh(const ResultFolder& folder, const std::filesystem::path& out) {
  int runs = 0;
  for (const auto& algorithm : folder.algorithms) {
    const auto algorithm_dir = out / SafeName(algorithm);
    for (std::size_t p = 0; p < folder.problems.size(); ++p) {
      const std::string& problem = folder.problems[p];
      const std::vector<const TrialRecord*> trials = folder.TrialsOf(problem, algorithm);
      if (trials.empty()) continue;
      const int function_id = static_cast<int>(p) + 1;
      const std::size_t dimension = trials.front()->result.best_point.size();
      const std::string data_dir = fmt::format("data_f{}_{}", function_id, SafeName(problem));
      const std::string data_file =
          fmt::format("IOHprofiler_f{}_DIM{}.dat", function_id, dimension);
      std::error_code error;
      std::filesystem::create_directories(algorithm_dir / data_dir, error);
      if (error) {
        throw IoError(fmt::format("cannot create {}: {}", (algorithm_dir / data_dir).string(),
                                  error.message()));
      }

      // Where the problem has a reference bracket, the experiment's attributes carry
      // it and each run its gap (best - UB) / |UB|, a run attribute.
      const ProblemReference reference = ReferenceOf(folder, problem);
      nlohmann::json attributes =
          nlohmann::json::array({{{"trajbench_spec_hash", folder.info.spec_hash}}});
      nlohmann::json run_attributes = nlohmann::json::array({"seed", "trial"});
      if (reference.bracket) {
        attributes.push_back({{"reference_lb", reference.bracket->lb}});
        attributes.push_back({{"reference_ub", reference.bracket->ub}});
        attributes.push_back({{"reference_certified", reference.bracket->certified}});
        run_attributes.push_back("gap");
      }

      // One header line per run, then a row per improvement. The last row repeats the best at
      // the run's final evaluation count, so the run's length is visible.
      std::string dat;
      nlohmann::json run_list = nlohmann::json::array();
      for (const TrialRecord* record : trials) {
        const RunResult& r = record->result;
        dat +=
            "\"function evaluation\" \"current f(x)\" \"best-so-far f(x)\" \"current af(x)+b\" "
            "\"best af(x)+b\"\n";
        for (const auto& point : r.trace) {
          dat +=
              fmt::format("{} {:.10g} {:.10g} {:.10g} {:.10g}\n", point.evaluations,
                          point.best_value, point.best_value, point.best_value, point.best_value);
        }
        if (!r.trace.empty() && r.trace.back().evaluations < r.evaluations) {
          dat += fmt::format("{} {:.10g} {:.10g} {:.10g} {:.10g}\n", r.evaluations, r.best_value,
                             r.best_value, r.best_value, r.best_value);
        }
        const std::int64_t best_at = r.trace.empty() ? r.evaluations : r.trace.back().evaluations;
        run_list.push_back(
            {{"instance", 1},
             {"evals", r.evaluations},
             {"best", {{"evals", best_at}, {"y", r.best_value}, {"x", r.best_point}}},
             {"seed", record->seed},
             {"trial", record->trial}});
        if (reference.bracket) {
          run_list.back()["gap"] = detail::JsonNumber(reference.GapOf(r.best_value));
        }
        ++runs;
      }
      detail::WriteTextFile(algorithm_dir / data_dir / data_file, dat);
      const nlohmann::json meta = {
          {"version", "0.3.3"},
          {"suite", "trajbench"},
          {"function_id", function_id},
          {"function_name", problem},
          {"maximization", false},
          {"algorithm", {{"name", algorithm}, {"info", trials.front()->options.dump()}}},
          {"experiment_attributes", attributes},
          {"run_attributes", run_attributes},
          {"scenarios", nlohmann::json::array({{{"dimension", dimension},
                                                {"path", data_dir + "/" + data_file},
                                                {"runs", run_list}}})},
      };
      detail::WriteTextFile(
          algorithm_dir / fmt::format("IOHprofiler_f{}_{}.json", function_id, SafeName(problem)),
          meta.dump(2) + "\n");
    }
  }
  return runs;
}

}  // namespace trajbench
