# ts::work: the server's request workers. Work is queued per client (a connection's lane) and taken
# from the clients fairly; long computations pause at their checkpoints (ts/checkpoint.h) so that
# another client's waiting request runs, and stop there once their client has gone. Knows nothing of
# the protocol, the service or the network.
add_library(ts_work
  src/fair_scheduler.cpp
  src/direct_lanes.cpp
)
add_library(ts::work ALIAS ts_work)
target_include_directories(ts_work PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_work PUBLIC ts::base Threads::Threads PRIVATE ts_warnings)
target_compile_features(ts_work PUBLIC cxx_std_20)
