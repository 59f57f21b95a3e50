#pragma once

// Helpers shared by the test files (header-only; tests include it as
// "tests/support/test_support.h").

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "trajbench/core/error.h"

namespace trajbench::test_support {

// The message of the InputError that `action` throws; "" when it throws none.
inline std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A scratch folder named after the test (and the process, so that parallel ctest runs never
// share one), removed at construction and at the end of the test. `create` makes it at once;
// otherwise only the path is reserved (for code that must create it, or refuse to).
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(bool create = false) {
    static int count = 0;
    path = std::filesystem::temp_directory_path() /
           ("trajbench_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(count++));
    std::filesystem::remove_all(path);
    if (create) std::filesystem::create_directories(path);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() { std::filesystem::remove_all(path); }
};

}  // namespace trajbench::test_support
