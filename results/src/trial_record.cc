#include "trajbench/results/trial_record.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>

#include "format.h"
#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/parse.h"

namespace trajbench {
namespace {

// A cost of +inf (a point never evaluated, a NaN cost) is written as null, read back as +inf.
using detail::JsonNumber;
using detail::NumberFromJson;

const nlohmann::json& Field(const nlohmann::json& json, const char* name) {
  const auto it = json.find(name);
  if (it == json.end()) throw InputError(fmt::format("trial record has no field '{}'", name));
  return *it;
}

// An integer field, refused when it does not fit (a "trial" of 2^32 is not trial 0).
template <typename Int>
Int IntegerField(const nlohmann::json& json, const char* name) {
  const nlohmann::json& value = Field(json, name);
  const auto parsed = JsonInteger<Int>(value);
  if (!parsed) {
    throw InputError(fmt::format("trial record field '{}' = {}: must be {}", name,
                                 JsonExcerpt(value), IntegerRangeText<Int>()));
  }
  return *parsed;
}

}  // namespace

nlohmann::json ToJson(const TrialRecord& record) {
  const RunResult& r = record.result;
  nlohmann::json trace = nlohmann::json::array();
  for (const auto& point : r.trace)
    trace.push_back({point.evaluations, JsonNumber(point.best_value)});
  nlohmann::json json = {
      {"problem", record.problem},
      {"problem_name", record.problem_name},
      {"algorithm", record.algorithm},
      {"algorithm_name", record.algorithm_name},
      {"options", record.options},
      {"trial", record.trial},
      {"seed", record.seed},
      {"best_value", JsonNumber(r.best_value)},
      {"best_point", r.best_point},
      {"feasible", record.feasible},
      {"evaluations", r.evaluations},
      {"wall_seconds", r.wall_seconds},
      {"termination", std::string(ToString(r.termination))},
      {"message", r.message},
      {"trace", trace},
  };
  // Only for a restarting run, so that other records read as they always did.
  if (record.restarts) json["restarts"] = *record.restarts;
  // Only for a planner's trial, likewise.
  if (record.path) {
    json["path"] = {{"cost", JsonNumber(record.path->cost)},
                    {"vertices", record.path->vertices},
                    {"segment_checks", record.path->segment_checks}};
  }
  return json;
}

TrialRecord TrialRecordFromJson(const nlohmann::json& json) {
  if (!json.is_object()) throw InputError("trial record is not a JSON object");
  TrialRecord record;
  try {
    record.problem = Field(json, "problem").get<std::string>();
    record.problem_name = Field(json, "problem_name").get<std::string>();
    record.algorithm = Field(json, "algorithm").get<std::string>();
    record.algorithm_name = Field(json, "algorithm_name").get<std::string>();
    record.options = Field(json, "options");
    record.trial = IntegerField<int>(json, "trial");
    record.seed = IntegerField<std::uint64_t>(json, "seed");
    record.feasible = Field(json, "feasible").get<bool>();
    RunResult& r = record.result;
    r.best_value = NumberFromJson(Field(json, "best_value"));
    r.best_point = Field(json, "best_point").get<std::vector<double>>();
    r.evaluations = IntegerField<std::int64_t>(json, "evaluations");
    r.wall_seconds = Field(json, "wall_seconds").get<double>();
    r.termination = TerminationFromString(Field(json, "termination").get<std::string>());
    r.message = json.value("message", "");
    if (json.contains("restarts")) {
      const auto restarts = JsonInteger<int>(json["restarts"]);
      if (!restarts || *restarts < 0) {
        throw InputError(fmt::format("trial record field 'restarts' = {}: must be an integer >= 0",
                                     JsonExcerpt(json["restarts"])));
      }
      record.restarts = *restarts;
    }
    if (json.contains("path")) {
      const nlohmann::json& path = json["path"];
      if (!path.is_object()) {
        throw InputError(fmt::format("trial record field 'path' = {}: must be an object",
                                     JsonExcerpt(path)));
      }
      PlannedPath planned;
      planned.cost = NumberFromJson(Field(path, "cost"));
      planned.vertices = IntegerField<int>(path, "vertices");
      planned.segment_checks = IntegerField<std::int64_t>(path, "segment_checks");
      record.path = planned;
    }
    const nlohmann::json& trace = Field(json, "trace");
    if (trace.is_array()) r.trace.reserve(trace.size());  // no spare capacity per record
    for (const auto& point : trace) {
      // A count that is not an integer in range (1e102) is refused, not converted (UB).
      const auto evaluations = JsonInteger<std::int64_t>(point.at(0));
      if (!evaluations) {
        throw InputError(fmt::format("trial record field 'trace' evaluations = {}: must be {}",
                                     JsonExcerpt(point.at(0)), IntegerRangeText<std::int64_t>()));
      }
      r.trace.push_back({*evaluations, NumberFromJson(point.at(1))});
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("malformed trial record: {}", e.what()));
  }
  return record;
}

namespace {

// The whole of a gzip file, decompressed; IoError when it cannot be read or is corrupt.
std::string ReadGzipFile(const std::filesystem::path& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw IoError(fmt::format("cannot read {}", path.string()));
  std::string text;
  std::vector<char> buffer(1 << 20);
  for (;;) {
    const int n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()));
    if (n < 0) {
      int code = 0;
      const std::string why = gzerror(file, &code);
      gzclose(file);
      throw IoError(fmt::format("{}: corrupt gzip data ({})", path.string(), why));
    }
    if (n == 0) break;
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
  gzclose(file);
  return text;
}

}  // namespace

TrialFile ReadTrialFile(const std::filesystem::path& path) {
  TrialFile file;
  std::error_code error;
  std::unique_ptr<std::istream> stream;
  std::filesystem::path& source = file.source;
  source = path;
  if (!std::filesystem::exists(path, error)) {
    // An archived folder keeps its trials gzip'd beside where trials.jsonl would be.
    source = std::filesystem::path(path.string() + ".gz");
    if (!std::filesystem::exists(source, error)) return file;
    stream = std::make_unique<std::istringstream>(ReadGzipFile(source));
  } else {
    auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*in || std::filesystem::is_directory(path, error)) {
      throw IoError(fmt::format("cannot read {}", path.string()));
    }
    stream = std::move(in);
  }
  std::istream& in = *stream;
  // The lines counted first, so that the records are allocated once: a growing vector would
  // hold up to three times their size while it moves them.
  {
    std::size_t newlines = 0;
    std::vector<char> buffer(1 << 20);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      newlines +=
          static_cast<std::size_t>(std::count(buffer.data(), buffer.data() + in.gcount(), '\n'));
    }
    file.records.reserve(newlines);
    file.lines.reserve(newlines);
    in.clear();
    in.seekg(0);
    if (!in) throw IoError(fmt::format("cannot read {}", source.string()));
  }
  std::string line;
  std::uintmax_t offset = 0;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (in.eof()) {  // no newline after it: a line cut short by a killed run
      file.had_partial_line = !line.empty();
      break;
    }
    offset += line.size() + 1;
    if (line.empty()) {
      file.valid_bytes = offset;
      continue;
    }
    const nlohmann::json json = ParseJson(line, fmt::format("{} line {}", source.string(), number));
    try {
      file.records.push_back(TrialRecordFromJson(json));
      file.lines.push_back(number);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{} line {}: {}", source.string(), number, e.what()));
    }
    file.valid_bytes = offset;
  }
  return file;
}

}  // namespace trajbench
