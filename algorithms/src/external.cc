#include "trajbench/algorithms/external.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "trajbench/core/detail/child_process.h"

namespace trajbench {
namespace {

using Clock = std::chrono::steady_clock;

// The protocol's version, sent in the hello (algorithms/EXTERNAL.md).
constexpr int kProtocolVersion = 1;
// A client line longer than this is garbage, not a batch (1e6 points of 6 numbers fit).
constexpr std::size_t kMaxLineBytes = std::size_t{256} << 20;
// How long a client may take to exit after its stdin closes before it is killed.
constexpr auto kExitGrace = std::chrono::milliseconds(2000);
// How often a wait for the client looks at the run's stop flag.
constexpr std::chrono::milliseconds kStopPoll{20};

// The failure of one run, with the reason that goes into the trial record.
struct ProtocolError : std::runtime_error {
  explicit ProtocolError(const std::string& message)
      : std::runtime_error("external client: " + message) {}
};

// One client process with pipes to its stdin and from its stdout. The destructor closes the
// pipes, gives the client a moment to exit, kills its process group if it does not, and always
// reaps it: no zombie, no stray descendant.
class ClientProcess {
 public:
  explicit ClientProcess(const std::string& command) : command_(command), reader_(kMaxLineBytes) {
    int to_child[2];
    int from_child[2];
    if (::pipe2(to_child, O_CLOEXEC) != 0) throw ProtocolError(SystemError("pipe"));
    if (::pipe2(from_child, O_CLOEXEC) != 0) {
      ::close(to_child[0]);
      ::close(to_child[1]);
      throw ProtocolError(SystemError("pipe"));
    }
    // In a process group of its own, so that the shell's descendants are killed with it; killed
    // with the thread that started it, so that a trial worker killed for its time limit or an
    // interrupt takes its client along (detail::ChildGroup).
    const bool started = child_.Start([&] {
      ::dup2(to_child[0], STDIN_FILENO);
      ::dup2(from_child[1], STDOUT_FILENO);
      ::signal(SIGPIPE, SIG_DFL);
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    });
    if (!started) {
      for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) ::close(fd);
      throw ProtocolError(SystemError("fork"));
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    write_fd_ = to_child[1];
    read_fd_ = from_child[0];
  }

  // Unwinding (an interrupt, a protocol error): the client is killed at once, without the
  // grace a finished client gets to exit.
  ~ClientProcess() {
    Finish(std::uncaught_exceptions() > 0 ? std::chrono::milliseconds(0) : kExitGrace);
  }
  ClientProcess(const ClientProcess&) = delete;
  ClientProcess& operator=(const ClientProcess&) = delete;

  // Writes one line. SIGPIPE is blocked for the write and any pending one consumed, so a
  // client that has gone away is an error here, never a signal that kills trajbench.
  void Send(const std::string& line) {
    sigset_t pipe_set;
    sigset_t old_set;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
    const char* data = line.data();
    std::size_t left = line.size();
    int error = 0;
    while (left > 0) {
      const ssize_t written = ::write(write_fd_, data, left);
      if (written < 0 && errno == EINTR) continue;
      if (written < 0) {
        error = errno;
        break;
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
    if (error == EPIPE) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
    if (error != 0) {
      throw ProtocolError(error == EPIPE ? ExitDescription("closed its stdin")
                                         : SystemError("write to the client"));
    }
  }

  // Reads one line (without its newline), waiting at most `timeout` seconds in all; throws
  // StopRequested as soon as `evaluator`'s stop flag is set (an interrupted trial is never
  // recorded, so it must not wait out the client's timeout and fail).
  std::string ReceiveLine(double timeout, const Evaluator& evaluator) {
    using Status = detail::LineReader::Status;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout));
    std::string line;
    Status status = Status::kClosed;
    try {
      status = reader_.Read(
          read_fd_, line, deadline, [&] { return evaluator.stop_requested(); }, kStopPoll);
    } catch (const std::system_error& e) {
      throw ProtocolError(fmt::format("{} (from the client)", e.what()));
    }
    switch (status) {
      case Status::kLine:
        break;
      case Status::kStopped:
        throw StopRequested{};
      case Status::kTimedOut:
        throw ProtocolError(fmt::format("no reply within the timeout of {} s", timeout));
      case Status::kTooLong:
        throw ProtocolError(fmt::format("a line longer than {} bytes", kMaxLineBytes));
      case Status::kClosed:
        throw ProtocolError(ExitDescription(reader_.holds_partial_line()
                                                ? "closed its stdout inside a line"
                                                : "closed its stdout"));
    }
    return line;
  }

