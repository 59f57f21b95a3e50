# trajbench_add_plugin(NAME SOURCES... )
# A plugin for `trajbench --plugin NAME.so`: a shared module named NAME.so, compiled against
# trajbench's headers (trajbench::plugin_api) and linked against none of its libraries: the
# program that loads it (the installed trajbench, or a main linking trajbench::cli) exports
# them. Its sources end with TRAJBENCH_PLUGIN(name, register) from trajbench/cli/plugin.h.
function(trajbench_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE trajbench::plugin_api)
  # Only trajbench_plugin_info is exported; the plugin's own classes stay its own.
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON)
endfunction()
