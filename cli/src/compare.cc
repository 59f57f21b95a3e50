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
    std::string base, candidate, mode = "auto", out, json, junit;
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
  AddRealFlag(command, "--auc-loss", flags->options.auc_loss,
              "statistical: an anytime regression needs A12 <= 1 - a12 or the mean ECDF area "
              "lower by more than this",
              0.0, false, 1.0);
  command->add_option("--out", flags->out, "also write the Markdown summary to this file");
  command->add_option("--json", flags->json,
                      "also write every cell's statistics and verdict to this file (JSON)");
  command->add_option("--junit", flags->junit,
                      "also write JUnit XML to this file: a test case per problem x algorithm");
  return {command, [flags] {
            CompareOptions options = flags->options;
            options.mode = CompareModeFromString(flags->mode);
            const Comparison comparison =
                CompareResultFolders(flags->base, flags->candidate, options);
            const std::string markdown = FormatMarkdown(comparison);
            fmt::print("{}", markdown);
            const auto write = [](const std::string& path, const std::string& text) {
              if (path.empty()) return;
              std::ofstream out(path);
              if (!(out << text)) throw IoError(fmt::format("{}: cannot write", path));
            };
            write(flags->out, markdown);
            write(flags->json, ToJson(comparison).dump(2) + "\n");
            write(flags->junit, FormatJunit(comparison));
            return comparison.ExitCode();
          }};
}

}  // namespace trajbench::cli
