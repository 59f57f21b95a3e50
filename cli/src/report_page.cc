#include "report_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "trajbench/core/error.h"
#include "trajbench/harness/spec.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench::cli {
namespace {

// The raster's longest side: a 2D task's plane, and each projection of a 3D one. Enough to
// see the obstacles' shapes in a figure a few hundred pixels wide, small enough that 24 tasks
// add about a megabyte to the page.
constexpr int kRasterSide2d = 200;
constexpr int kRasterSide3d = 120;

std::string Base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t triple = (a << 16) | (b << 8) | c;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

// A coarse raster over grid axes (`u`, `v`): pixel (i, j) holds the fraction (0..255) of the
// cells under it that are in the set, over every cell of the remaining axis for a 3D grid.
// Rows from the lowest v up; each pixel covers `step` cells along both axes.
template <int Dim>
nlohmann::json Raster(const CellGrid<Dim>& grid, int u, int v, int side) {
  const auto& size = grid.size();
  const int step = std::max(1, static_cast<int>(std::ceil(
                                   static_cast<double>(std::max(size[u], size[v])) / side)));
  const int width = (size[u] + step - 1) / step, height = (size[v] + step - 1) / step;
  std::vector<std::int64_t> members(static_cast<std::size_t>(width) * height, 0);
  grid.ForEachMember([&](const Cell<Dim>& cell) {
    ++members[static_cast<std::size_t>(cell[v] / step) * width + cell[u] / step];
  });
  std::vector<std::uint8_t> pixels(members.size());
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      // The cells under the pixel: a full step x step block, cut at the grid's edge, times the
      // depth of the projected axis.
      std::int64_t under = static_cast<std::int64_t>(std::min(step, size[u] - i * step)) *
                           std::min(step, size[v] - j * step);
      if constexpr (Dim == 3) under *= size[3 - u - v];
      const auto k = static_cast<std::size_t>(j) * width + i;
      pixels[k] = static_cast<std::uint8_t>(std::lround(255.0 * members[k] / under));
    }
  }
  return {{"axes", {u, v}},
          {"width", width},
          {"height", height},
          {"x", {grid.FromGrid(u, 0), grid.FromGrid(u, size[u])}},
          {"y", {grid.FromGrid(v, 0), grid.FromGrid(v, size[v])}},
          {"pixels", Base64(pixels)}};
}

// The options the page builds a task with: the spec's, with the cell sizes that only shape the
// drawing made coarser (kCoarser), so that the delta tasks' cell sets, whose finest build takes
// about half a second each, cost a few hundredths. The raster's pixels are coarser still, and
// the trajectories' feasibility comes from the trials, not from this build. Returns the options
// and {name: [the spec's value, the page's]} for each option changed.
std::pair<nlohmann::json, nlohmann::json> PageOptions(const nlohmann::json& spec_options) {
  // Option, factor, the rule's upper end (delta_tasks.cc: cell_mm <= 100 mm, resolution <= 20 deg).
  struct Coarser {
    const char* option;
    double factor, most;
  };
  static constexpr std::array<Coarser, 2> kCoarser{{{"cell_mm", 2.0, 100.0},
                                                    {"resolution", 1.5, 20.0}}};
  nlohmann::json options = spec_options;
  nlohmann::json changed = nlohmann::json::object();
  for (const auto& c : kCoarser) {
    const auto found = options.find(c.option);
    if (found == options.end() || !found->is_number()) continue;
    const double value = found->get<double>();
    const double coarse = std::min(value * c.factor, c.most);
    if (coarse <= value) continue;
    changed[c.option] = {value, coarse};
    *found = coarse;
  }
  return {options, changed};
}

