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

# cmake --install --component python puts the package under the install prefix, at the path
# the interpreter's own scheme gives for a prefix: lib/python3.X/dist-packages for Debian's
# python (on its sys.path for the prefixes /usr/local, the default, and /usr), else
# lib/python3.X/site-packages; or at TRAJBENCH_PYTHON_INSTALL_DIR when given (relative to the
# prefix; an absolute path is taken as it is). STRING, not PATH: CMake would make a relative
# PATH given with -D absolute, against the folder it was run from.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import os.path as p, sysconfig as s; d = p.relpath(s.get_path('platlib', 'posix_prefix', vars={'platbase': '/', 'base': '/'}), '/'); print(p.join(p.dirname(d), 'dist-packages') if p.basename(s.get_path('platlib')) == 'dist-packages' else d)"
  OUTPUT_VARIABLE prefix_platlib OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
# A tree configured before the package went under the prefix cached the interpreter's absolute
# site-packages; that value is replaced (a user's own absolute choice is kept).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE system_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
if(TRAJBENCH_PYTHON_INSTALL_DIR STREQUAL system_platlib)
  unset(TRAJBENCH_PYTHON_INSTALL_DIR CACHE)
endif()
set(TRAJBENCH_PYTHON_INSTALL_DIR ${prefix_platlib} CACHE STRING
    "where cmake --install --component python puts the trajbench package, relative to the prefix")
install(TARGETS trajbench_python LIBRARY DESTINATION ${TRAJBENCH_PYTHON_INSTALL_DIR}/trajbench
        COMPONENT python EXCLUDE_FROM_ALL)
install(FILES trajbench/__init__.py DESTINATION ${TRAJBENCH_PYTHON_INSTALL_DIR}/trajbench
        COMPONENT python EXCLUDE_FROM_ALL)
