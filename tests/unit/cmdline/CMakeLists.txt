# ts::cmdline on its own: parsing a declaration (refusals and their kinds, help), and the shared
# typed values.
ts_add_test_binary(cmdline_tests LABEL unit
  SOURCES parse_test.cpp values_test.cpp
  LIBS ts::cmdline)
