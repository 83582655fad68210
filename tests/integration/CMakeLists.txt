# The real network layer and service on 127.0.0.1:0, in-process through the same wiring main uses
# (ts_server_lib), plus the real tunnelsight-server binary and its flag parsing.
ts_add_test_binary(integration_tests LABEL integration
  SOURCES test_support.cpp server_test.cpp session_test.cpp server_binary_test.cpp flags_test.cpp config_file_test.cpp query_test.cpp
          tls_test.cpp bulk_lane_test.cpp
  LIBS ts_server_lib ts::client ts::net ts::transport ts::proto ts::store ts::import ts::core ts_test_support)
target_compile_definitions(integration_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(integration_tests tunnelsight-server)

# Tokens, roles and writes: the server's access flags, and the client library's uploads, imports and
# deletes against the real tunnelsight-server started with --tokens.
ts_add_test_binary(writes_tests LABEL integration
  SOURCES access_flags_test.cpp client_writes_test.cpp
  LIBS ts_server_lib ts::client ts::store ts_test_support)
target_compile_definitions(writes_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(writes_tests tunnelsight-server)

# Backups of the database a real server serves (in-process ts::server::Server on 127.0.0.1:0) while
# 32 clients stream scenes and bundles are imported through it, taken by the `tunnelsight` binary;
# the CLI's backup and restore refusals beside the running server, and a restore after it.
ts_add_test_binary(backup_integration_tests LABEL integration
  SOURCES backup_under_load_test.cpp
  LIBS ts_server_lib ts::client ts::store ts::import ts::auth ts::core ts_test_support)
target_compile_definitions(backup_integration_tests PRIVATE TS_CLI_BIN="$<TARGET_FILE:tunnelsight>")
add_dependencies(backup_integration_tests tunnelsight)
