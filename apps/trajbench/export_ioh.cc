#include <fmt/format.h>

#include "commands.h"
#include "trajbench/results/ioh_export.h"

namespace trajbench::cli {

Command AddExportIohCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "export-ioh", "write a result folder in IOHprofiler's format, for IOHanalyzer");
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  command->add_option("dir", *dir, "result folder")->required();
  command->add_option("out", *out, "folder to write (created if missing)")->required();
  return {command, [=] {
            const int runs = ExportIoh(LoadResultFolder(*dir), *out);
            fmt::print("wrote {} runs to {} (load the folder, or a zip of it, in IOHanalyzer)\n",
                       runs, *out);
            return 0;
          }};
}

}  // namespace trajbench::cli
