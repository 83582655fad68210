# The CLI driven as a user drives it: the real binary on real files.
ts_add_test_binary(cli_tests LABEL integration
  SOURCES cli_test.cpp
  LIBS ts::store)
target_compile_definitions(cli_tests PRIVATE TS_CLI_BIN="$<TARGET_FILE:tunnelsight>")
add_dependencies(cli_tests tunnelsight)
