# ts::json on its own: nlohmann-json parsing with located errors, places and limits.
ts_add_test_binary(json_tests LABEL unit
  SOURCES json_test.cpp
  LIBS ts::json)
