#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <ctime>

#include "commands.h"
#include "figures.h"
#include "flags.h"
#include "interrupt.h"
#include "report_page.h"
#include "trajbench/harness/paper.h"
#include "trajbench/harness/runner.h"
#include "trajbench/results/report.h"

namespace trajbench::cli {

Command AddReproduceCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand(
      "reproduce", "the paper's three experiments (Tables 1 and 2, the maze) with the report");
  struct Flags {
    std::string output;
    bool quick = false, resume = false, quiet = false, figures = false, stl = false, peers = false;
    int threads = 2;
    std::vector<std::string> algorithms;
  };
  auto flags = std::make_shared<Flags>();
  command->add_option("-o,--output", flags->output, "result folder")->required();
  command->add_flag("--quick", flags->quick, "reduced scale (CI, quick start): under a minute");
  command->add_flag("--peers", flags->peers,
                    "also pagmo2's CMA-ES, DE and SaDE at the same budget (labels CMA-ES DE SaDE)");
  command->add_flag("--resume", flags->resume, "finish the trials missing from the folder");
  command->add_flag("--quiet,-q", flags->quiet, "no progress display");
  command->add_flag("--figures", flags->figures,
                    "also the figures, the tasks' exports and figures.html (as report --figures)");
  command->add_flag("--stl", flags->stl,
                    "with --figures: the 3D cell sets' boundaries as STL too (tens of MB)");
  AddIntegerFlag<int>(command, "--threads", flags->threads,
                      fmt::format("cores to use, at most {}", kMaxThreads), 1, kMaxThreads);
  command->add_option("--algorithms,-a", flags->algorithms,
                      "run only the trials of these labels (GA GWO PSO CRS2 ISRES ESCH, with "
                      "--peers CMA-ES DE SaDE); --resume later runs the rest");
  return {command, [flags, &registries] {
            // As run's -o: the folder's path goes into JSON, which holds UTF-8 only.
            if (!IsValidUtf8(flags->output)) {
              throw InputError(
                  "-o: the result folder's path is not valid UTF-8; choose a path of UTF-8 "
                  "characters");
            }
            ExperimentSpec spec = PaperSpec(flags->quick, flags->peers);
            spec.threads = flags->threads;
            const auto start = std::chrono::steady_clock::now();
            const std::clock_t cpu_start = std::clock();  // the process' CPU time, all threads
            const RunOutcome outcome =
                RunExperimentToFolder(spec, registries, flags->output,
                                      {.resume = flags->resume,
                                       .quiet = flags->quiet,
                                       .stop = InstallInterruptHandler(),
                                       .only_algorithms = flags->algorithms});
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
            if (outcome.stopped) {
              fmt::print(stderr, "{}: {} of {} trials are in {}; rerun with --resume\n",
                         InterruptedReason(), outcome.already_done + outcome.finished,
                         outcome.total, flags->output);
              return InterruptedExitCode();
            }
            const ResultFolder folder = LoadResultFolder(flags->output);
            const Report report = BuildReport(folder);
            WriteReportFiles(report, flags->output);
            WriteReportPage(report, nullptr, WorkspaceViews(folder, registries), {}, flags->output);
            fmt::print("{}\n{}\n", FormatPaperComparison(folder), FormatTerminalTable(report));
            // Trial time summed per algorithm, in the spec's order.
            std::vector<std::string> times;
            for (const auto& algorithm : spec.algorithms) {
              double seconds = 0;
              for (const auto& record : folder.trials) {
                if (record.algorithm == algorithm.label) seconds += record.result.wall_seconds;
              }
              times.push_back(fmt::format("{} {:.1f} s", algorithm.label, seconds));
            }
            // CPU / (threads x wall): how busy the cores were; a long trial running alone at
            // the end, or other work on the machine, lowers it.
            const double busy = elapsed > 0 ? cpu / (spec.threads * elapsed) : 0.0;
            fmt::print(
                "{} trials ({} run now) in {:.1f} s on {} threads, {:.1f} s CPU ({:.0f}% "
                "of threads x wall); trial time: {}\nreport: {}/report.md\n",
                outcome.total, outcome.finished, elapsed, spec.threads, cpu, 100.0 * busy,
                fmt::join(times, ", "), flags->output);
            const int figures =
                flags->figures ? MakeFigures(folder, flags->output, registries, flags->stl) : 0;
            return outcome.failed ? 1 : figures;
          }};
}

}  // namespace trajbench::cli
