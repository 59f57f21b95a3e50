#include "trajbench/algorithms/external.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <string>

#include "trajbench/algorithms/staged.h"
#include "trajbench/core/error.h"
#include "trajbench/harness/runner.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

const std::string kClients = TRAJBENCH_TEST_SOURCE_DIR "/algorithms/";

std::string PythonClient(const std::string& arguments) {
  return "python3 " + kClients + "external_client.py " + arguments;
}
std::string AwkClient(int batch) {
  return "sh " + kClients + "external_client.sh " + std::to_string(batch);
}

RunResult RunClient(const std::string& command, std::int64_t budget, std::uint64_t seed = 7,
                    double timeout = 30.0, int dimension = 3) {
  TestFunctionProblem sphere(TestFunction::kSphere, dimension);
  ExternalAlgorithm algorithm({.command = command, .timeout = timeout});
  Rng rng(seed);
  return algorithm.Run(sphere, {.budget = budget}, rng);
}

bool HasPython() { return std::system("python3 -c pass >/dev/null 2>&1") == 0; }

// No child of the test process is left unreaped (no zombie) once a run is over.
void ExpectNoChildren() {
  int status = 0;
  errno = 0;
  EXPECT_EQ(::waitpid(-1, &status, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(External, AwkClientSpendsTheExactBudgetAndRepeatsForASeed) {
  for (std::int64_t budget : {1, 25, 100}) {
    const RunResult result = RunClient(AwkClient(10), budget);
    EXPECT_EQ(result.termination, Termination::kBudgetExhausted) << result.message;
    EXPECT_EQ(result.evaluations, budget);
  }
  const RunResult a = RunClient(AwkClient(10), 500, 7);
  const RunResult b = RunClient(AwkClient(10), 500, 7);
  EXPECT_EQ(a.best_point, b.best_point);
  EXPECT_EQ(a.best_value, b.best_value);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_NE(a.best_value, RunClient(AwkClient(10), 500, 8).best_value);
  TestFunctionProblem sphere(TestFunction::kSphere, 3);
  EXPECT_TRUE(sphere.bounds().Contains(a.best_point));
  EXPECT_EQ(sphere.Evaluate(a.best_point), a.best_value);  // %.17g reads back exactly
  ExpectNoChildren();
}

TEST(External, PythonClientSpendsTheExactBudgetAndRepeatsForASeed) {
  if (!HasPython()) GTEST_SKIP() << "no python3 on PATH";
  const RunResult a = RunClient(PythonClient("16"), 1000);
  EXPECT_EQ(a.termination, Termination::kBudgetExhausted) << a.message;
  EXPECT_EQ(a.evaluations, 1000);
  const RunResult b = RunClient(PythonClient("16"), 1000);
  EXPECT_EQ(a.best_point, b.best_point);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_LT(a.best_value, 3.0);  // 1000 uniform points of the 3-D sphere on [-5.12, 5.12]
  ExpectNoChildren();
}

TEST(External, DoneEndsTheRunWithTheEvaluationsUsed) {
  if (!HasPython()) GTEST_SKIP() << "no python3 on PATH";
  const RunResult result = RunClient(PythonClient("12 done"), 1000);
  EXPECT_EQ(result.termination, Termination::kIterationLimit) << result.message;
  EXPECT_EQ(result.evaluations, 12);
  EXPECT_TRUE(result.message.empty());
}

TEST(External, MisbehavingClientsFailTheRunWithTheReason) {
  if (!HasPython()) GTEST_SKIP() << "no python3 on PATH";
  struct Case {
    std::string command;
    std::string reason;
  };
  const Case cases[] = {
      {PythonClient("10 crash"), "exited with status 3"},
      {PythonClient("10 garbage"), "message 1 is not JSON"},
      {PythonClient("10 overask"), "asks for 101 points with 100 evaluations of the budget left"},
      {PythonClient("10 outside"), "coordinate 0 = 6.12"},
      {"echo '{\"type\":\"tell\"}'", "has type \"tell\"; expected \"ask\" or \"done\""},
      {"echo '{\"type\":\"ask\",\"points\":[[1,2]]}'", "point 0 is not an array of 3 numbers"},
      {"kill -9 $$", "killed by signal 9"},
      {"exit 0", "exited with status 0"},
      {"/no/such/client", "exited with status 127"},
      // Closes its stdin, then asks: the reply hits a closed pipe (SIGPIPE must not kill us).
      {"exec </dev/null; sleep 0.2; echo '{\"type\":\"ask\",\"points\":[[0,0,0]]}'; sleep 5",
       "closed its stdin"},
  };
  for (const Case& c : cases) {
    const RunResult result = RunClient(c.command, 100);
    EXPECT_EQ(result.termination, Termination::kFailed) << c.command;
    EXPECT_NE(result.message.find(c.reason), std::string::npos)
        << c.command << ": " << result.message;
    EXPECT_EQ(result.message.rfind("external client: ", 0), 0u) << result.message;
  }
  ExpectNoChildren();
}

TEST(External, AHangingClientIsKilledAtTheTimeout) {
  if (!HasPython()) GTEST_SKIP() << "no python3 on PATH";
  const auto start = std::chrono::steady_clock::now();
  const RunResult result = RunClient(PythonClient("10 hang"), 100, 7, 0.3);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.termination, Termination::kFailed);
  EXPECT_NE(result.message.find("no reply within the timeout of 0.3 s"), std::string::npos)
      << result.message;
  EXPECT_LT(seconds, 10.0);  // 0.3 s, then the 2 s grace before SIGKILL (a loaded machine)
  ExpectNoChildren();
}

TEST(External, RunsInsideStagedRefinementOnEachStageBox) {
  TestFunctionProblem sphere(TestFunction::kSphere, 3);
  auto staged = MakeStaged(
      std::make_unique<ExternalAlgorithm>(ExternalOptions{.command = AwkClient(20), .timeout = 30}),
      StagedOptions{.stages = 3, .shrink = 10});
  Rng rng(3);
  const RunResult result = staged->Run(sphere, {.budget = 900}, rng);
  EXPECT_EQ(result.evaluations, 900) << result.message;
  EXPECT_NE(result.termination, Termination::kFailed) << result.message;
  ExpectNoChildren();
}

TEST(External, RefusesAMissingCommandAndBadTimeoutByName) {
  AlgorithmRegistry registry("algorithm");
  RegisterExternalAlgorithm(registry);
  try {
    registry.Create("external");
    FAIL() << "no command accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "external: command = \"\": must name the client program to run");
  }
  EXPECT_THROW(registry.Create("external", {{"command", "true"}, {"timeout", 0}}), InputError);
  EXPECT_NO_THROW(registry.Create("external", {{"command", "true"}}));
}

TEST(External, AFailedTrialIsRecordedAndTheExperimentGoesOn) {
  ExperimentSpec spec;
  spec.trials = 2;
  spec.budget = 50;
  spec.problems = {ProblemSpec{.name = "sphere"}};
  spec.algorithms = {
      AlgorithmSpec{.name = "external", .label = "awk", .options = {{"command", AwkClient(10)}}},
      AlgorithmSpec{.name = "external", .label = "broken", .options = {{"command", "exit 4"}}}};
  const auto records = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(records.size(), 4u);
  for (const auto& record : records) {
    if (record.algorithm == "awk") {
      EXPECT_EQ(record.result.termination, Termination::kBudgetExhausted);
      EXPECT_EQ(record.result.evaluations, 50);
    } else {
      EXPECT_EQ(record.result.termination, Termination::kFailed);
      EXPECT_NE(record.result.message.find("exited with status 4"), std::string::npos)
          << record.result.message;
    }
  }
}

}  // namespace
}  // namespace trajbench
