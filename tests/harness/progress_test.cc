#include "trajbench/harness/detail/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace trajbench {
namespace {

std::string Contents(std::FILE* file) {
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text += static_cast<char>(c);
  return text;
}

// The runner's workers call Advance() at once from several threads (`make tsan` runs this).
TEST(Progress, CountsEveryTrialAdvancedFromManyThreads) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    ProgressDisplay progress(410, 10, out, true);
    std::vector<std::thread> workers;
    for (int w = 0; w < 4; ++w) {
      workers.emplace_back([&] {
        for (int i = 0; i < 100; ++i) progress.Advance();
      });
    }
    for (auto& worker : workers) worker.join();
    progress.Finish();
  }
  const std::string text = Contents(out);
  // Not a terminal: the final line only (the 5 s interval never passed).
  EXPECT_EQ(text.rfind("progress: 410/410 trials (100%), elapsed 0:00, eta -\n", 0), 0u) << text;
  std::fclose(out);
}

TEST(Progress, PrintsNothingWhenDisabled) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  ProgressDisplay progress(3, 0, out, false);
  progress.Advance();
  progress.Finish();
  EXPECT_EQ(Contents(out), "");
  std::fclose(out);
}

}  // namespace
}  // namespace trajbench
