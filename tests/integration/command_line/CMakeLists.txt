# Every program's command line as a user meets it: the real binaries' exit statuses (0 help, 1 a user
# error, 2 a refused command line) and their one-line messages. The viewer's and the benchmarks'
# cases only when they are built.
set(TS_COMMAND_LINE_SOURCES server_command_line_test.cpp cli_command_line_test.cpp)
set(TS_COMMAND_LINE_BINARIES TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>" TS_CLI_BIN="$<TARGET_FILE:tunnelsight>")
set(TS_COMMAND_LINE_TARGETS tunnelsight-server tunnelsight)
if(TARGET tunnelsight-viewer)
  list(APPEND TS_COMMAND_LINE_SOURCES viewer_command_line_test.cpp)
  list(APPEND TS_COMMAND_LINE_BINARIES TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
  list(APPEND TS_COMMAND_LINE_TARGETS tunnelsight-viewer)
endif()
if(TARGET ts_soak)
  list(APPEND TS_COMMAND_LINE_SOURCES bench_command_line_test.cpp)
  list(APPEND TS_COMMAND_LINE_BINARIES TS_SOAK_BIN="$<TARGET_FILE:ts_soak>"
       TS_BENCH_SERVER_BIN="$<TARGET_FILE:ts_bench_server>" TS_BENCH_FAIRNESS_BIN="$<TARGET_FILE:ts_bench_fairness>"
       TS_BENCH_SPEED_ERROR_BIN="$<TARGET_FILE:ts_bench_speed_error>")
  list(APPEND TS_COMMAND_LINE_TARGETS ts_soak ts_bench_server ts_bench_fairness ts_bench_speed_error)
endif()
ts_add_test_binary(command_line_tests LABEL integration
  SOURCES ${TS_COMMAND_LINE_SOURCES}
  LIBS ts_test_support)
target_compile_definitions(command_line_tests PRIVATE ${TS_COMMAND_LINE_BINARIES})
add_dependencies(command_line_tests ${TS_COMMAND_LINE_TARGETS})
