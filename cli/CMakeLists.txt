# The stock command line as a library (trajbench::cli, RunCli in trajbench/cli/cli.h), so that a
# user's own main gets every command; apps/trajbench is its main over the built-ins.

# The plotting script travels inside the library (src/figures.h), so that an installed
# trajbench needs no source tree. Editing the script re-runs CMake, which regenerates the source.
set(figures_script ${CMAKE_CURRENT_SOURCE_DIR}/src/make_figures.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${figures_script}
                                                                src/figures_script.cc.in)
file(READ ${figures_script} script)
if(script MATCHES "\\)trajbench_script\"")
  message(FATAL_ERROR "${figures_script} holds the raw string's delimiter")
endif()
file(READ src/figures_script.cc.in template)
string(REPLACE "@SCRIPT@" "${script}" generated "${template}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc.new "${generated}")
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc.new
     ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc ONLY_IF_DIFFERENT)

trajbench_library(cli
  SOURCES src/archive.cc src/cli.cc src/compare.cc src/eval.cc src/export.cc src/export_ioh.cc src/figures.cc
          src/interrupt.cc src/list.cc src/merge.cc src/plugin_loader.cc src/reference.cc src/report.cc
          src/reproduce.cc src/robot.cc src/run.cc src/sha256.cc
          ${CMAKE_CURRENT_BINARY_DIR}/figures_script.cc
  DEPENDS trajbench::harness trajbench::reference trajbench::results CLI11::CLI11 ${CMAKE_DL_LIBS})
target_include_directories(trajbench_cli PRIVATE src)
# Plugins take trajbench's symbols from the program that loads them (docs/adding-an-algorithm.md,
# Plugins): every executable that links the CLI exports its symbols to the libraries it dlopens.
target_link_options(trajbench_cli INTERFACE
                    "$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-rdynamic>")

# What a plugin compiles against: trajbench's headers and the header libraries they include,
# but none of trajbench's archives (their code is in the program; a second copy in the plugin
# would have its own statics).
add_library(trajbench_plugin_api INTERFACE)
add_library(trajbench::plugin_api ALIAS trajbench_plugin_api)
set_target_properties(trajbench_plugin_api PROPERTIES EXPORT_NAME plugin_api)
foreach(folder core problems algorithms harness results cli)
  target_include_directories(trajbench_plugin_api INTERFACE
                             $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/${folder}/include>)
endforeach()
target_include_directories(trajbench_plugin_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/core/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(trajbench_plugin_api INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json
                                                     fmt::fmt)
target_compile_features(trajbench_plugin_api INTERFACE cxx_std_20)
install(TARGETS trajbench_plugin_api EXPORT trajbenchTargets)
