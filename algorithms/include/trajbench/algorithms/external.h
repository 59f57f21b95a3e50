#pragma once

#include <string>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"

namespace trajbench {

struct ExternalOptions {
  std::string command;    // run by /bin/sh -c; its stdin and stdout speak the protocol
  double timeout = 30.0;  // seconds: the longest wait for one message of the client

  void Bind(OptionList& list) {
    list.Add("command", &command,
             "the client program, run by /bin/sh -c (algorithms/EXTERNAL.md: ask/tell over "
             "newline-delimited JSON)");
    list.Add("timeout", &timeout, "seconds to wait for each message from the client",
             Rule::Between(0.001, 86400));
    list.AddCheck([this]() -> std::optional<std::string> {
      if (command.empty())
        return std::string("command = \"\": must name the client program to run");
      return std::nullopt;
    });
  }
};

// An algorithm in another process, in any language: trajbench starts `command`, sends a
// hello (dimension, bounds, budget, seed), then answers each `ask` (a batch of points) with
// their values, evaluated through the run's Evaluator, until the client says `done` or the
// budget is spent. The protocol, with its JSON schema, is algorithms/EXTERNAL.md.
// A client that exits early, stays silent past `timeout`, writes anything but a valid message,
// or asks for more points than the budget has left ends the run as failed, with the reason;
// the process (and its process group) is always reaped, its pipes closed.
class ExternalAlgorithm final : public Algorithm {
 public:
  explicit ExternalAlgorithm(const ExternalOptions& options) : options_(options) {}
  std::string_view name() const override { return "external"; }

 protected:
  Termination Search(SearchContext& context) override;

 private:
  ExternalOptions options_;
};

// Registers `external`. Not part of RegisterBuiltinAlgorithms, whose conformance suite runs
// each algorithm with no options: this one needs a client program. The harness's built-in
// registries include it.
void RegisterExternalAlgorithm(AlgorithmRegistry& registry);

}  // namespace trajbench
