#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace trajbench::cli {

// SHA-256 (FIPS 180-4) as 64 lowercase hex digits, the same as `sha256sum` prints.
std::string Sha256Hex(std::string_view bytes);
// Of a file's contents; IoError naming the path if it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace trajbench::cli
