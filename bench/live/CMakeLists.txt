# bench/live/: ts_bench_live, issue 19's live-ingestion target (docs/bench/live.md): a feeder appending
# rows to a live experiment on the real tunnelsight-server while streaming clients ride its live edge.
# Built with the benchmarks (TS_BUILD_BENCH), never part of ctest; run with bench/live/run.
add_executable(ts_bench_live
  src/main.cpp
  src/live_tunnel.cpp
  ../net/src/server_process.cpp
  ../net/src/machine.cpp
)
target_include_directories(ts_bench_live PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/../net/src)
target_link_libraries(ts_bench_live PRIVATE ts::cmdline ts::client ts::proto Threads::Threads fmt::fmt ts_warnings)
target_compile_definitions(ts_bench_live PRIVATE TS_BENCH_SERVER_BINARY="$<TARGET_FILE:tunnelsight-server>")
target_compile_features(ts_bench_live PRIVATE cxx_std_20)
add_dependencies(ts_bench_live tunnelsight-server)
