// The stock command line (trajbench/cli/cli.h): parses arguments, loads plugins, and hands each
// command to library code.

#include "trajbench/cli/cli.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <string_view>

#include "commands.h"
#include "plugin_loader.h"
#include "trajbench/core/error.h"
#include "trajbench/core/version.h"

namespace trajbench {

int RunCli(int argc, char** argv, const Registries& given) {
  // Plugins are loaded, and their errors reported, before any command is parsed or run.
  std::vector<char*> arguments(argv, argv + argc);
  Registries registries = given;
  std::vector<PluginRecord> plugins;
  try {
    plugins = cli::LoadPlugins(
        cli::TakePluginArguments(arguments, std::getenv("TRAJBENCH_PLUGINS")), registries);
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    fmt::print(stderr, "nothing was run\n");
    return kExitInputError;
  } catch (const IoError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitIoError;
  }
  argc = static_cast<int>(arguments.size());
  argv = arguments.data();

  CLI::App app{"trajbench: benchmark optimisation algorithms on robot trajectory planning"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  // Taken out of argv above; declared here so that --help shows it.
  std::vector<std::string> shown_plugins;
  app.add_option("--plugin", shown_plugins,
                 "load a plugin (a shared library built with trajbench_add_plugin) before the "
                 "command; repeatable; TRAJBENCH_PLUGINS adds a :-separated list");
  std::vector<cli::Command> commands = {
      cli::AddArchiveCommand(app, registries),
      cli::AddCompareCommand(app),
      cli::AddEvalCommand(app, registries),
      cli::AddExportCommand(app, registries),
      cli::AddExportIohCommand(app),
      cli::AddListCommand(app, registries),
      cli::AddMergeCommand(app),
      cli::AddReferenceCommand(app, registries),
      cli::AddReportCommand(app, registries),
      cli::AddReproduceCommand(app, registries),
      cli::AddRobotCommand(app),
      cli::AddRunCommand(app, registries, plugins),
  };
  std::vector<std::string> names;
  for (const auto& command : commands) names.push_back(command.app->get_name());
  // Up to the command only the main flags may stand, and the first word must be a command:
  // both are refused here, before CLI11, which would print the main help for
  // `nosuchcommand --help` and exit 0, and report a missing command for `--bogus`.
  for (int i = 1; i < argc && std::find(names.begin(), names.end(), argv[i]) == names.end(); ++i) {
    const std::string_view argument = argv[i];
    if (argument.starts_with('-') && argument != "-h" && argument != "--help" &&
        argument != "--version") {
      fmt::print(stderr, "error: unknown option '{}' before the command; the main options are "
                         "--help, --version and --plugin PATH\n", argument);
    } else if (!argument.starts_with('-')) {
      fmt::print(stderr, "error: unknown command '{}'; valid commands: {}\n", argument,
                 fmt::join(names, ", "));
    } else {
      continue;
    }
    fmt::print(stderr, "run 'trajbench --help' or 'trajbench <command> --help' for usage\n");
    return kExitInputError;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    fmt::print(stderr, "run 'trajbench --help' or 'trajbench <command> --help' for usage\n");
    return kExitInputError;
  }

  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.action();
    }
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitInputError;
  } catch (const IoError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitIoError;
  } catch (const std::filesystem::filesystem_error& e) {  // a path the library did not wrap
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitIoError;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "internal error: out of memory\n");
    return kExitInternalError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return kExitInternalError;
  }
  return kExitInputError;
}

}  // namespace trajbench
