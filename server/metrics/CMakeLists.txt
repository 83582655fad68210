# ts::metrics: the server's health as numbers. A registry of the requests the network layer answered
# (counts by kind and outcome, latency histograms by kind), the snapshot of the server gathered when
# asked (ServerStatusReply and the Prometheus text are both made from it), the Prometheus text
# exposition format and the process's resident memory. Knows nothing of the protocol or the network.
add_library(ts_metrics
  src/registry.cpp
  src/prometheus.cpp
  src/process.cpp
)
add_library(ts::metrics ALIAS ts_metrics)
target_include_directories(ts_metrics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_metrics PUBLIC ts::base PRIVATE fmt::fmt ts_warnings)
target_compile_features(ts_metrics PUBLIC cxx_std_20)
