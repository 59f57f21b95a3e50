#include "text_files.h"

#include <fmt/format.h>

#include <fstream>

#include "trajbench/core/error.h"

namespace trajbench::detail {

void WriteTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.flush();
  if (!out) throw IoError(fmt::format("cannot write {}", path.string()));
}

std::vector<std::filesystem::path> WriteTextFiles(
    const std::filesystem::path& dir,
    std::initializer_list<std::pair<const char*, std::string>> files) {
  std::vector<std::filesystem::path> written;
  for (const auto& [name, text] : files) {
    written.push_back(dir / name);
    WriteTextFile(written.back(), text);
  }
  return written;
}

}  // namespace trajbench::detail