  // Closes the pipes and reaps the client (killing its group after the grace period).
  void Finish(std::chrono::milliseconds grace = kExitGrace) {
    if (write_fd_ >= 0) ::close(write_fd_);
    if (read_fd_ >= 0) ::close(read_fd_);
    write_fd_ = read_fd_ = -1;
    if (!child_.started()) return;
    child_.WaitReaped(grace);
    child_.KillAndReap();
  }

 private:
  // "exited with status 3 (it closed its stdout)"; waits briefly for the exit to show.
  std::string ExitDescription(const std::string& what) {
    if (!child_.WaitReaped(std::chrono::milliseconds(200))) {
      return fmt::format("{} before the run ended", what);
    }
    const int status = child_.status();
    if (WIFSIGNALED(status)) {
      return fmt::format("{} and was killed by signal {} ({})", what, WTERMSIG(status),
                         strsignal(WTERMSIG(status)));
    }
    if (WEXITSTATUS(status) == 127 || WEXITSTATUS(status) == 126) {
      // The shell's codes for a command it could not find or not execute.
      return fmt::format("{} and exited with status {} before the run ended: /bin/sh could not "
                         "{} the command \"{}\"",
                         what, WEXITSTATUS(status),
                         WEXITSTATUS(status) == 127 ? "find" : "execute", command_);
    }
    return fmt::format("{} and exited with status {} before the run ended", what,
                       WEXITSTATUS(status));
  }

  static std::string SystemError(const std::string& what) {
    return fmt::format("{}: {}", what, std::strerror(errno));
  }

  std::string command_;
  detail::ChildGroup child_;
  detail::LineReader reader_;
  int write_fd_ = -1;
  int read_fd_ = -1;
};

nlohmann::json ParseMessage(const std::string& line, std::int64_t number) {
  nlohmann::json message;
  try {
    message = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string shown = line.size() > 80 ? line.substr(0, 80) + "..." : line;
    throw ProtocolError(
        fmt::format("message {} is not JSON ({}): \"{}\"", number, e.what(), shown));
  }
  if (!message.is_object() || !message.contains("type") || !message["type"].is_string()) {
    throw ProtocolError(fmt::format("message {} has no \"type\" string", number));
  }
  return message;
}

// Reads an ask's "points" from a parsed message into `coordinates` (point after point),
// naming what is malformed.
void ReadPoints(const nlohmann::json& message, std::int64_t number, int dimension,
                std::vector<double>& coordinates) {
  const auto found = message.find("points");
  if (found == message.end() || !found->is_array() || found->empty()) {
    throw ProtocolError(
        fmt::format("message {}: an ask needs \"points\", a non-empty array", number));
  }
  coordinates.clear();
  for (std::size_t j = 0; j < found->size(); ++j) {
    const auto& point = (*found)[j];
    if (!point.is_array() || static_cast<int>(point.size()) != dimension) {
      throw ProtocolError(
          fmt::format("message {}: point {} is not an array of {} numbers", number, j, dimension));
    }
    for (int i = 0; i < dimension; ++i) {
      if (!point[i].is_number()) {
        throw ProtocolError(
            fmt::format("message {}: point {} coordinate {} is not a number", number, j, i));
      }
      coordinates.push_back(point[i].get<double>());
    }
  }
}

// Reads the usual ask line, {"type":"ask","points":[[...],...]} with any JSON whitespace,
// straight into `coordinates`, without building a JSON document (a batch of 100 points parses
// several times faster). False for any other form: the general parser then reads the line and
// names what is wrong.
bool ReadAskFast(std::string_view line, int dimension, std::vector<double>& coordinates) {
  std::size_t at = 0;
  const auto skip = [&] {
    while (at < line.size() &&
           (line[at] == ' ' || line[at] == '\t' || line[at] == '\r' || line[at] == '\n')) {
      ++at;
    }
  };
  const auto expect = [&](std::string_view token) {
    skip();
    if (line.substr(at, token.size()) != token) return false;
    at += token.size();
    return true;
  };
  coordinates.clear();
  if (!expect("{") || !expect("\"type\"") || !expect(":") || !expect("\"ask\"") || !expect(",") ||
      !expect("\"points\"") || !expect(":") || !expect("[")) {
    return false;
  }
  do {
    if (!expect("[")) return false;
    for (int i = 0; i < dimension; ++i) {
      if (i > 0 && !expect(",")) return false;
      skip();
      // JSON numbers only: from_chars alone would also take "inf" and "nan".
      if (at >= line.size() || !(line[at] == '-' || (line[at] >= '0' && line[at] <= '9'))) {
        return false;
      }
      double value = 0;
      const auto [end, error] = std::from_chars(line.data() + at, line.data() + line.size(), value);
      if (error != std::errc()) return false;
      at = static_cast<std::size_t>(end - line.data());
      coordinates.push_back(value);
    }
    if (!expect("]")) return false;
  } while (expect(","));
  if (!expect("]") || !expect("}")) return false;
  skip();
  return at == line.size();
}

// Checks the count against the budget left and every coordinate against the box.
void CheckPoints(const std::vector<double>& coordinates, std::int64_t number, const Bounds& bounds,
                 std::int64_t remaining) {
  const int dimension = bounds.dimension();
  const auto count = static_cast<std::int64_t>(coordinates.size()) / dimension;
  if (count > remaining) {
    throw ProtocolError(
        fmt::format("message {} asks for {} points with {} evaluations of the budget left", number,
                    count, remaining));
  }
  for (std::int64_t j = 0; j < count; ++j) {
    const std::span<const double> point(coordinates.data() + j * dimension,
                                        static_cast<std::size_t>(dimension));
    if (const auto breach = PointContractBreach(point, bounds)) {
      throw ProtocolError(fmt::format("message {}: point {} {}", number, j, *breach));
    }
  }
}

// Values as JSON numbers (shortest text that reads back to the same double); NaN and
// infinities, which JSON cannot hold, as null.
std::string ValuesMessage(const Eigen::VectorXd& values, std::int64_t remaining) {
  std::string text = R"({"type":"values","values":[)";
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    if (j > 0) text += ',';
    if (std::isfinite(values[j])) {
      fmt::format_to(std::back_inserter(text), "{}", values[j]);  // shortest round trip
    } else {
      text += "null";
    }
  }
  text += fmt::format(R"(],"remaining":{}}})", remaining);
  text += '\n';
  return text;
}

}  // namespace

