# docs/examples/tunnelsight_client.py, the Python client built only from proto/README.md, run against
# a real tunnelsight-server: the protocol stays usable from outside C++.
ts_add_test_binary(python_client_tests LABEL integration
  SOURCES python_client_test.cpp
  LIBS ts::client ts_test_support)
target_compile_definitions(python_client_tests PRIVATE
  TS_CLI_BIN="$<TARGET_FILE:tunnelsight>"
  TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
  TS_PYTHON_CLIENT="${PROJECT_SOURCE_DIR}/docs/examples/tunnelsight_client.py"
  TS_PYTHON_PROTO_DIR="${TS_PYTHON_PROTO_DIR}")
add_dependencies(python_client_tests tunnelsight tunnelsight-server ts_python_proto)
