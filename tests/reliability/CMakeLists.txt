# Reliability (issue 6): an import killed with SIGKILL at random moments, and faulty clients against
# the real tunnelsight-server, its memory measured; the peak memory of a CLI import of a generated
# 200 MB bundle (issue 15, finding 5). The real CLI and server binaries as children.
ts_add_test_binary(reliability_tests LABEL reliability
  SOURCES crash_import_test.cpp served_snapshot.cpp store_census.cpp
          faulty_client_test.cpp faulty_client_support.cpp store_faults_server_test.cpp import_memory_test.cpp
          live_kill_test.cpp
          ../integration/test_support.cpp ../integration/stream/stream_support.cpp ${PROJECT_SOURCE_DIR}/bench/net/src/dense_experiment.cpp
  LIBS ts_server_lib ts::client ts::store ts::import ts::core ts_test_support SQLite::SQLite3 fmt::fmt)
target_include_directories(reliability_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration
                                                     ${CMAKE_CURRENT_SOURCE_DIR}/../integration/stream
                                                     ${PROJECT_SOURCE_DIR}/bench/net/src)
target_compile_definitions(reliability_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                     TS_CLI_BIN="$<TARGET_FILE:tunnelsight>")
add_dependencies(reliability_tests tunnelsight-server tunnelsight)