Termination ExternalAlgorithm::Search(SearchContext& context) {
  Evaluator& evaluator = context.evaluator;
  const Bounds& bounds = context.bounds;
  // The client's seed: 32 bits, which every language reads exactly from JSON and every
  // generator accepts (numpy's RandomState needs < 2^32).
  const std::uint64_t seed = context.rng.NextU64() >> 32;
  nlohmann::json hello = {
      {"type", "hello"},
      {"protocol", kProtocolVersion},
      {"problem", evaluator.problem().name()},
      {"dimension", bounds.dimension()},
      {"lower", bounds.lower},
      {"upper", bounds.upper},
      {"budget", evaluator.remaining()},
      {"seed", seed},
  };
  if (!context.start_point.empty()) {
    hello["start"] = std::vector<double>(context.start_point.begin(), context.start_point.end());
  }

  ClientProcess client(options_.command);
  // A client that exits without reading the hello (`echo '{...}'`) may have written its
  // messages already, and what they say is the better reason: read them first; with nothing
  // written the read reports how the client ended.
  try {
    client.Send(hello.dump() + '\n');
  } catch (const ProtocolError&) {
  }
  const int dimension = bounds.dimension();
  std::vector<double> coordinates;
  Eigen::VectorXd values;
  for (std::int64_t number = 1;; ++number) {
    const std::string line = client.ReceiveLine(options_.timeout, evaluator);
    if (!ReadAskFast(line, dimension, coordinates)) {
      const nlohmann::json message = ParseMessage(line, number);
      const std::string& type = message["type"].get_ref<const std::string&>();
      if (type == "done") {
        client.Finish();
        return Termination::kIterationLimit;
      }
      if (type != "ask") {
        throw ProtocolError(
            fmt::format("message {} has type \"{}\"; expected \"ask\" or \"done\"", number, type));
      }
      ReadPoints(message, number, dimension, coordinates);
    }
    CheckPoints(coordinates, number, bounds, evaluator.remaining());
    const Eigen::Map<const Eigen::MatrixXd> points(
        coordinates.data(), dimension, static_cast<Eigen::Index>(coordinates.size()) / dimension);
    values.resize(points.cols());
    evaluator.EvaluateBatch(points, values);  // fits: CheckPoints checked the count
    client.Send(ValuesMessage(values, evaluator.remaining()));
    if (evaluator.remaining() == 0) {
      // The end of the budget: say so, and let the client go. It may have exited already.
      try {
        client.Send("{\"type\":\"stop\",\"reason\":\"budget_exhausted\"}\n");
      } catch (const ProtocolError&) {
      }
      client.Finish();
      return Termination::kBudgetExhausted;
    }
  }
}

void RegisterExternalAlgorithm(AlgorithmRegistry& registry) {
  registry.Add(MakeEntry<Algorithm, ExternalOptions>(
      "external",
      "an algorithm in another process: ask/tell over newline-delimited JSON on stdin/stdout "
      "(algorithms/EXTERNAL.md)",
      [](const ExternalOptions& options) { return std::make_unique<ExternalAlgorithm>(options); }));
}

}  // namespace trajbench
