# ts::core: the pure core. Experiment model, grids, interpolation, physics. No I/O.

# CGAL (Debian's libcgal-dev 5.5, header-only, with GMP and MPFR) through its own CMake package;
# only the Delaunay unit sees it, in an object library of its own, so that the -frounding-math CGAL
# asks for applies to that file and not to the rest of the core.
# A Debug build of the core is for tests; CGAL's notice about Release builds is not news there.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE CACHE INTERNAL "")
find_package(CGAL 5.5 REQUIRED)
add_library(ts_core_delaunay OBJECT src/delaunay_interpolation.cpp)
target_include_directories(ts_core_delaunay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ts_core_delaunay PRIVATE ts::base CGAL::CGAL ts_warnings)
target_compile_features(ts_core_delaunay PRIVATE cxx_std_20)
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
  src/knot_instants.cpp
  src/gas_calibration.cpp
  src/measured_field.cpp
  src/error_estimate.cpp
  src/queries.cpp
  src/analysis.cpp
  src/front.cpp
  src/compare_curves.cpp
  src/query_checks.cpp
  src/correlations.cpp
  src/interpolation.cpp
  src/trend_interpolation.cpp
  src/interpolation_input.cpp
  src/idw_interpolation.cpp
  src/rbf_interpolation.cpp
  src/scattered_sites.cpp
  src/site_sums.cpp
  src/dense_solve.cpp
  src/affine_span.cpp
  src/nearest_sensor.cpp
  src/quantize.cpp
  $<TARGET_OBJECTS:ts_core_delaunay>
)
add_library(ts::core ALIAS ts_core)
target_include_directories(ts_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# CGAL's libraries (GMP, MPFR) for the Delaunay objects, without its compile options.
target_link_libraries(ts_core PUBLIC ts::base PRIVATE $<LINK_ONLY:CGAL::CGAL> ts_warnings)
target_compile_features(ts_core PUBLIC cxx_std_20)
