#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "trajbench/harness/registries.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

// One trajectory task of a result folder, exported for figures and for Blender or ParaView.
struct TaskExport {
  std::string problem;              // its label
  std::filesystem::path directory;  // where its files are
  int trajectories = 0;             // algorithms with a best trial exported
};

// Writes `dir`/LABEL/ (the label with anything but letters, digits, '.', '_', '-' as '_') for every
// trajectory problem of the folder (other problems are skipped), rebuilt through `registries` from
// the manifest's resolved spec: ExportTask's files (task.json, the cell sets as JSON, STL for 3D
// sets when `stl`, the obstacle's image for the delta tasks) with one trajectory per algorithm, its
// trial with the lowest best value (the first such trial), and best.json, which says whose
// trajectory each trajectory_K.json is:
// [{"algorithm", "trial", "seed", "best_value", "feasible", "file"}], in the spec's order.
// `dir`/tasks.json lists them: [{"problem": label, "directory": name}].
// Throws InputError when the manifest's spec no longer builds.
std::vector<TaskExport> ExportFolderTasks(const ResultFolder& folder, const Registries& registries,
                                          const std::filesystem::path& dir, int threads = 2,
                                          bool stl = false);

}  // namespace trajbench
