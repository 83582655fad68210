# The CLI driven as a user drives it: the real binary on real files, and in remote mode against the
# real tunnelsight-server started by the test (reads, and with --tokens the writes). cli_golden_test
# holds every --json output to the bytes in tests/data/golden/cli/. live_cli_test feeds live
# experiments (replay, ingest --follow, a feeder killed and resumed) through the real server.
ts_add_test_binary(cli_tests LABEL integration
  SOURCES cli_test.cpp cli_process.cpp cli_golden_test.cpp remote_cli_test.cpp remote_writes_cli_test.cpp
          analysis_cli_test.cpp live_cli_test.cpp status_cli_test.cpp
  LIBS ts::store ts::client ts_test_support)
target_compile_definitions(cli_tests PRIVATE TS_CLI_BIN="$<TARGET_FILE:tunnelsight>"
                                             TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(cli_tests tunnelsight tunnelsight-server)

# The CLI's own units, without the binary: the --json text, the readable tables' numbers and columns,
# the live feeders' table lines, followed files and batches.
ts_add_test_binary(cli_unit_tests LABEL unit
  SOURCES json_text_test.cpp text_format_test.cpp live_feed_test.cpp status_output_test.cpp
  LIBS ts_cli_lib ts_test_support)

# The command line parsed in-process: what goes where, the usage errors' words.
ts_add_test_binary(cli_arguments_tests LABEL unit
  SOURCES arguments_test.cpp
  LIBS ts_cli_lib)
