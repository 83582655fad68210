# ts::core: the pure core. Experiment model, grids, interpolation, physics. No I/O.
add_library(ts_core
  src/experiment.cpp
  src/grid.cpp
  src/temporal.cpp
  src/pile_interpolation.cpp
  src/dose.cpp
  src/derivation.cpp
  src/field_sampling.cpp
  src/visibility_ray.cpp
  src/route_dose.cpp
  src/field_model.cpp
  src/queries.cpp
  src/correlations.cpp
  src/interpolation.cpp
  src/interpolation_input.cpp
  src/idw_interpolation.cpp
  src/rbf_interpolation.cpp
  src/scattered_sites.cpp
  src/site_sums.cpp
  src/dense_solve.cpp
  src/affine_span.cpp
  src/nearest_sensor.cpp
  src/quantize.cpp
)
add_library(ts::core ALIAS ts_core)
target_include_directories(ts_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_core PUBLIC ts::base PRIVATE ts_warnings)
target_compile_features(ts_core PUBLIC cxx_std_20)
