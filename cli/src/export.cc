#include "trajbench/problems/export.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/core/json.h"

namespace trajbench::cli {
namespace {

struct ExportArguments {
  ProblemArgument problem;
  std::string directory;
  std::vector<std::string> trajectories;  // each "v1,v2,..."
  bool force = false;                     // write over another task's export
};

// Refuses a directory whose task.json describes another task: the files would mix.
void RefuseOtherExport(const TrajectoryProblem& problem, const std::string& directory) {
  const auto path = std::filesystem::path(directory) / "task.json";
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return;
  nlohmann::json existing;
  try {
    std::ifstream in(path, std::ios::binary);
    existing = ParseJson(std::string(std::istreambuf_iterator<char>(in), {}), path.string());
  } catch (const InputError&) {
    existing = nullptr;  // not a task.json of ours: another export
  }
  const nlohmann::json task = TaskToJson(problem);
  bool same = existing.is_object();
  for (const char* key : {"problem", "start", "end", "bounds", "weights", "parameters"}) {
    same = same && existing.contains(key) && existing[key] == task[key];
  }
  if (!same) {
    throw InputError(fmt::format(
        "{} holds the export of another task; choose another folder, or pass --force to "
        "write over it (nothing was changed)",
        directory));
  }
}

void Export(const ExportArguments& args, const Registries& registries) {
  const auto problem = CreateProblem(registries, args.problem);
  const TrajectoryProblem& trajectory = RequireTrajectory(
      *problem, fmt::format("export: '{}' is not a trajectory problem; try delta2d, "
                            "delta3d or maze2d",
                            problem->name()));
  std::vector<std::vector<double>> vectors;
  for (const auto& text : args.trajectories) vectors.push_back(ParseNumbers(text, "--x"));
  if (!args.force) RefuseOtherExport(trajectory, args.directory);
  for (const auto& file : ExportTask(trajectory, args.directory, vectors))
    fmt::print("{}  {}\n", file.path, file.description);
}

}  // namespace

Command AddExportCommand(CLI::App& app, const Registries& registries) {
  const auto declare = [](CLI::App* command, ExportArguments& args) {
    command->add_option("-o,--output", args.directory, "directory to write into")->required();
    command->add_option("--x", args.trajectories, "a decision vector v1,v2,... (repeatable)")
        ->take_all()
        ->delimiter(' ');
    command->add_flag("--force", args.force, "write over another task's export in the folder");
  };
  return AddProblemCommand<ExportArguments>(
      app, registries, "export",
      "write a task's cell sets (JSON; STL boundaries for 3D sets) and trajectories", "problem",
      declare, Export);
}

}  // namespace trajbench::cli
