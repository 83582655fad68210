ts_add_test_binary(service_tests LABEL unit
  SOURCES service_test.cpp analysis_test.cpp experiment_cache_test.cpp field_model_cache_test.cpp query_test.cpp
          upload_store_test.cpp write_test.cpp
  LIBS ts::service ts::store ts::import ts::core ts::proto ts_test_support)
