#include "trajbench/harness/detail/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <string>

namespace trajbench {
namespace {

std::string Clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace

ProgressDisplay::ProgressDisplay(int total, int already_done, std::FILE* out, bool enabled)
    : total_(total),
      done_(already_done),
      done_at_start_(already_done),
      out_(out),
      enabled_(enabled && out != nullptr),
      terminal_(out != nullptr && isatty(fileno(out))),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressDisplay::Advance() {
  std::lock_guard lock(mutex_);
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  // A terminal redraws ten times a second at most; a log gets a line every 5 s.
  const auto interval = terminal_ ? std::chrono::milliseconds(100) : std::chrono::seconds(5);
  if (now - last_print_ >= interval) Print(false);
}

void ProgressDisplay::SetNote(std::string note) {
  std::lock_guard lock(mutex_);
  note_ = std::move(note);
}

void ProgressDisplay::Finish() {
  std::lock_guard lock(mutex_);
  if (enabled_ && terminal_ && last_printed_ == done_) {
    fmt::print(out_, "\n");  // the bar already shows the final count
    std::fflush(out_);
    return;
  }
  Print(true);
}

void ProgressDisplay::Print(bool final_line) {
  if (!enabled_) return;
  last_print_ = std::chrono::steady_clock::now();
  last_printed_ = done_;
  const double elapsed = std::chrono::duration<double>(last_print_ - start_).count();
  const int ran = done_ - done_at_start_;
  const std::string eta =
      ran > 0 && done_ < total_ ? Clock(elapsed / ran * (total_ - done_)) : std::string("-");
  const int percent = total_ > 0 ? 100 * done_ / total_ : 100;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = kWidth * percent / 100;
    fmt::print(out_, "\r{:>5}/{} trials [{}{}] {:>3}%  elapsed {}  eta {} {}", done_, total_,
               std::string(filled, '#'), std::string(kWidth - filled, '.'), percent, Clock(elapsed),
               eta, note_.empty() ? "" : note_ + " ");
    if (final_line) fmt::print(out_, "\n");
  } else {
    fmt::print(out_, "progress: {}/{} trials ({}%), elapsed {}, eta {}{}\n", done_, total_, percent,
               Clock(elapsed), eta, note_.empty() ? "" : ", " + note_);
  }
  std::fflush(out_);
}

}  // namespace trajbench
