# The benchmark host (issue 8): bench configs, trial lists, worker-process isolation, results
# (trials.csv, summary.json/.md, ompl.log, plots), shards and their merge. `tplan bench` and
# `tplan bench-merge` are its commands; tp_bench (bench/) is the Google Benchmark program.
add_library(tp_benchmark STATIC
  bench_config.cpp config_overrides.cpp config_hash.cpp trial_list.cpp trial_row.cpp
  trial_runner.cpp worker_pool.cpp bench_meta.cpp bench_summary.cpp summary_markdown.cpp
  ompl_log.cpp bench_plots.cpp results_io.cpp shard_merge.cpp progress_report.cpp bench_run.cpp)
target_include_directories(tp_benchmark PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_benchmark PUBLIC tp_core tp_sim tp_host_common tp_viewer
                      nlohmann_json::nlohmann_json)
tp_precompile_headers(tp_benchmark)
