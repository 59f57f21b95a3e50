#include "figures.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/harness/task_export.h"

extern char** environ;

namespace trajbench::cli {
namespace {

// Runs argv[0] (searched on PATH when it has no '/') with `argv` and waits; returns its exit
// code, or -1 when it could not start or died from a signal. With `silent`, its output goes to
// /dev/null.
int RunProgram(const std::vector<std::string>& argv, bool silent) {
  std::vector<char*> pointers;
  for (const auto& arg : argv) pointers.push_back(const_cast<char*>(arg.c_str()));
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (silent) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, pointers[0], &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool HasModules(const std::string& python) {
  return RunProgram({python, "-c", "import matplotlib, numpy"}, /*silent=*/true) == 0;
}

}  // namespace

std::optional<std::string> FindPlottingPython(std::string* tried) {
  std::vector<std::string> candidates;
  const char* chosen = std::getenv("TRAJBENCH_PYTHON");
  if (chosen && *chosen) {
    candidates = {chosen};
  } else {
    candidates = {"/usr/bin/python3", "python3"};
  }
  std::string list;
  for (const auto& candidate : candidates) {
    if (HasModules(candidate)) return candidate;
    list += (list.empty() ? "" : ", ") + candidate;
  }
  if (tried) *tried = chosen && *chosen ? "TRAJBENCH_PYTHON=" + list : list;
  return std::nullopt;
}

int MakeFigures(const ResultFolder& folder, const std::filesystem::path& out,
                const Registries& registries, bool stl) {
  namespace fs = std::filesystem;
  const auto exports = ExportFolderTasks(folder, registries, out / "export", 2, stl);
  for (const auto& e : exports) {
    fmt::print("exported {}: cell sets, {} best trajectories into {}\n", e.problem, e.trajectories,
               e.directory.string());
  }
  const fs::path script = out / "figures" / "make_figures.py";
  fs::create_directories(script.parent_path());
  {
    std::ofstream file(script);
    file << kFiguresScript;
    if (!file) throw IoError(fmt::format("cannot write {}", script.string()));
  }
  std::string tried;
  const auto python = FindPlottingPython(&tried);
  if (!python) {
    fmt::print(stderr,
               "figures: not made: no Python interpreter with matplotlib and numpy (tried {}).\n"
               "  The tables are written. To get the figures and figures.html, install Debian's "
               "python3-matplotlib\n"
               "  (sudo apt-get install python3-matplotlib, or bash scripts/setup.sh) or set "
               "TRAJBENCH_PYTHON to an\n"
               "  interpreter that has matplotlib, then rerun with --figures, or run\n"
               "  PYTHON {} {} --out {}\n",
               tried, script.string(), folder.path.string(), out.string());
    return 0;
  }
  const int code =
      RunProgram({*python, script.string(), folder.path.string(), "--out", out.string()}, false);
  if (code != 0) {
    fmt::print(stderr, "figures: {} {} failed (exit {}); the tables are written\n", *python,
               script.string(), code);
    return 1;
  }
  return 0;
}

}  // namespace trajbench::cli
