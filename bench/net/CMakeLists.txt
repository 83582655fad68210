# bench/net/: the server throughput benchmark of issue 4 (docs/bench/server-throughput.md): the real
# tunnelsight-server as a child process, light and real clients on loopback, the raw loopback TCP
# throughput of the same run for comparison. Built with the benchmarks (TS_BUILD_BENCH); run with
# bench/net/run.

# A benchmark that starts the real server binary (building it builds the server too).
function(ts_bench_net_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE
    ts::cmdline ts::store ts::import ts::core ts::client ts::proto ts::transport Boost::headers Threads::Threads
    fmt::fmt ts_warnings)
  target_compile_definitions(${name} PRIVATE
    TS_BENCH_SERVER_BINARY="$<TARGET_FILE:tunnelsight-server>"
    TS_BENCH_MEMORIAL_BUNDLE="${PROJECT_SOURCE_DIR}/samples/memorial-615b"
    TS_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
  target_compile_features(${name} PRIVATE cxx_std_20)
  add_dependencies(${name} tunnelsight-server)
endfunction()

ts_bench_net_executable(ts_bench_server
  src/main.cpp
  src/bench_flags.cpp
  src/dense_experiment.cpp
  src/server_process.cpp
  src/raw_loopback.cpp
  src/light_client.cpp
  src/skim_decoder.cpp
  src/stream_load.cpp
  src/latency.cpp
  src/report.cpp
  src/machine.cpp
  src/cpu_meter.cpp
  src/server_log.cpp
)

# Issue 15's fairness target (docs/bench/fairness.md): a sweep flood and another client's probes;
# bench/net/run-fairness.
ts_bench_net_executable(ts_bench_fairness
  src/fairness_main.cpp
  src/bench_flags.cpp
  src/sweep_flood.cpp
  src/latency.cpp
  src/stream_load.cpp
  src/light_client.cpp
  src/skim_decoder.cpp
  src/server_process.cpp
  src/machine.cpp
)
