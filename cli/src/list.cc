#include <fmt/format.h>

#include "commands.h"

namespace trajbench::cli {
namespace {

template <typename Product>
void PrintEntries(const Registry<Product>& registry) {
  for (const auto& entry : registry.entries()) {
    fmt::print("{}\n    {}\n", entry.name, entry.description);
    for (const auto& option : entry.describe_options()) {
      fmt::print("    --  {} ({}, default {}){}{}\n        {}\n", option.name, option.type,
                 option.value, option.rule.empty() ? "" : ": ", option.rule, option.description);
    }
  }
}

}  // namespace

Command AddListCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand("list", "list the registered problems or algorithms");
  auto what = std::make_shared<std::string>();
  command->add_option("what", *what, "problems or algorithms")
      ->required()
      ->check(CLI::IsMember({"problems", "algorithms"}));
  return {command, [what, &registries] {
            if (*what == "problems") {
              PrintEntries(registries.problems);
            } else {
              PrintEntries(registries.algorithms);
            }
            return 0;
          }};
}

}  // namespace trajbench::cli
