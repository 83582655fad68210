# bench/: the speed-against-error benchmarks of issue 3 and the report bench/run writes
# (docs/bench/speed-vs-error.md). Built with the project (TS_BUILD_BENCH); run with bench/run.
find_package(benchmark REQUIRED)

add_library(ts_bench_common STATIC
  src/datasets.cpp
  src/timing.cpp
  src/table.cpp
  src/case_dump.cpp
  src/scenarios.cpp
  src/interpolation_bench.cpp
  src/visibility_bench.cpp
  src/route_dose_bench.cpp
  src/analysis_bench.cpp
  src/encoding_bench.cpp
  src/gas_bench.cpp
)
target_include_directories(ts_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ts_bench_common PUBLIC ts::core ts::import PRIVATE fmt::fmt ts_warnings)
target_compile_features(ts_bench_common PUBLIC cxx_std_20)

add_executable(ts_bench_speed_error src/speed_error_main.cpp)
target_link_libraries(ts_bench_speed_error PRIVATE ts_bench_common ts::cmdline ts_warnings)
target_compile_definitions(ts_bench_speed_error PRIVATE
  TS_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  TS_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_executable(ts_bench_targets src/targets_bench.cpp)
target_link_libraries(ts_bench_targets PRIVATE ts_bench_common benchmark::benchmark ts_warnings)
target_compile_definitions(ts_bench_targets PRIVATE
  TS_BENCH_MEMORIAL_DEFAULT="${PROJECT_SOURCE_DIR}/samples/memorial-615b")
add_subdirectory(net)
add_subdirectory(soak)
add_subdirectory(live)
