# ts::net: listener, sessions (one strand each, bounded send queue, timeouts), connection registry
# and the request log. Knows the wire protocol, not the service: main wires the service in as a
# handler callback. Not linked to core, store or service.
add_library(ts_net
  src/request_log.cpp
  src/session.cpp
  src/connection_registry.cpp
  src/listener.cpp
)
add_library(ts::net ALIAS ts_net)
target_include_directories(ts_net PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_net PUBLIC ts::proto Boost::headers Threads::Threads PRIVATE ts_warnings)
target_compile_features(ts_net PUBLIC cxx_std_20)
