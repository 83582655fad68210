# ts::service: request -> reply. Frame builder, metadata, queries, experiment and field-model caches,
# permissions, uploads and the writes (import through ts::import, delete), live experiments.
# Synchronous, no sockets; protobuf appears only in service.cpp, writes.cpp and the convert*.cpp files.
add_library(ts_service
  src/service.cpp
  src/experiment_cache.cpp
  src/field_model_cache.cpp
  src/frame_builder.cpp
  src/metadata.cpp
  src/query_handlers.cpp
  src/convert.cpp
  src/convert_queries.cpp
  src/analysis_requests.cpp
  src/comparison_requests.cpp
  src/upload_limits.cpp
  src/upload_store.cpp
  src/writes.cpp
  src/live_book.cpp
  src/live_requests.cpp
)
add_library(ts::service ALIAS ts_service)
target_include_directories(ts_service PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_service PUBLIC ts::core ts::store ts::proto ts::auth ts::metrics
                                 PRIVATE ts::import ts::bundle_source fmt::fmt ts_warnings)
target_compile_definitions(ts_service PRIVATE TS_VERSION="${PROJECT_VERSION}")
target_compile_features(ts_service PUBLIC cxx_std_20)
