#include "trajbench/harness/merge.h"

#include <fmt/format.h>

#include "commands.h"
#include "trajbench/core/error.h"

namespace trajbench::cli {

Command AddMergeCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "merge", "join the result folders of one spec's shards (run --shard K/N) into one folder");
  auto out = std::make_shared<std::string>();
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto allow_incomplete = std::make_shared<bool>(false);
  command->add_option("out", *out, "folder to write (new, or empty)")->required();
  command->add_option("dirs", *inputs, "result folders of one spec")->required();
  command->add_flag("--allow-incomplete", *allow_incomplete,
                    "write the merge even when trials are missing (a partial folder)");
  return {command, [=] {
            const std::vector<std::filesystem::path> dirs(inputs->begin(), inputs->end());
            const MergeOutcome outcome = MergeResultFolders(*out, dirs, *allow_incomplete);
            for (const auto& dir : outcome.partial_lines) {
              fmt::print(stderr, "merge: {}: skipped the cut-short last line of trials.jsonl\n",
                         dir.string());
            }
            if (!outcome.written) {
              fmt::print(stderr,
                         "merge: {} trials missing, nothing was written: {}\nrun the missing "
                         "shards (or --resume them), or pass --allow-incomplete\n",
                         outcome.missing.size(), outcome.missing_text);
              return kExitTrialsFailed;
            }
            if (!outcome.missing.empty()) fmt::print(stderr, "merge: {}\n", outcome.missing_text);
            fmt::print("merged {} folders into {}: {} trials{}\n", dirs.size(), *out,
                       outcome.trials,
                       outcome.duplicates
                           ? fmt::format(" ({} found identical in two folders, written once)",
                                         outcome.duplicates)
                           : "");
            return 0;
          }};
}

}  // namespace trajbench::cli
