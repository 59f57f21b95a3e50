add_executable(trajbench trajbench/main.cc)
target_link_libraries(trajbench PRIVATE trajbench::cli trajbench::mpi)
trajbench_warnings(trajbench)
install(TARGETS trajbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
