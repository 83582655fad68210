# The web listeners (issue 21): WebSocket sessions at /ws (plain and TLS), the page's static files and
# /metrics, with a Beast client against the real server on loopback.
ts_add_test_binary(http_tests LABEL integration
  SOURCES web_client.cpp websocket_test.cpp web_files_test.cpp nginx_proxy_test.cpp ../test_support.cpp
  LIBS ts_server_lib ts::http ts::net ts::transport ts::proto ts::store ts::import ts::core ts_test_support)
target_compile_definitions(http_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                              TS_WEB_DIST="${PROJECT_SOURCE_DIR}/web/dist")
add_dependencies(http_tests tunnelsight-server)
