# Numerical stability on hard cases: every answer finite, or a clear error.
ts_add_test_binary(stability_tests LABEL stability
  SOURCES dose_stability_test.cpp ray_stability_test.cpp field_stability_test.cpp
  LIBS ts::core)
