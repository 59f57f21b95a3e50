// Loading plugins (cli/src/plugin_loader.h) built by tests/CMakeLists.txt from tests/cli/plugins.
#include "plugin_loader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sha256.h"
#include "trajbench/core/error.h"
#include "trajbench/core/version.h"

namespace trajbench::cli {
namespace {

std::string Plugin(const std::string& name) {
  return std::string(TRAJBENCH_TEST_PLUGIN_DIR) + "/test_plugin_" + name + ".so";
}

// The InputError's message when loading `paths` into the built-ins; "" if none.
std::string LoadError(const std::vector<std::string>& paths, Registries& registries) {
  try {
    LoadPlugins(paths, registries);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(PluginLoader, AddsWhatAPluginRegistersAndRecordsItsFile) {
  Registries registries = Registries::Builtin();
  const auto before = registries.algorithms.Names().size();
  const auto records = LoadPlugins({Plugin("good")}, registries);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].name, "test-good");
  EXPECT_EQ(records[0].path, Plugin("good"));
  EXPECT_EQ(records[0].sha256, Sha256OfFile(Plugin("good")));
  EXPECT_EQ(registries.algorithms.Names().size(), before + 1);
  // The plugin's factory runs, and its algorithm runs through the host's Evaluator.
  auto algorithm = registries.algorithms.Create("plugin-random");
  const auto sphere = registries.problems.Create("sphere", {{"dimension", 3}});
  const Problem& problem = *sphere;
  Rng rng(1);
  const RunResult result = algorithm->Run(problem, {.budget = 50}, rng);
  EXPECT_EQ(result.evaluations, 50);
  EXPECT_EQ(result.termination, Termination::kBudgetExhausted);
  EXPECT_EQ(problem.Evaluate(result.best_point), result.best_value);
}

struct Refusal {
  std::string plugin;  // "" for a missing file
  std::string reason;
};

TEST(PluginLoader, RefusesABrokenPluginNamingItAndTheReasonAndAddsNothing) {
  const std::vector<Refusal> refusals = {
      {"missing", "no such file"},
      {"no_symbol", "has no symbol trajbench_plugin_info"},
      {"other_version",
       "built against trajbench 0.0.1, this is trajbench " + std::string(kVersion)},
      {"other_abi",
       "built for plugin ABI 2, this trajbench (" + std::string(kVersion) + ") has ABI 1"},
      {"throws", "('test-throws'): registration failed: licence file not found"},
      {"duplicate", "('test-duplicate'): registers algorithm 'pso', which exists already"},
  };
  for (const auto& refusal : refusals) {
    Registries registries = Registries::Builtin();
    const auto before = registries.algorithms.Names();
    const std::string message = LoadError({Plugin(refusal.plugin)}, registries);
    EXPECT_NE(message.find("plugin " + Plugin(refusal.plugin)), std::string::npos) << message;
    EXPECT_NE(message.find(refusal.reason), std::string::npos) << message;
    EXPECT_EQ(registries.algorithms.Names(), before) << refusal.plugin;
  }
}

TEST(PluginLoader, RefusesTheSamePluginTwice) {
  Registries registries = Registries::Builtin();
  const std::string message = LoadError({Plugin("good"), Plugin("good")}, registries);
  EXPECT_NE(message.find("registers algorithm 'plugin-random', which exists already"),
            std::string::npos)
      << message;
}

TEST(PluginLoader, TakesPluginFlagsOutOfTheCommandLineThenTheEnvironment) {
  std::vector<std::string> text = {"trajbench", "--plugin", "a.so",     "run", "--plugin=b.so",
                                   "spec.json", "--",       "--plugin", "c.so"};
  std::vector<char*> argv;
  for (auto& word : text) argv.push_back(word.data());
  const auto paths = TakePluginArguments(argv, "d.so::e.so");
  EXPECT_EQ(paths, (std::vector<std::string>{"a.so", "b.so", "d.so", "e.so"}));
  std::vector<std::string> kept(argv.begin(), argv.end());
  EXPECT_EQ(kept,
            (std::vector<std::string>{"trajbench", "run", "spec.json", "--", "--plugin", "c.so"}));
  std::vector<std::string> dangling = {"trajbench", "run", "--plugin"};
  std::vector<char*> dangling_argv;
  for (auto& word : dangling) dangling_argv.push_back(word.data());
  EXPECT_THROW(TakePluginArguments(dangling_argv, nullptr), InputError);
}

}  // namespace
}  // namespace trajbench::cli
