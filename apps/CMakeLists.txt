# The plotting script travels inside the binary (figures.h), so that an installed trajbench
# needs no source tree. Editing the script re-runs CMake, which regenerates the source.
set(figures_script ${PROJECT_SOURCE_DIR}/scripts/plots/make_figures.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${figures_script}
                                                                trajbench/figures_script.cc.in)
file(READ ${figures_script} script)
if(script MATCHES "\\)trajbench_script\"")
  message(FATAL_ERROR "${figures_script} holds the raw string's delimiter")
endif()
file(READ trajbench/figures_script.cc.in template)
string(REPLACE "@SCRIPT@" "${script}" generated "${template}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc.new "${generated}")
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc.new
     ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc ONLY_IF_DIFFERENT)

add_executable(trajbench trajbench/main.cc trajbench/compare.cc trajbench/eval.cc trajbench/export.cc
                         trajbench/export_ioh.cc trajbench/figures.cc trajbench/interrupt.cc
                         trajbench/list.cc trajbench/merge.cc trajbench/reference.cc trajbench/report.cc trajbench/reproduce.cc
                         trajbench/robot.cc trajbench/run.cc
                         ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc)
target_include_directories(trajbench PRIVATE trajbench)
target_link_libraries(trajbench PRIVATE trajbench::harness trajbench::reference trajbench::results
                                        CLI11::CLI11)
trajbench_warnings(trajbench)
install(TARGETS trajbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
