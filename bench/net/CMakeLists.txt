# bench/net/: the server throughput benchmark of issue 4 (docs/bench/server-throughput.md): the real
# tunnelsight-server as a child process, light and real clients on loopback, the raw loopback TCP
# throughput of the same run for comparison. Built with the benchmarks (TS_BUILD_BENCH); run with
# bench/net/run.
add_executable(ts_bench_server
  src/main.cpp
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
target_link_libraries(ts_bench_server PRIVATE
  ts::store ts::import ts::core ts::client ts::proto ts::transport Boost::headers Threads::Threads ts_warnings)
target_compile_definitions(ts_bench_server PRIVATE
  TS_BENCH_SERVER_BINARY="$<TARGET_FILE:tunnelsight-server>"
  TS_BENCH_MEMORIAL_BUNDLE="${PROJECT_SOURCE_DIR}/samples/memorial-615b"
  TS_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_compile_features(ts_bench_server PRIVATE cxx_std_20)
# The benchmark starts the server binary: building it builds the server too.
add_dependencies(ts_bench_server tunnelsight-server)
