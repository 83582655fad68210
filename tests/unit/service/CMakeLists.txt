ts_add_test_binary(service_tests LABEL unit
  SOURCES service_test.cpp experiment_cache_test.cpp field_model_cache_test.cpp query_test.cpp
  LIBS ts::service ts::store ts::core ts::proto ts_test_support)
