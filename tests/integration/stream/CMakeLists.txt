# Scenes, playback, shared sessions and the server's streaming limits against the real server on
# 127.0.0.1:0: in-process through ts_server_lib (the same wiring main uses), and the real
# tunnelsight-server binary where its memory or its signals are measured.
ts_add_test_binary(stream_integration_tests LABEL integration
  SOURCES ../test_support.cpp stream_support.cpp scene_stream_test.cpp shared_session_test.cpp
          stream_robustness_test.cpp live_stream_test.cpp
  LIBS ts_server_lib ts::client ts::net ts::proto ts::store ts::import ts::core ts::auth ts_test_support)
target_include_directories(stream_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(stream_integration_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(stream_integration_tests tunnelsight-server)
