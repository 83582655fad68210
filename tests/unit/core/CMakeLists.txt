ts_add_test_binary(core_tests LABEL unit
  SOURCES temporal_test.cpp analysis_test.cpp pile_interpolation_test.cpp experiment_test.cpp dose_test.cpp derivation_test.cpp visibility_ray_test.cpp query_checks_test.cpp route_dose_test.cpp field_model_test.cpp measured_fields_test.cpp gas_calibration_test.cpp correlations_test.cpp interpolation_test.cpp trend_interpolation_test.cpp idw_interpolation_test.cpp rbf_interpolation_test.cpp delaunay_interpolation_test.cpp quantize_test.cpp
  LIBS ts::core)
