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

#include <unistd.h>

#include "commands.h"
#include "plugin_loader.h"
#include "trajbench/core/error.h"
#include "trajbench/core/version.h"

extern char** environ;

namespace trajbench {
namespace {

// The worker program of isolated trials: this program itself, by the kernel's name for it (the
// path it was started by may be relative to another directory or found on PATH), with the same
// plugins, and an environment without TRAJBENCH_PLUGINS (their paths are on its command line).
IsolationControl IsolationFor(const Registries& builtin, const Registries& loaded,
                              const std::vector<PluginRecord>& plugins) {
  IsolationControl isolation;
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    isolation.worker_command.push_back(self.string());
    for (const auto& plugin : plugins) {
      isolation.worker_command.push_back("--plugin");
      isolation.worker_command.push_back(plugin.path);
    }
    isolation.worker_command.push_back("trial-worker");
  }
  for (char** entry = environ; entry && *entry; ++entry) {
    if (!std::string_view(*entry).starts_with("TRAJBENCH_PLUGINS=")) {
      isolation.worker_environment.emplace_back(*entry);
    }
  }
  // What --isolate auto contains: everything the plugins added, and the external clients.
  for (const auto& entry : loaded.algorithms.entries()) {
    if (!builtin.algorithms.Find(entry.name)) isolation.contained_algorithms.insert(entry.name);
  }
  for (const auto& entry : loaded.problems.entries()) {
    if (!builtin.problems.Find(entry.name)) isolation.contained_problems.insert(entry.name);
  }
  isolation.contained_algorithms.insert("external");
  return isolation;
}

}  // namespace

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
      cli::AddRunCommand(app, registries, plugins, IsolationFor(given, registries, plugins)),
      cli::AddTrialWorkerCommand(app, registries),
  };
  std::vector<std::string> names, shown_names;  // shown: all but the hidden trial-worker
  for (const auto& command : commands) {
    names.push_back(command.app->get_name());
    if (!command.app->get_group().empty()) shown_names.push_back(command.app->get_name());
  }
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
                 fmt::join(shown_names, ", "));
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
