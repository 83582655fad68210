# ts_test_support: helpers shared by the test binaries (temporary directories, whole-file reads and
# writes, a bit-for-bit experiment comparison, child processes such as a tunnelsight-server on
# 127.0.0.1:0, a self-signed TLS certificate). Test code only; it reports through GoogleTest or as ts::Status values.
add_library(ts_test_support STATIC
  src/temp_dir.cpp
  src/same_experiment.cpp
  src/child_process.cpp
  src/certificate.cpp
)
target_include_directories(ts_test_support PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_test_support PUBLIC ts::core GTest::gtest PRIVATE ts_warnings)
target_compile_features(ts_test_support PUBLIC cxx_std_20)
