#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace trajbench {

// Trials done, total, elapsed and ETA: a bar redrawn in place on a terminal, a plain line every
// few seconds otherwise (CI logs). Thread-safe.
class ProgressDisplay {
 public:
  ProgressDisplay(int total, int already_done, std::FILE* out, bool enabled);
  void Advance();  // one more trial finished
  void Finish();   // the last line
  // Shown after the counts from the next line on ("3/4 ranks busy" under mpirun).
  void SetNote(std::string note);

 private:
  void Print(bool final_line);

  std::mutex mutex_;
  int total_, done_, done_at_start_;
  int last_printed_ = -1;  // trials done at the last line printed
  std::string note_;
  std::FILE* out_;
  bool enabled_, terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace trajbench
