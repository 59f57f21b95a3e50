# The fuzz targets: one per reader of user input (spec, options, trial record, result folder,
# the merge of shard folders, the --shard argument).
# With TRAJBENCH_FUZZ (clang, `make fuzz`) each is a libFuzzer program fuzz_NAME; in every other
# build each is a replay program that ctest runs over its committed regressions/NAME (inputs
# that once crashed or misbehaved), so the targets compile everywhere and old findings stay fixed.
set(TRAJBENCH_FUZZ_TARGETS spec options trial_record result_folder merge shard)
foreach(name IN LISTS TRAJBENCH_FUZZ_TARGETS)
  if(TRAJBENCH_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cc)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(target fuzz_${name})
  else()
    add_executable(fuzz_${name}_replay ${name}_fuzz.cc replay_main.cc)
    set(target fuzz_${name}_replay)
    add_test(NAME fuzz_regressions_${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  target_link_libraries(${target} PRIVATE trajbench::harness trajbench::results)
  trajbench_warnings(${target})
endforeach()
