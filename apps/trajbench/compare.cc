#include "trajbench/results/compare.h"

#include <fmt/format.h>

#include <fstream>

#include "commands.h"
#include "flags.h"
#include "trajbench/core/error.h"

namespace trajbench::cli {

Command AddCompareCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "compare",
      "regression check of NEW against BASE (result folders); exit 0 no regression, 1 regression "
      "or behaviour changed, 2 unusable input");
  struct Flags {
    std::string base, candidate, mode = "auto", out;
    CompareOptions options;
  };
  auto flags = std::make_shared<Flags>();
  command->add_option("base", flags->base, "the reference result folder")->required();
  command->add_option("new", flags->candidate, "the result folder to check")->required();
  command
      ->add_option("--mode", flags->mode,
                   "exact: same spec, every trial must repeat; statistical: tests per problem x "
                   "algorithm; auto: exact when the spec hashes agree")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "exact", "statistical"}));
  AddRealFlag(command, "--a12", flags->options.a12_threshold,
              "statistical: a regression needs A12(new, base) >= this, or the median loss", 0.5,
              false, 1.0);
  AddRealFlag(command, "--median-loss", flags->options.median_loss,
              "statistical: ... or the median worse by more than this fraction", 0.0, false);
  AddRealFlag(command, "--alpha", flags->options.alpha, "significance level, after Holm", 0.0,
              true, 1.0);
  command->add_option("--out", flags->out, "also write the Markdown summary to this file");
  return {command, [flags] {
            CompareOptions options = flags->options;
            options.mode = CompareModeFromString(flags->mode);
            const Comparison comparison =
                CompareResultFolders(flags->base, flags->candidate, options);
            const std::string markdown = FormatMarkdown(comparison);
            fmt::print("{}", markdown);
            if (!flags->out.empty()) {
              std::ofstream out(flags->out);
              if (!(out << markdown)) {
                throw IoError(fmt::format("{}: cannot write the summary", flags->out));
              }
            }
            return comparison.ExitCode();
          }};
}

}  // namespace trajbench::cli
