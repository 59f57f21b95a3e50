#pragma once

#include <filesystem>
#include <string_view>

#include "trajbench/results/trial_record.h"

namespace trajbench {

// The IOHexperimenter version whose analyzer logger (ioh::logger::Analyzer, v2: JSON meta-data
// and two-column .dat files) the export reproduces. IOHanalyzer reads a meta file by the JSON
// path (the `attributes` list, then the .dat columns by those names) when its version is
// >= 0.3.3.
inline constexpr std::string_view kIohFormatVersion = "0.3.23";

// The .dat columns, in the logger's names: the evaluation count and the objective value.
inline constexpr std::string_view kIohColumns[] = {"evaluations", "raw_y"};

struct IohExportSummary {
  int runs = 0;             // trials written as runs
  int trials_left_out = 0;  // trials without a trace point: the logger writes no run for them
};

// Writes `folder` as IOHexperimenter's analyzer logger writes an experiment, for IOHanalyzer:
// per algorithm and problem, OUT/<algorithm>/IOHprofiler_f<id>_<problem>.json (the meta data)
// and OUT/<algorithm>/data_f<id>_<problem>/IOHprofiler_f<id>_DIM<d>.dat (per run a header line
// "evaluations raw_y", then the best-so-far value at each improvement and at the run's last
// evaluation). Problems are numbered from 1 in the spec's order. Every run carries trajbench's
// run attributes gap (where the problem has a reference bracket), seed (as a decimal string, so
// that 64-bit seeds read back exactly), termination and trial. docs/coco-ioh.md gives every field
// and the sources it follows. The folder's traces are valid as LoadResultFolder checks them.
IohExportSummary ExportIoh(const ResultFolder& folder, const std::filesystem::path& out);

}  // namespace trajbench
