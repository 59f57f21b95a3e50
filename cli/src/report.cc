#include "trajbench/results/report.h"

#include <fmt/format.h>

#include <future>

#include "commands.h"
#include "figures.h"
#include "flags.h"
#include "report_page.h"
#include "trajbench/harness/archive.h"
#include "trajbench/harness/suite.h"
#include "trajbench/results/suite_report.h"

namespace trajbench::cli {

Command AddReportCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand(
      "report",
      "statistics of a result folder: tables, tests, convergence (Markdown, CSV, JSON, an HTML "
      "page)");
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto figures = std::make_shared<bool>(false);
  auto stl = std::make_shared<bool>(false);
  auto options = std::make_shared<ReportOptions>();
  command->add_option("dir", *dir, "result folder")->required();
  command->add_option("--out", *out,
                      "where to write the report files (default: the folder; with --archive, "
                      "its subfolder vs-ARCHIVE)");
  auto archive = std::make_shared<std::string>();
  command->add_option("--archive", *archive,
                      "report the folder's algorithms among an archive's (SUITE@SCALE, e.g. "
                      "trajbench-v1@full, or an archive folder): the folder must be a run of "
                      "the same suite and scale (trajbench run --suite ... -a ...)");
  AddRealFlag(command, "--tolerance", options->success.relative,
              "success: relative distance to the reference value", 0.0, false);
  command->add_option("--alpha", options->alpha, "significance level (0.05 or 0.10)")
      ->capture_default_str()
      ->check(CLI::IsMember({0.05, 0.10}));
  auto targets = std::make_shared<std::string>();
  auto bootstrap = std::make_shared<int>(AnytimeOptions{}.bootstrap_samples);
  auto no_anytime = std::make_shared<bool>(false);
  command->add_option("--targets", *targets,
                      "anytime targets: rel:LIST or rel:FROM..TO:COUNT (deltas, target f_ref + "
                      "delta |f_ref|), abs:LIST (values), bbob (COCO's, rel:100..1e-8:51); "
                      "default rel:10..1e-4:51");
  command->add_option("--bootstrap", *bootstrap, "anytime: resamples for ERT's interval")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  command->add_flag("--no-anytime", *no_anytime,
                    "skip the anytime analysis (ERT, ECDF), e.g. for a folder without traces");
  command->add_flag("--figures", *figures,
                    "also the figures (matplotlib), the tasks' exports and figures.html");
  command->add_flag("--stl", *stl,
                    "with --figures: the 3D cell sets' boundaries as STL too (tens of MB)");
  return {command, [=, &registries] {
            if (*no_anytime) {
              options->anytime.reset();
            } else {
              if (!targets->empty()) options->anytime->targets = ParseTargets(*targets);
              options->anytime->bootstrap_samples = *bootstrap;
            }
            ResultFolder folder = LoadResultFolder(*dir);
            std::vector<std::string> yours;
            std::string target = out->empty() ? *dir : *out;
            if (!archive->empty()) {
              // The user's trials beside the archived ones; the folder itself is only read.
              const Archive loaded = LoadArchive(*archive);
              yours = folder.algorithms;
              folder = CombineWithArchive(folder, loaded);
              if (out->empty()) {
                target = (std::filesystem::path(*dir) /
                          fmt::format("vs-{}@{}", loaded.pins.suite, loaded.pins.scale))
                             .string();
              }
            }
            // The page's workspace views rebuild the trajectory tasks, the report reads the
            // trials: independent work on the same unchanged folder, so side by side.
            auto workspaces = std::async(std::launch::async,
                                         [&] { return WorkspaceViews(folder, registries); });
            const Report report = BuildReport(folder, *options);
            // Loudly: a trial below a reference's LB means the task or the bound is wrong.
            for (const auto& problem : report.problems) {
              if (!problem.reference_refused.empty()) {
                fmt::print(stderr, "warning: {}: the reference is refused: {}\n", problem.label,
                           problem.reference_refused);
              }
            }
            fmt::print("{}", FormatMarkdown(report));
            auto written = WriteReportFiles(report, target);
            // A suite's run (trajbench run --suite) also gets the view across its instances.
            if (!SuiteOfSpecName(folder.info.spec_name).empty()) {
              SuiteReport suite = BuildSuiteReport(report, folder);
              suite.marked = yours;
              fmt::print("\n{}", FormatSuiteMarkdown(suite));
              for (auto& path : WriteSuiteReportFiles(suite, target)) written.push_back(path);
              written.push_back(WriteReportPage(report, &suite, workspaces.get(), yours, target));
            } else {
              written.push_back(WriteReportPage(report, nullptr, workspaces.get(), yours, target));
            }
            fmt::print("\nwrote");
            for (const auto& path : written) fmt::print(" {}", path.string());
            fmt::print("\n");
            if (!*figures) return 0;
            if (!archive->empty()) {
              // The figures script reads a folder from disk: the combined one, written beside
              // the report (rerun make_figures.py on it to restyle).
              const auto combined = std::filesystem::path(target) / "combined";
              WriteCombinedFolder(folder, combined);
              folder.path = combined;
              fmt::print("wrote {} (your trials and the archive's, for the figures)\n",
                         combined.string());
            }
            return MakeFigures(folder, target, registries, *stl);
          }};
}

}  // namespace trajbench::cli
