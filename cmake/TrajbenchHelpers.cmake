# trajbench_library(NAME SOURCES... [DEPENDS targets...] [EXPORT set])
# One static library per top-level folder: trajbench_NAME, aliased trajbench::NAME, with its
# public headers in NAME/include/trajbench/NAME/, installed and exported (into trajbenchTargets
# unless EXPORT names another set).
function(trajbench_library name)
  cmake_parse_arguments(ARG "" "EXPORT" "SOURCES;DEPENDS" ${ARGN})
  if(NOT ARG_EXPORT)
    set(ARG_EXPORT trajbenchTargets)
  endif()
  set(target trajbench_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(trajbench::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME trajbench_${name}
                                             POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  trajbench_warnings(${target})
  install(TARGETS ${target} EXPORT ${ARG_EXPORT}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

function(trajbench_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wno-unknown-pragmas
                                           -Wno-missing-field-initializers)
endfunction()
