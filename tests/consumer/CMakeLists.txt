# A user's own project: adds a problem and an algorithm out of tree, against the installed
# trajbench package, and runs one trial.
cmake_minimum_required(VERSION 3.25)
project(trajbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(trajbench REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE trajbench::harness)

# Every installed header compiles on its own terms (none includes a header that is not
# installed), each through its own translation unit of this one library.
get_target_property(include_dirs trajbench::core INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/trajbench/*.h)
list(LENGTH headers header_count)
if(header_count EQUAL 0)
  message(FATAL_ERROR "no trajbench headers under ${include_dir}")
endif()
set(sources "")
foreach(header ${headers})
  string(MAKE_C_IDENTIFIER ${header} name)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cc "#include \"${header}\"\n")
  list(APPEND sources ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cc)
endforeach()
add_library(installed_headers OBJECT ${sources})
target_link_libraries(installed_headers PRIVATE trajbench::harness trajbench::reference)
