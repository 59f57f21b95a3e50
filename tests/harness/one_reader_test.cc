// Every command that reads a result folder goes through LoadResultFolder: fed the same broken
// folder, the loader, the comparison, the merge, the IOH export and a resumed run refuse it with
// the same message, and none of them writes anything.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"
#include "trajbench/harness/merge.h"
#include "trajbench/harness/runner.h"
#include "trajbench/results/compare.h"
#include "trajbench/results/ioh_export.h"
#include "trajbench/results/result_folder.h"

namespace trajbench {
namespace {

using ::trajbench::test_support::ErrorOf;  // what a reader says when it refuses a folder

namespace fs = std::filesystem;

// sphere (2-D) x random, 2 trials of 200 evaluations.
ExperimentSpec Spec() {
  ExperimentSpec spec;
  spec.trials = 2;
  spec.budget = 200;
  spec.problems = {{"sphere", "sphere", {{"dimension", 2}}}};
  spec.algorithms = {{"random"}};
  return spec;
}

// A scratch folder removed at the end of the test.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    path = fs::temp_directory_path() / ("trajbench_one_reader_test_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
};

std::vector<nlohmann::json> ReadLines(const fs::path& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

void WriteFolder(const fs::path& dir, const nlohmann::json& manifest,
                 const std::vector<nlohmann::json>& lines) {
  fs::create_directories(dir);
  std::ofstream(dir / "manifest.json") << manifest.dump(2) << '\n';
  std::ofstream out(dir / "trials.jsonl");
  for (const auto& line : lines) out << line.dump() << '\n';
}


// One malformed folder: a change to the healthy one's manifest and lines, and the refusal's
// text after "DIR/trials.jsonl line 1 (trial T of sphere / random): " (or, for a manifest rule,
// the whole message after "DIR/").
struct BrokenFolder {
  const char* name;
  std::function<void(nlohmann::json& manifest, std::vector<nlohmann::json>& lines)> change;
  std::function<std::string(const nlohmann::json& first)> rule;
  bool manifest_rule = false;
};

std::vector<BrokenFolder> BrokenFolders() {
  using Json = nlohmann::json;
  using Lines = std::vector<Json>;
  const auto constant = [](std::string text) { return [text](const Json&) { return text; }; };
  return {
      {"trace_out_of_order",
       [](Json&, Lines& l) {
         l[0]["trace"] = {{2, 10.0}, {1, 5.0}};
       },
       constant("field trace[1]: evaluations 1 not after the previous point's 2: the trace must "
                "be in increasing order")},
      {"trace_increasing",
       [](Json&, Lines& l) {
         l[0]["trace"] = {{1, 5.0}, {2, 6.0}};
       },
       constant("field trace[1]: best value 6 not below the previous point's 5: a trace records "
                "only improvements")},
      {"trace_repeats_a_value",
       [](Json&, Lines& l) {
         l[0]["trace"] = {{1, 5.0}, {2, 5.0}};
       },
       constant("field trace[1]: best value 5 not below the previous point's 5: a trace records "
                "only improvements")},
      {"trace_past_the_evaluations",
       [](Json&, Lines& l) {
         l[0]["trace"] = {{201, 1.0}};
       },
       constant("field trace[0]: evaluations 201 exceed the trial's evaluations 200")},
      {"trace_starts_at_zero",
       [](Json&, Lines& l) {
         l[0]["trace"] = {{0, 1.0}};
       },
       constant("field trace[0]: evaluations 0 must be >= 1")},
      {"trace_value_null",
       [](Json&, Lines& l) {
         l[0]["trace"] = {{1, nullptr}};
       },
       constant("field trace[0]: best value inf is not finite")},
      {"best_point_too_short", [](Json&, Lines& l) { l[0]["best_point"] = {0.5}; },
       constant("field best_point: 1 coordinates, but the manifest's "
                "problem_info.sphere.dimension is 2")},
      {"manifest_dimension_contradicts_the_points",
       [](Json& m, Lines&) {
         auto& info = m["problem_info"]["sphere"];
         info["dimension"] = 3;
         info["lower"].push_back(-1.0);
         info["upper"].push_back(1.0);
       },
       constant("field best_point: 2 coordinates, but the manifest's "
                "problem_info.sphere.dimension is 3")},
      {"lower_of_the_wrong_length",
       [](Json& m, Lines&) { m["problem_info"]["sphere"]["lower"] = {-1.0}; },
       constant("manifest.json.problem_info.sphere.lower: 1 numbers, but dimension is 2"), true},
      {"best_point_outside_the_box", [](Json&, Lines& l) { l[0]["best_point"][0] = 1e9; },
       [](const Json&) {
         return std::string("field best_point[0]: 1000000000 is outside the box");
       }},
      {"negative_wall_seconds", [](Json&, Lines& l) { l[0]["wall_seconds"] = -5; },
       constant("field wall_seconds: -5 must be a finite number >= 0")},
      {"failed_without_a_message", [](Json&, Lines& l) { l[0]["termination"] = "failed"; },
       constant("field message: a failed trial must say why (it is empty)")},
      {"message_on_a_trial_that_did_not_fail", [](Json&, Lines& l) { l[0]["message"] = "oops"; },
       [](const Json& first) {
         return fmt::format(
             "field message: must be empty for a trial that did not fail "
             "(termination {})",
             first["termination"].get<std::string>());
       }},
      {"no_best_point_without_failing", [](Json&, Lines& l) { l[0]["best_point"] = Json::array(); },
       [](const Json& first) {
         return fmt::format(
             "field best_point: a trial that did not fail (termination {}) "
             "evaluated a point; only a failed trial may have none",
             first["termination"].get<std::string>());
       }},
      {"failed_without_a_point_but_a_value",
       [](Json&, Lines& l) {
         l[0]["termination"] = "failed";
         l[0]["message"] = "boom";
         l[0]["best_point"] = Json::array();
         l[0]["best_value"] = 2.5;
       },
       constant("field best_point: empty, but best_value is 2.5: a trial without a best point has "
                "best_value null")},
      {"wrong_seed", [](Json&, Lines& l) { l[0]["seed"] = 12345; },
       [](const Json&) { return std::string("field seed: 12345 is not the trial's seed "); }},
  };
}

TEST(OneReader, EveryReaderRefusesEachBrokenFolderWithTheSameMessage) {
  ScratchDir scratch;
  const fs::path good = scratch.path / "good";
  RunControl quiet{.quiet = true};
  RunExperimentToFolder(Spec(), Registries::Builtin(), good, quiet);
  ASSERT_NO_THROW(LoadResultFolder(good));
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(good / "manifest.json"));
  const auto lines = ReadLines(good / "trials.jsonl");
  ASSERT_EQ(lines.size(), 2u);

  for (const BrokenFolder& broken : BrokenFolders()) {
    SCOPED_TRACE(broken.name);
    const fs::path dir = scratch.path / broken.name;
    nlohmann::json m = manifest;
    auto l = lines;
    broken.change(m, l);
    WriteFolder(dir, m, l);
    const std::string expected =
        broken.manifest_rule
            ? fmt::format("{}/{}", dir.string(), broken.rule(l[0]))
            : fmt::format("{}/trials.jsonl line 1 (trial {} of sphere / random): {}", dir.string(),
                          l[0]["trial"].get<int>(), broken.rule(l[0]));

    const std::string loaded = ErrorOf([&] { LoadResultFolder(dir); });
    EXPECT_EQ(loaded.substr(0, expected.size()), expected) << loaded;
    const fs::path out = scratch.path / (std::string(broken.name) + "_out");
    const std::map<std::string, std::string> refusals = {
        {"compare", ErrorOf([&] { CompareResultFolders(good, dir); })},
        {"merge", ErrorOf([&] {
           MergeResultFolders(out, {good, dir}, true);
         })},
        {"export-ioh", ErrorOf([&] { ExportIoh(LoadResultFolder(dir), out); })},
        {"resume", ErrorOf([&] {
           RunControl resume{.resume = true, .quiet = true};
           RunExperimentToFolder(Spec(), Registries::Builtin(), dir, resume);
         })},
    };
    for (const auto& [reader, refusal] : refusals) {
      EXPECT_EQ(refusal, loaded) << reader;
    }
    EXPECT_FALSE(fs::exists(out)) << "a reader wrote before it refused";
    // The resume changed nothing: the folder is as it was written.
    EXPECT_EQ(ReadLines(dir / "trials.jsonl"), l);
  }
}

TEST(OneReader, TheDuplicateOfATrialIsNamedAtItsSecondLine) {
  ScratchDir scratch;
  const fs::path good = scratch.path / "good";
  RunControl quiet{.quiet = true};
  RunExperimentToFolder(Spec(), Registries::Builtin(), good, quiet);
  auto lines = ReadLines(good / "trials.jsonl");
  lines.push_back(lines[0]);
  std::ofstream(good / "trials.jsonl", std::ios::app) << lines[0].dump() << '\n';
  EXPECT_EQ(ErrorOf([&] { LoadResultFolder(good); }),
            fmt::format("{}/trials.jsonl line 3 (trial {} of sphere / random): field trial: "
                        "appears twice (first at line 1); the folder was written by two runs at "
                        "once and needs repair by hand",
                        good.string(), lines[0]["trial"].get<int>()));
}

TEST(OneReader, AFolderPathThatIsNotUtf8IsRefusedByEveryReader) {
  ScratchDir scratch;
  const fs::path bad = scratch.path / "r\xff";
  RunControl quiet{.quiet = true};
  RunExperimentToFolder(Spec(), Registries::Builtin(), scratch.path / "good", quiet);
  fs::rename(scratch.path / "good", bad);
  const std::string expected = fmt::format(
      "the result folder {}/r\\xFF has a path that is not valid UTF-8 (bytes shown as \\xHH), "
      "which the result files (JSON) cannot hold; rename or move it to a UTF-8 path (nothing was "
      "read or written)",
      scratch.path.string());
  EXPECT_EQ(ErrorOf([&] { LoadResultFolder(bad); }), expected);
  EXPECT_EQ(ErrorOf([&] { CompareResultFolders(bad, bad); }), expected);
  EXPECT_EQ(ErrorOf([&] { MergeResultFolders(scratch.path / "out", {bad}, true); }), expected);
  const fs::path out = scratch.path / "out\xfe";
  EXPECT_EQ(ErrorOf([&] { MergeResultFolders(out, {bad}, true); }),
            fmt::format("merge: the output folder {}/out\\xFE has a path that is not valid "
                        "UTF-8 (bytes shown as \\xHH), which the result files (JSON) cannot "
                        "hold; rename or move it to a UTF-8 path (nothing was read or written)",
                        scratch.path.string()));
  EXPECT_FALSE(fs::exists(scratch.path / "out"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace trajbench
