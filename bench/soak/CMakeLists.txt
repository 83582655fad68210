# bench/soak/: ts_soak, N clients streaming and querying the real tunnelsight-server for a given time,
# reporting throughput, server memory over time and every error (issue 6). Built with the benchmarks
# (TS_BUILD_BENCH), never part of ctest; run with bench/soak/run. It starts the server with the
# bench/net server launcher on bench/net's dense resampling of the sample.
add_executable(ts_soak
  src/main.cpp
  src/soak_flags.cpp
  src/soak_client.cpp
  src/soak_report.cpp
  ../net/src/server_process.cpp
  ../net/src/dense_experiment.cpp
  ../net/src/light_client.cpp
  ../net/src/skim_decoder.cpp
  ../net/src/cpu_meter.cpp
)
target_include_directories(ts_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../net/src)
target_link_libraries(ts_soak PRIVATE ts::cmdline ts::store ts::import ts::core ts::client ts::proto Threads::Threads
                              fmt::fmt ts_warnings)
target_compile_definitions(ts_soak PRIVATE
  TS_SOAK_SERVER_BINARY="$<TARGET_FILE:tunnelsight-server>"
  TS_SOAK_MEMORIAL_BUNDLE="${PROJECT_SOURCE_DIR}/samples/memorial-615b")
target_compile_features(ts_soak PRIVATE cxx_std_20)
add_dependencies(ts_soak tunnelsight-server)
