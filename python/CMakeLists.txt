# The Python package `trajbench`: the extension module _trajbench (pybind11) and the pure
# Python part (python/trajbench/), assembled in ${CMAKE_BINARY_DIR}/python/trajbench so that
# PYTHONPATH=build/release/python imports it from the build tree. Built for the interpreter
# that scripts/find_python.sh finds with numpy (Debian's /usr/bin/python3), unless
# -DPython_EXECUTABLE names another.
if(NOT Python_EXECUTABLE)
  execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/find_python.sh numpy
                  OUTPUT_VARIABLE found_python OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE found_python_status)
  if(NOT found_python_status EQUAL 0)
    message(STATUS "trajbench python: off: no Python interpreter with numpy (tried "
                   "/usr/bin/python3 and python3; install python3-numpy, or pass -DPython_EXECUTABLE)")
    set(TRAJBENCH_PYTHON_ENABLED OFF PARENT_SCOPE)
    return()
  endif()
  set(Python_EXECUTABLE ${found_python} CACHE FILEPATH "the interpreter of the Python package")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "trajbench python: off: needs pybind11 (pybind11-dev) and the Python headers for "
                 "${Python_EXECUTABLE} (python3-dev)")
  set(TRAJBENCH_PYTHON_ENABLED OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "trajbench python: on, for ${Python_EXECUTABLE} (${Python_VERSION})")
set(TRAJBENCH_PYTHON_ENABLED ON PARENT_SCOPE)
set(TRAJBENCH_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

set(package_dir ${CMAKE_BINARY_DIR}/python/trajbench)
# NO_EXTRAS: no link-time optimisation (it made the link take minutes on 2 cores).
pybind11_add_module(trajbench_python MODULE NO_EXTRAS src/module.cc)
target_link_libraries(trajbench_python PRIVATE trajbench::harness trajbench::results)
set_target_properties(trajbench_python PROPERTIES OUTPUT_NAME _trajbench
                                                  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
trajbench_warnings(trajbench_python)

# The pure Python files, copied next to the module at build time.
set(python_sources __init__.py)
foreach(file ${python_sources})
  add_custom_command(TARGET trajbench_python POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different
                             ${CMAKE_CURRENT_SOURCE_DIR}/trajbench/${file} ${package_dir}/${file})
endforeach()

# cmake --install --component python puts the package into the interpreter's site-packages (platlib), or under
# TRAJBENCH_PYTHON_INSTALL_DIR when given (relative to the install prefix).
if(NOT TRAJBENCH_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
                          "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(TRAJBENCH_PYTHON_INSTALL_DIR ${platlib} CACHE PATH
      "where cmake --install puts the trajbench Python package")
endif()
install(TARGETS trajbench_python LIBRARY DESTINATION ${TRAJBENCH_PYTHON_INSTALL_DIR}/trajbench
        COMPONENT python EXCLUDE_FROM_ALL)
install(FILES trajbench/__init__.py DESTINATION ${TRAJBENCH_PYTHON_INSTALL_DIR}/trajbench
        COMPONENT python EXCLUDE_FROM_ALL)
