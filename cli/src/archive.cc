#include "trajbench/harness/archive.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

#include "commands.h"
#include "flags.h"
#include "trajbench/core/error.h"

namespace trajbench::cli {

Command AddArchiveCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand(
      "archive", "the suites' archives of results: pack a suite run into one, or check one");
  command->require_subcommand(1);

  auto* pack = command->add_subcommand(
      "pack",
      "write a complete suite run as an archive (manifest.json, trials.jsonl.gz, "
      "archive.json with its pins)");
  auto run_dir = std::make_shared<std::string>();
  auto dest = std::make_shared<std::string>();
  pack->add_option("run", *run_dir, "the result folder of trajbench run --suite")->required();
  pack->add_option("-o,--output", *dest, "the archive folder (replaced)")->required();

  auto* repin = command->add_subcommand(
      "repin",
      "write the committed references into an archive's manifest and pins (after make "
      "references); its trials stay as they are");
  auto repin_dir = std::make_shared<std::string>();
  repin->add_option("archive", *repin_dir, "SUITE@SCALE (trajbench-v1@quick) or an archive folder")
      ->required();

  auto* check = command->add_subcommand(
      "check",
      "re-run a sample of an archive's trials and require them bit-identical (exit 1 "
      "when one differs)");
  auto name = std::make_shared<std::string>();
  auto every_cell = std::make_shared<bool>(false);
  auto threads = std::make_shared<int>(2);
  check->add_option("archive", *name, "SUITE@SCALE (trajbench-v1@quick) or an archive folder")
      ->required();
  check->add_flag("--every-cell", *every_cell,
                  "one trial of every (instance, algorithm) cell; default: a sample holding every "
                  "instance and every algorithm");
  AddIntegerFlag<int>(check, "--threads", *threads, "cores to use", 1, kMaxThreads);

  return {command, [=, &registries] {
            if (pack->parsed()) {
              PackArchive(*run_dir, *dest);
              const Archive archive = LoadArchive(*dest);
              fmt::print("{}: {} trials of {} algorithms on {} instances ({}@{})\n", *dest,
                         archive.folder.trials.size(), archive.folder.algorithms.size(),
                         archive.folder.problems.size(), archive.pins.suite, archive.pins.scale);
              return 0;
            }
            if (repin->parsed()) {
              const auto dir = FindArchive(*repin_dir);
              const auto changed = RepinArchive(dir);
              const Archive archive = LoadArchive(dir.string());  // it passes its checks now
              fmt::print("{}: {} references changed{}{}\n", dir.string(), changed.size(),
                         changed.empty() ? "" : ": ", fmt::join(changed, ", "));
              return 0;
            }
            const Archive archive = LoadArchive(*name);
            const auto cells = ArchiveSample(archive, *every_cell);
            const auto start = std::chrono::steady_clock::now();
            const ArchiveCheck result = CheckArchiveTrials(archive, registries, cells, *threads);
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            for (const auto& line : result.differences) fmt::print("differs: {}\n", line);
            fmt::print("{}@{}: {} trials re-run in {:.1f} s, {} identical, {} differ\n",
                       archive.pins.suite, archive.pins.scale, result.rerun, seconds,
                       result.rerun - static_cast<int>(result.differences.size()),
                       result.differences.size());
            if (!result.differences.empty()) {
              fmt::print(
                  "a change altered results: refresh the archive in the same commit "
                  "(make archive)\n");
              return 1;
            }
            return 0;
          }};
}

}  // namespace trajbench::cli
