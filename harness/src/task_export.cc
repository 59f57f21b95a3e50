#include "trajbench/harness/task_export.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include "trajbench/core/error.h"
#include "trajbench/harness/spec.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/export.h"

namespace trajbench {
namespace {

// A label as a folder name: letters, digits, '.', '_' and '-' kept, anything else '_' (labels
// are free text; "..", "/" must not leave `dir`).
std::string FolderName(const std::string& label) {
  std::string name = label;
  for (char& c : name) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    if (!keep) c = '_';
  }
  if (name.empty() || name.find_first_not_of('.') == std::string::npos) name = "_" + name;
  return name;
}

void WriteJson(const std::filesystem::path& path, const nlohmann::json& json) {
  std::ofstream out(path);
  out << json.dump(1) << '\n';
  out.flush();
  if (!out) throw IoError(fmt::format("cannot write {}", path.string()));
}

}  // namespace

std::vector<TaskExport> ExportFolderTasks(const ResultFolder& folder, const Registries& registries,
                                          const std::filesystem::path& dir, int threads, bool stl) {
  const ExperimentSpec spec = SpecFromJson(folder.info.spec, "manifest.json: spec");
  std::vector<TaskExport> exports;
  for (const ProblemSpec& p : spec.problems) {
    const auto problem = registries.problems.Create(p.name, p.options);
    const auto* task = dynamic_cast<const TrajectoryProblem*>(problem.get());
    if (!task) continue;
    // Each algorithm's best trial on this problem; a failed trial has no usable point.
    std::map<std::string, const TrialRecord*> best;
    for (const TrialRecord& record : folder.trials) {
      const RunResult& r = record.result;
      if (record.problem != p.label || !std::isfinite(r.best_value) ||
          static_cast<int>(r.best_point.size()) != task->dimension())
        continue;
      const TrialRecord*& current = best[record.algorithm];
      if (!current || r.best_value < current->result.best_value ||
          (r.best_value == current->result.best_value && record.trial < current->trial))
        current = &record;
    }
    std::vector<std::vector<double>> points;
    nlohmann::json index = nlohmann::json::array();
    for (const std::string& algorithm : folder.algorithms) {
      const auto found = best.find(algorithm);
      if (found == best.end()) continue;
      const TrialRecord& record = *found->second;
      index.push_back({{"algorithm", algorithm},
                       {"trial", record.trial},
                       {"seed", record.seed},
                       {"best_value", record.result.best_value},
                       {"feasible", record.feasible},
                       {"file", fmt::format("trajectory_{}.json", points.size())}});
      points.push_back(record.result.best_point);
    }
    // The UB trajectory of the reference this folder was judged against (the
    // committed one for this exact instance, when the manifest names the same UB), for the
    // figures' dashed black line.
    nlohmann::json reference_index;
    const auto info = folder.info.problem_info.find(p.label);
    const auto committed = FindCommittedReference(p.name, p.options);
    if (committed && info != folder.info.problem_info.end() && info->second.reference &&
        info->second.reference->ub == committed->ub &&
        static_cast<int>(committed->x.size()) == task->dimension()) {
      reference_index = {{"file", fmt::format("trajectory_{}.json", points.size())},
                         {"lb", committed->lb},
                         {"ub", committed->ub},
                         {"certified", committed->certified},
                         {"source", committed->source}};
      points.push_back(committed->x);
    }
    const std::filesystem::path directory = dir / FolderName(p.label);
    ExportTask(*task, directory.string(), points, threads, stl);
    WriteJson(directory / "best.json", index);
    if (!reference_index.is_null()) WriteJson(directory / "reference.json", reference_index);
    exports.push_back({p.label, directory, static_cast<int>(index.size())});
  }
  nlohmann::json tasks = nlohmann::json::array();
  for (const TaskExport& e : exports)
    tasks.push_back({{"problem", e.problem}, {"directory", e.directory.filename().string()}});
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw IoError(fmt::format("cannot create {}: {}", dir.string(), error.message()));
  WriteJson(dir / "tasks.json", tasks);
  return exports;
}

}  // namespace trajbench
