# ts::net: listener, sessions (one strand each, bounded send queue with replaceable pushes,
# timeouts, the Hello token hook), connection registry and the request log. Knows the wire protocol
# and roles, not the service: main wires the service in through a per-connection handler factory.
# Not linked to core, store or service.
add_library(ts_net
  src/request_log.cpp
  src/session.cpp
  src/session_writer.cpp
  src/connection_registry.cpp
  src/listener.cpp
  src/tcp_transport.cpp
)
add_library(ts::net ALIAS ts_net)
target_include_directories(ts_net PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_net PUBLIC ts::proto ts::auth ts::transport Boost::headers Threads::Threads
                             PRIVATE fmt::fmt ts_warnings)
target_compile_features(ts_net PUBLIC cxx_std_20)
