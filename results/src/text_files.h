#pragma once

// Private to results/ (not installed): how the reports and the IOHprofiler export write their
// text files, in one place, with one error.

#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace trajbench::detail {

// Writes `text` to `path`, replacing the file; throws IoError "cannot write PATH" when that
// fails.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

// Writes each (name, text) into the folder `dir`, which must exist, in order; returns the paths
// written. Throws as WriteTextFile, at the first file that fails.
std::vector<std::filesystem::path> WriteTextFiles(
    const std::filesystem::path& dir,
    std::initializer_list<std::pair<const char*, std::string>> files);

}  // namespace trajbench::detail
