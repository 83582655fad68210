# ts::import: experiment bundle reader/writer and the FDS case importer, into the core model.
add_library(ts_import
  src/numbers.cpp
  src/text_file.cpp
  src/csv.cpp
  src/csv_file.cpp
  src/series_table.cpp
  src/experiment_toml.cpp
  src/sensors_csv.cpp
  src/bundle_rules.cpp
  src/bundle.cpp
  src/fds_namelist.cpp
  src/fds_devc_csv.cpp
  src/fds_input.cpp
  src/fds.cpp
  src/route.cpp
  src/route_csv.cpp
  src/route_json.cpp
  src/utf8.cpp
)
add_library(ts::import ALIAS ts_import)
target_include_directories(ts_import PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ts_import PUBLIC ts::core PRIVATE ts::json tomlplusplus::tomlplusplus fmt::fmt ts_warnings)
target_compile_features(ts_import PUBLIC cxx_std_20)

# ts::bundle_source: a bundle read in batches of rows for the store's streamed import
# (ts/import/bundle_source.h), apart from ts::import so that reading files never needs the store.
add_library(ts_bundle_source src/bundle_source.cpp)
add_library(ts::bundle_source ALIAS ts_bundle_source)
target_include_directories(ts_bundle_source PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ts_bundle_source PUBLIC ts::import ts::store ts::core PRIVATE ts_warnings)
target_compile_features(ts_bundle_source PUBLIC cxx_std_20)
