find_package(benchmark REQUIRED)
add_executable(trajbench_bench core_bench.cc algorithms_bench.cc delta_bench.cc)
target_link_libraries(trajbench_bench PRIVATE trajbench::harness benchmark::benchmark)
trajbench_warnings(trajbench_bench)
