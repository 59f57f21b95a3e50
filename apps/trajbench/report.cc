#include "trajbench/results/report.h"

#include <fmt/format.h>

#include "commands.h"
#include "flags.h"
#include "figures.h"

namespace trajbench::cli {

Command AddReportCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand(
      "report", "statistics of a result folder: tables, tests, convergence (Markdown, CSV, JSON)");
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto figures = std::make_shared<bool>(false);
  auto options = std::make_shared<ReportOptions>();
  command->add_option("dir", *dir, "result folder")->required();
  command->add_option("--out", *out, "where to write the report files (default: the folder)");
  AddRealFlag(command, "--tolerance", options->success_relative,
              "success: relative distance to the reference value", 0.0, false);
  command->add_option("--alpha", options->alpha, "significance level (0.05 or 0.10)")
      ->capture_default_str()
      ->check(CLI::IsMember({0.05, 0.10}));
  command->add_flag("--figures", *figures,
                    "also the figures (matplotlib), the tasks' exports and report.html");
  return {command, [=, &registries] {
            const ResultFolder folder = LoadResultFolder(*dir);
            const Report report = BuildReport(folder, *options);
            fmt::print("{}", FormatMarkdown(report));
            const std::string target = out->empty() ? *dir : *out;
            const auto written = WriteReportFiles(report, folder, target);
            fmt::print("\nwrote");
            for (const auto& path : written) fmt::print(" {}", path.string());
            fmt::print("\n");
            return *figures ? MakeFigures(folder, target, registries) : 0;
          }};
}

}  // namespace trajbench::cli
