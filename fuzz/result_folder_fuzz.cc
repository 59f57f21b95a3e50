// libFuzzer target: a result folder's manifest.json and trials.jsonl (the input holds both,
// split at the first line "---") written to a scratch folder and read by LoadResultFolder.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "trajbench/core/error.h"
#include "trajbench/results/trial_record.h"

namespace {

const std::filesystem::path& Scratch() {
  static const std::filesystem::path dir = [] {
    auto path = std::filesystem::temp_directory_path() /
                ("trajbench-fuzz-folder-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return dir;
}

void Write(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find("\n---\n");
  Write(Scratch() / "manifest.json", text.substr(0, split));
  Write(Scratch() / "trials.jsonl",
        split == std::string_view::npos ? std::string_view() : text.substr(split + 5));
  try {
    (void)trajbench::LoadResultFolder(Scratch());
  } catch (const trajbench::InputError&) {
  }
  return 0;
}