nlohmann::json WorkspaceOf(const TrajectoryProblem& task, const ResultFolder& folder,
                           const std::string& label) {
  const auto grids = task.Grids();
  if (grids.empty()) return {{"note", "the task has no cell set to draw"}};
  const NamedGrid& named = grids.front();
  nlohmann::json rasters = nlohmann::json::array();
  std::visit(
      [&](const auto* grid) {
        using Grid = std::remove_cv_t<std::remove_pointer_t<decltype(grid)>>;
        if constexpr (std::is_same_v<Grid, CellGrid<2>>) {
          rasters.push_back(Raster(*grid, 0, 1, kRasterSide2d));
        } else {
          for (const auto& [u, v] : std::array<std::pair<int, int>, 3>{{{0, 1}, {0, 2}, {1, 2}}})
            rasters.push_back(Raster(*grid, u, v, kRasterSide3d));
        }
      },
      named.grid);
  // Each algorithm's best trial: the lowest best value, the first such trial (as
  // ExportFolderTasks picks it), with a point of the task's size.
  std::map<std::string, const TrialRecord*> best;
  for (const TrialRecord& record : folder.trials) {
    const RunResult& r = record.result;
    if (record.problem != label || !std::isfinite(r.best_value) ||
        static_cast<int>(r.best_point.size()) != task.dimension())
      continue;
    const TrialRecord*& current = best[record.algorithm];
    if (!current || r.best_value < current->result.best_value ||
        (r.best_value == current->result.best_value && record.trial < current->trial))
      current = &record;
  }
  nlohmann::json trajectories = nlohmann::json::array();
  for (const std::string& algorithm : folder.algorithms) {
    const auto found = best.find(algorithm);
    if (found == best.end()) continue;
    const TrialRecord& record = *found->second;
    const TrajectoryReport detail = task.EvaluateDetailed(record.result.best_point);
    trajectories.push_back({{"algorithm", algorithm},
                            {"trial", record.trial},
                            {"best_value", record.result.best_value},
                            {"feasible", record.feasible},
                            {"vertices", detail.vertices}});
  }
  return {{"grid", named.name},
          {"description", named.description},
          {"unit", named.unit},
          {"dimension", task.space_dimension()},
          {"rasters", rasters},
          {"trajectories", trajectories}};
}

}  // namespace

nlohmann::json WorkspaceViews(const ResultFolder& folder, const Registries& registries) {
  nlohmann::json views = nlohmann::json::object();
  ExperimentSpec spec;
  try {
    spec = SpecFromJson(folder.info.spec, "manifest.json: spec");
  } catch (const std::exception& error) {
    for (const auto& label : folder.problems) {
      views[label] = {{"note", fmt::format("the manifest's spec does not load: {}", error.what())}};
    }
    return views;
  }
  for (const ProblemSpec& p : spec.problems) {
    try {
      const auto [options, coarser] = PageOptions(p.options);
      const auto problem = registries.problems.Create(p.name, options);
      const auto* task = dynamic_cast<const TrajectoryProblem*>(problem.get());
      if (!task) {
        views[p.label] = {{"note", fmt::format("{} is not a trajectory task: it has no workspace "
                                               "to draw",
                                               p.name)}};
        continue;
      }
      views[p.label] = WorkspaceOf(*task, folder, p.label);
      views[p.label]["coarser"] = coarser;
    } catch (const std::exception& error) {
      views[p.label] = {{"note", fmt::format("{} does not build here: {}", p.name, error.what())}};
    }
  }
  return views;
}

std::filesystem::path WriteReportPage(const Report& report, const SuiteReport* suite,
                                      const nlohmann::json& workspaces,
                                      const std::vector<std::string>& yours,
                                      const std::filesystem::path& dir) {
  const nlohmann::json data = {{"report", ToJson(report)},
                               {"suite", suite ? ToJson(*suite) : nlohmann::json(nullptr)},
                               {"yours", yours},
                               {"workspaces", workspaces}};
  std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  // Inside <script>, "</" could close the element; "<\/" is the same JSON string.
  std::string embedded;
  embedded.reserve(json.size() + json.size() / 1000);
  for (std::size_t i = 0; i < json.size(); ++i) {
    embedded += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') embedded += '\\';
  }
  const std::string title =
      data["report"].value("name", std::string()).empty()
          ? std::string("trajbench report")
          : "trajbench report: " + data["report"].value("name", std::string());
  std::string escaped_title;
  for (const char c : title) {
    if (c == '<') escaped_title += "&lt;";
    else if (c == '&') escaped_title += "&amp;";
    else escaped_title += c;
  }
  const std::filesystem::path path = dir / "report.html";
  std::ofstream out(path, std::ios::binary);
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << escaped_title << "</title>\n<style>\n"
      << kPageStyle << "</style>\n</head>\n<body>\n"
      << "<noscript>This page draws its tables and charts with JavaScript; report.md holds the "
         "same tables as text.</noscript>\n"
      << "<main id=\"page\"></main>\n"
      << "<script id=\"trajbench-data\" type=\"application/json\">" << embedded << "</script>\n"
      << "<script>\n" << kD3Script << "\n</script>\n"
      << "<script>\n" << kPlotScript << "\n</script>\n"
      << "<script>\n" << kPageScript << "\n</script>\n</body>\n</html>\n";
  out.flush();
  if (!out) throw IoError(fmt::format("cannot write {}", path.string()));
  return path;
}

}  // namespace trajbench::cli
