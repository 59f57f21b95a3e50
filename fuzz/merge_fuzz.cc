// libFuzzer target: `trajbench merge` over two shard folders. The input holds both folders,
// split at the first line "===", each as result_folder's input (manifest.json, a line "---",
// trials.jsonl); they are written to scratch folders and merged into a third, which is removed
// after each input. Byte 0's low bit is --allow-incomplete. Bad input must end in InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "trajbench/core/error.h"
#include "trajbench/harness/merge.h"

namespace {

const std::filesystem::path& Scratch() {
  static const std::filesystem::path dir = [] {
    auto path = std::filesystem::temp_directory_path() /
                ("trajbench-fuzz-merge-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path / "a");
    std::filesystem::create_directories(path / "b");
    return path;
  }();
  return dir;
}

void Write(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void WriteFolder(const std::filesystem::path& folder, std::string_view text) {
  const auto split = text.find("\n---\n");
  Write(folder / "manifest.json", text.substr(0, split));
  Write(folder / "trials.jsonl",
        split == std::string_view::npos ? std::string_view() : text.substr(split + 5));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool allow_incomplete = (data[0] & 1) != 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto split = text.find("\n===\n");
  WriteFolder(Scratch() / "a", text.substr(0, split));
  WriteFolder(Scratch() / "b",
              split == std::string_view::npos ? std::string_view() : text.substr(split + 5));
  const std::filesystem::path out = Scratch() / "out";
  std::filesystem::remove_all(out);
  try {
    (void)trajbench::MergeResultFolders(out, {Scratch() / "a", Scratch() / "b"}, allow_incomplete);
  } catch (const trajbench::InputError&) {
  }
  return 0;
}
