find_package(benchmark REQUIRED)
trajbench_program(trajbench_bench
                  SOURCES core_bench.cc algorithms_bench.cc delta_bench.cc pagmo_bench.cc
                  LINK trajbench::harness benchmark::benchmark
                       Pagmo::pagmo)  # pagmo_bench.cc runs pagmo alone

# The fixed workload of the instruction-count gate (scripts/instruction_gate.sh): one section
# per invocation, counted by callgrind. No Google Benchmark: it must do the same work each time.
trajbench_program(trajbench_workload SOURCES instruction_workload.cc LINK trajbench::harness)
if(TRAJBENCH_BUILD_TESTS)
  add_test(NAME instruction_gate
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/instruction_gate_test.sh
                   ${PROJECT_SOURCE_DIR}/scripts/instruction_gate.sh
                   $<TARGET_FILE:trajbench_workload>)
endif()

# The minimal ask/tell client that bench/python_overhead.py uses to measure the protocol's cost.
trajbench_program(trajbench_external_client SOURCES external_client.cc)
# The full delta3d reference solve (docs/references.md), run by hand: trajbench_reference3d [TIME_LIMIT_S].
trajbench_program(trajbench_reference3d SOURCES reference3d.cc LINK trajbench::reference)
# The scale-out schedules (dynamic MPI, static shards) simulated on a result folder's trial
# times, run by hand: trajbench_schedule_sim DIR [--repeat R] [RANKS...] (docs/scale-out.md).
trajbench_program(trajbench_schedule_sim SOURCES schedule_sim.cc LINK trajbench::harness)

# Every program here on the command line: --help, a missing or bad argument (exit 2, a message).
if(TRAJBENCH_BUILD_TESTS)
  add_test(NAME bench_args
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/apps/bench_args_test.sh
                   $<TARGET_FILE_DIR:trajbench_bench> ${PROJECT_SOURCE_DIR}/experiments/baselines/paper-quick)
endif()
