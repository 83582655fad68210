# ts::auth: the token file (parsing, errors naming file, line and field, the mode check), constant-
# time lookup, roles and which request needs which.
ts_add_test_binary(ts_auth_tests LABEL unit
  SOURCES token_table_test.cpp access_test.cpp
  LIBS ts::auth ts_test_support)
