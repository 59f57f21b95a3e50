add_executable(trajbench trajbench/main.cc trajbench/compare.cc trajbench/eval.cc
                         trajbench/export.cc trajbench/export_ioh.cc trajbench/interrupt.cc
                         trajbench/list.cc trajbench/report.cc trajbench/reproduce.cc
                         trajbench/robot.cc trajbench/run.cc)
target_link_libraries(trajbench PRIVATE trajbench::harness trajbench::results CLI11::CLI11)
trajbench_warnings(trajbench)
install(TARGETS trajbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
