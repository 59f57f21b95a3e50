// A plugin whose algorithm misbehaves on purpose, one way per value of its option `how`, for the
// tests of contained trials (tests/apps/contain_test.sh). It samples the box uniformly for
// `after` evaluations, then does what `how` says.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "trajbench/cli/plugin.h"
#include "trajbench/core/registry.h"

namespace {

struct MisbehaveOptions {
  std::string how = "nothing";
  int after = 5;

  void Bind(trajbench::OptionList& list) {
    list.Add("how", &how,
             "segfault, abort, throw42, exit0, stack (overflow), loop (endless), dimension "
             "(a 1-element point), outside (a point outside the box), nan (a NaN coordinate) "
             "or nothing (behave)",
             trajbench::Rule::OneOf({"segfault", "abort", "throw42", "exit0", "stack", "loop",
                                     "dimension", "outside", "nan", "nothing"}));
    list.Add("after", &after, "good evaluations before misbehaving",
             trajbench::Rule::Between(0, 1e6));
  }
};

// Deep enough to overflow any stack; the volatile buffer keeps the frames from being folded.
int Recurse(int depth) {
  volatile char frame[4096];
  frame[0] = static_cast<char>(depth);
  return Recurse(depth + 1) + frame[0];
}

class Misbehave : public trajbench::Algorithm {
 public:
  explicit Misbehave(const MisbehaveOptions& options) : options_(options) {}
  std::string_view name() const override { return "misbehave"; }

 protected:
  trajbench::Termination Search(trajbench::SearchContext& context) override {
    const auto& bounds = context.bounds;
    std::vector<double> x(bounds.dimension());
    for (int n = 0; n < options_.after; ++n) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = context.rng.Uniform(bounds.lower[i], bounds.upper[i]);
      }
      context.evaluator.Evaluate(x);
    }
    const std::string& how = options_.how;
    if (how == "segfault") {
      volatile int* nowhere = nullptr;
      *nowhere = 1;
    } else if (how == "abort") {
      std::abort();
    } else if (how == "throw42") {
      throw 42;
    } else if (how == "exit0") {
      std::exit(0);
    } else if (how == "stack") {
      volatile int sink = Recurse(0);
      (void)sink;
    } else if (how == "loop") {
      for (;;) {
        asm volatile("" ::: "memory");  // a side effect: an empty endless loop would be UB
      }
    } else if (how == "dimension") {
      const std::vector<double> short_point(1, 0.0);
      context.evaluator.Evaluate(short_point);
    } else if (how == "outside") {
      x.assign(x.size(), 1e9);
      context.evaluator.Evaluate(x);
    } else if (how == "nan") {
      x[0] = std::numeric_limits<double>::quiet_NaN();
      context.evaluator.Evaluate(x);
    }
    return trajbench::Termination::kIterationLimit;
  }

 private:
  MisbehaveOptions options_;
};

// Whether this process is a trial worker (`trajbench ... trial-worker`): its command line.
bool InTrialWorker() {
  std::FILE* file = std::fopen("/proc/self/cmdline", "rb");
  if (!file) return false;
  std::string text(1 << 16, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), file));
  std::fclose(file);
  return text.find(std::string("trial-worker\0", 13)) != std::string::npos;
}

void Register(trajbench::Registries& registries) {
  // A plugin whose start-up hangs in the worker alone (the runner loads it too, and must get
  // as far as starting the worker).
  if (std::getenv("MISBEHAVE_HANG_IN_WORKER") && InTrialWorker()) {
    for (;;) pause();
  }
  registries.algorithms.Add(trajbench::MakeEntry<trajbench::Algorithm, MisbehaveOptions>(
      "misbehave", "misbehaves on purpose (tests of contained trials)",
      [](const MisbehaveOptions& options) { return std::make_unique<Misbehave>(options); }));
}

}  // namespace

TRAJBENCH_PLUGIN("test-misbehave", Register)
