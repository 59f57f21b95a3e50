#pragma once

// Helpers shared by the test files (header-only; tests include it as
// "tests/support/test_support.h").

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>

#include "trajbench/core/error.h"

namespace trajbench::test_support {

// An enum's text form as the files and the output spell it: ToString(value) is each value's
// name, and `from_string(name)` (when given) reads the value back.
template <typename Enum, typename FromString = std::nullptr_t>
void ExpectNames(std::initializer_list<std::pair<Enum, const char*>> names,
                 FromString from_string = nullptr) {
  for (const auto& [value, name] : names) {
    EXPECT_EQ(ToString(value), name);
    if constexpr (!std::is_null_pointer_v<FromString>) {
      EXPECT_EQ(from_string(name), value) << name;  // (braces: EXPECT_EQ is an if-else)
    }
  }
}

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
