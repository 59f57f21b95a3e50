#include <fmt/format.h>

#include <filesystem>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/results/ioh_export.h"

namespace trajbench::cli {

Command AddExportIohCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "export-ioh",
      "write a result folder as IOHexperimenter's analyzer logger does, for IOHanalyzer");
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  command->add_option("dir", *dir, "result folder")->required();
  command->add_option("out", *out, "folder to write (created if missing; must be empty)")
      ->required();
  auto force = std::make_shared<bool>(false);
  command->add_flag("--force", *force,
                    "write into a folder that is not empty (files are replaced)");
  return {command, [=] {
            const ResultFolder folder = LoadResultFolder(*dir);
            std::error_code error;
            if (!*force && std::filesystem::exists(*out, error) &&
                (!std::filesystem::is_directory(*out, error) ||
                 !std::filesystem::is_empty(*out, error))) {
              throw InputError(fmt::format(
                  "{} is not an empty folder: an export into it would mix with what is there; "
                  "choose another, or pass --force (nothing was changed)",
                  *out));
            }
            const IohExportSummary summary = ExportIoh(folder, *out);
            fmt::print("wrote {} runs to {} (load the folder, or a zip of it, in IOHanalyzer)\n",
                       summary.runs, *out);
            if (summary.trials_left_out > 0) {
              fmt::print(
                  "left out {} trials without a trace point (IOHanalyzer reads no run without "
                  "rows): its success rates and ECDFs count fewer trials than trajbench's\n",
                  summary.trials_left_out);
            }
            return 0;
          }};
}

}  // namespace trajbench::cli
