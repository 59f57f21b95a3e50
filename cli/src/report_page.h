#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "trajbench/harness/registries.h"
#include "trajbench/results/report.h"
#include "trajbench/results/suite_report.h"
#include "trajbench/results/trial_record.h"

namespace trajbench::cli {

// The page's charting library (d3 and Observable Plot from web/node_modules, pinned by
// web/package-lock.json) and its own script and style (web/page/), built into the binary by
// cli/CMakeLists.txt so that report.html opens from disk with no network.
extern const char kD3Script[];
extern const char kPlotScript[];
extern const char kPageScript[];
extern const char kPageStyle[];

// What the page's workspace view draws for each trajectory task of the folder, keyed by the
// problem's label: the decision space's cell set as coarse rasters (one for a 2D task, the three
// axis-plane projections for a 3D one: each pixel the fraction of the cells under it that are
// in the set) and each algorithm's best trial as a polyline (the trial ExportFolderTasks
// exports). A problem the registries no longer build, or that is not a trajectory task, gets
// {"note": why}. Reads no trace.
nlohmann::json WorkspaceViews(const ResultFolder& folder, const Registries& registries);

// Writes `dir`/report.html: one page with what its views draw embedded (report.json's and, for
// a suite's run, suite.json's content, `yours` (the algorithms to mark) and `workspaces`, from
// WorkspaceViews); it opens from disk with no network. Returns its path.
std::filesystem::path WriteReportPage(const Report& report, const SuiteReport* suite,
                                      const nlohmann::json& workspaces,
                                      const std::vector<std::string>& yours,
                                      const std::filesystem::path& dir);

}  // namespace trajbench::cli
