// trajbench: benchmarking optimisation algorithms on delta-robot trajectory planning.
// This file only parses the command line; every command calls library code.

#include <cstdio>
#include <exception>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/core/version.h"

namespace {

constexpr int kUsageError = 2;  // bad input: unknown name, malformed spec, option out of range

}  // namespace

int main(int argc, char** argv) {
  using namespace trajbench;
  CLI::App app{"trajbench: benchmark optimisation algorithms on robot trajectory planning"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  const Registries& registries = Registries::Builtin();
  std::vector<cli::Command> commands = {
      cli::AddCompareCommand(app),
      cli::AddEvalCommand(app, registries),
      cli::AddExportCommand(app, registries),
      cli::AddExportIohCommand(app),
      cli::AddListCommand(app, registries),
      cli::AddReferenceCommand(app, registries),
      cli::AddReportCommand(app, registries),
      cli::AddReproduceCommand(app, registries),
      cli::AddRobotCommand(app),
      cli::AddRunCommand(app, registries),
  };
  std::vector<std::string> names;
  for (const auto& command : commands) names.push_back(command.app->get_name());

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const bool known = argc > 1 && std::find(names.begin(), names.end(), argv[1]) != names.end();
    if (argc > 1 && argv[1][0] != '-' && !known) {
      fmt::print(stderr, "error: unknown command '{}'; valid commands: {}\n", argv[1],
                 fmt::join(names, ", "));
    } else {
      fmt::print(stderr, "error: {}\n", e.what());
    }
    fmt::print(stderr, "run 'trajbench --help' or 'trajbench <command> --help' for usage\n");
    return kUsageError;
  }

  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.action();
    }
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return 1;
  }
  return kUsageError;
}
