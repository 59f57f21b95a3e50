#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "trajbench/harness/registries.h"

namespace trajbench::cli {

// Each command adds its subcommand and options to the app and returns the action to run
// when that subcommand is chosen; the action returns the process exit code.
using Action = std::function<int()>;

struct Command {
  CLI::App* app;
  Action action;
};

Command AddListCommand(CLI::App& app, const Registries& registries);
Command AddRunCommand(CLI::App& app, const Registries& registries);
Command AddReproduceCommand(CLI::App& app, const Registries& registries);
Command AddCompareCommand(CLI::App& app);
Command AddExportIohCommand(CLI::App& app);
Command AddReportCommand(CLI::App& app);

}  // namespace trajbench::cli
