find_package(benchmark REQUIRED)
add_executable(trajbench_bench core_bench.cc algorithms_bench.cc delta_bench.cc pagmo_bench.cc)
target_link_libraries(trajbench_bench PRIVATE trajbench::harness benchmark::benchmark
                                              Pagmo::pagmo)  # pagmo_bench.cc runs pagmo alone
trajbench_warnings(trajbench_bench)

# The fixed workload of the instruction-count gate (scripts/instruction_gate.sh): one section
# per invocation, counted by callgrind. No Google Benchmark: it must do the same work each time.
add_executable(trajbench_workload instruction_workload.cc)
target_link_libraries(trajbench_workload PRIVATE trajbench::harness)
trajbench_warnings(trajbench_workload)
if(TRAJBENCH_BUILD_TESTS)
  add_test(NAME instruction_gate
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/instruction_gate_test.sh
                   ${PROJECT_SOURCE_DIR}/scripts/instruction_gate.sh
                   $<TARGET_FILE:trajbench_workload>)
endif()

# The minimal ask/tell client that bench/python_overhead.py uses to measure the protocol's cost.
add_executable(trajbench_external_client external_client.cc)
trajbench_warnings(trajbench_external_client)
# The full delta3d reference solve (issue #10), run by hand: trajbench_reference3d [TIME_LIMIT_S].
add_executable(trajbench_reference3d reference3d.cc)
target_link_libraries(trajbench_reference3d PRIVATE trajbench::reference)
trajbench_warnings(trajbench_reference3d)
# The scale-out schedules (dynamic MPI, static shards) simulated on a result folder's trial
# times, run by hand: trajbench_schedule_sim DIR [--repeat R] [RANKS...] (README, Scale-out).
add_executable(trajbench_schedule_sim schedule_sim.cc)
target_link_libraries(trajbench_schedule_sim PRIVATE trajbench::harness)
trajbench_warnings(trajbench_schedule_sim)

# Every program here on the command line: --help, a missing or bad argument (exit 2, a message).
if(TRAJBENCH_BUILD_TESTS)
  add_test(NAME bench_args
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/apps/bench_args_test.sh
                   $<TARGET_FILE_DIR:trajbench_bench> ${PROJECT_SOURCE_DIR}/experiments/baselines/paper-quick)
endif()
