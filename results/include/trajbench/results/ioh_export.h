#pragma once

#include <filesystem>

#include "trajbench/results/trial_record.h"

namespace trajbench {

// Writes `folder` in IOHprofiler's format (the JSON meta-data and .dat files of IOHexperimenter
// 0.3.3 and later, which IOHanalyzer loads): OUT/<algorithm>/IOHprofiler_f<id>_<problem>.json
// with one run per trial (its seed as a run attribute), and the best-so-far at each improvement
// in OUT/<algorithm>/data_f<id>_<problem>/IOHprofiler_f<id>_DIM<d>.dat. Problems are numbered
// from 1 in the spec's order. Returns the number of runs written.
int ExportIoh(const ResultFolder& folder, const std::filesystem::path& out);

}  // namespace trajbench
