#include "plugin_loader.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <string_view>

#include "sha256.h"
#include "trajbench/cli/plugin.h"
#include "trajbench/core/error.h"

namespace trajbench::cli {
namespace {

// Every name of `added` that `existing` already holds, as "algorithm 'pso'".
template <typename Product>
std::vector<std::string> Clashes(const Registry<Product>& existing,
                                 const Registry<Product>& added) {
  std::vector<std::string> clashes;
  for (const auto& entry : added.entries()) {
    if (existing.Find(entry.name))
      clashes.push_back(fmt::format("{} '{}'", added.kind(), entry.name));
  }
  return clashes;
}

PluginRecord LoadOne(const std::string& given, Registries& registries) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(given, error)) {
    throw InputError(fmt::format("plugin {}: no such file", given));
  }
  const std::string path = std::filesystem::absolute(given).lexically_normal().string();
  // RTLD_NOW: an undefined symbol is reported here, not as a crash in the middle of a run.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    throw InputError(fmt::format("plugin {}: cannot be loaded: {}", given, dlerror()));
  }
  using InfoFunction = const TrajbenchPluginInfo* (*)();
  auto* symbol = dlsym(handle, TRAJBENCH_PLUGIN_SYMBOL);
  if (!symbol) {
    dlclose(handle);
    throw InputError(fmt::format(
        "plugin {}: has no symbol {}; a plugin ends with TRAJBENCH_PLUGIN(name, register) "
        "(trajbench/cli/plugin.h) and is built with trajbench_add_plugin",
        given, TRAJBENCH_PLUGIN_SYMBOL));
  }
  const TrajbenchPluginInfo* info = reinterpret_cast<InfoFunction>(symbol)();
  if (!info)
    throw InputError(fmt::format("plugin {}: {} returned null", given, TRAJBENCH_PLUGIN_SYMBOL));
  if (info->abi_version != kPluginAbiVersion) {
    throw InputError(fmt::format(
        "plugin {}: built for plugin ABI {}, this trajbench ({}) has ABI {}; rebuild it against "
        "this trajbench",
        given, info->abi_version, kVersion, kPluginAbiVersion));
  }
  const std::string_view built_against = info->trajbench_version ? info->trajbench_version : "";
  if (built_against != kVersion) {
    throw InputError(fmt::format(
        "plugin {}: built against trajbench {}, this is trajbench {}; rebuild it against this "
        "trajbench (C++ classes are not compatible across versions)",
        given, built_against, kVersion));
  }
  const std::string name = info->name ? info->name : "";
  const std::string which = fmt::format("plugin {} ('{}')", given, name);
  if (!info->register_entries) throw InputError(which + ": has no registration function");
  Registries added;
  try {
    info->register_entries(added);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: registration failed: {}", which, e.what()));
  } catch (...) {
    throw InputError(which + ": registration failed: it threw a non-standard exception");
  }
  auto clashes = Clashes(registries.algorithms, added.algorithms);
  const auto problem_clashes = Clashes(registries.problems, added.problems);
  clashes.insert(clashes.end(), problem_clashes.begin(), problem_clashes.end());
  if (!clashes.empty()) {
    throw InputError(fmt::format("{}: registers {}, which {} already; rename it in the plugin",
                                 which, fmt::join(clashes, ", "),
                                 clashes.size() == 1 ? "exists" : "exist"));
  }
  for (const auto& entry : added.algorithms.entries()) registries.algorithms.Add(entry);
  for (const auto& entry : added.problems.entries()) registries.problems.Add(entry);
  return {name, path, Sha256OfFile(path)};
}

}  // namespace

std::vector<PluginRecord> LoadPlugins(const std::vector<std::string>& paths,
                                      Registries& registries) {
  std::vector<PluginRecord> records;
  for (const auto& path : paths) records.push_back(LoadOne(path, registries));
  return records;
}

std::vector<std::string> TakePluginArguments(std::vector<char*>& argv, const char* environment) {
  std::vector<std::string> paths;
  std::vector<char*> kept;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") {  // everything after belongs to the command
      kept.insert(kept.end(), argv.begin() + static_cast<std::ptrdiff_t>(i), argv.end());
      break;
    }
    if (arg == "--plugin") {
      if (i + 1 >= argv.size() || std::string_view(argv[i + 1]).empty()) {
        throw InputError("--plugin needs the path of a shared library");
      }
      paths.emplace_back(argv[++i]);
    } else if (arg.starts_with("--plugin=")) {
      if (arg.size() == 9) throw InputError("--plugin needs the path of a shared library");
      paths.emplace_back(arg.substr(9));
    } else {
      kept.push_back(argv[i]);
    }
  }
  argv = kept;
  if (environment) {
    std::string_view rest = environment;
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      const auto item = rest.substr(0, colon);
      if (!item.empty()) paths.emplace_back(item);
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  return paths;
}

}  // namespace trajbench::cli
