trajbench_library(results
  SOURCES src/anytime.cc src/compare.cc src/compare_output.cc src/format.cc src/ioh_export.cc
          src/reference_gap.cc src/report.cc src/result_folder.cc src/statistics.cc src/success.cc
          src/suite_report.cc src/text_files.cc src/trial_record.cc
  DEPENDS trajbench::core)
# Boost.Math distributions (normal, chi-squared, F, hypergeometric) in statistics.cc only.
target_link_libraries(trajbench_results PRIVATE Boost::headers)
# zlib: a folder's trials.jsonl.gz (the archive) read directly.
target_link_libraries(trajbench_results PRIVATE ZLIB::ZLIB)
