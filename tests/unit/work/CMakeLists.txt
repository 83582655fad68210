ts_add_test_binary(ts_work_tests LABEL unit
  SOURCES fair_scheduler_test.cpp direct_lanes_test.cpp
  LIBS ts::work)
