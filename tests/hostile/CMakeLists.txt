# Hostile clients (issue 15) against the real tunnelsight-server as a child process: messages that
# stall or trickle, clients that never read their replies, oversized strings, and more connections
# than the server has descriptors for. Each test asserts that the server lives, that a normal
# client is served within a stated time, and (for memory) that the server's VmRSS stays bounded.
ts_add_test_binary(hostile_tests LABEL hostile
  SOURCES hostile_client_test.cpp ../reliability/faulty_client_support.cpp
          ../integration/test_support.cpp ../integration/stream/stream_support.cpp
          ${PROJECT_SOURCE_DIR}/bench/net/src/sweep_flood.cpp
  LIBS ts_server_lib ts::client ts::store ts::import ts::core ts_test_support SQLite::SQLite3)
target_include_directories(hostile_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../reliability
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/../integration
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/../integration/stream
                                                 ${PROJECT_SOURCE_DIR}/bench/net/src)
target_compile_definitions(hostile_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(hostile_tests tunnelsight-server)
