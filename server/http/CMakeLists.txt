# ts::http: a small HTTP/1.1 server (Boost.Beast, header-only): static files, GET routes (/metrics)
# and the WebSocket upgrade at /ws, whose connections become ts::net sessions (the same Hello, tokens,
# limits and requests as TCP). Knows the session's transport seam, not the service.
add_library(ts_http
  src/http_listener.cpp
  src/http_connection_plain.cpp
  src/http_connection_tls.cpp
  src/static_files.cpp
)
add_library(ts::http ALIAS ts_http)
target_include_directories(ts_http PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_http PUBLIC ts::base ts::net ts::proto Boost::headers Threads::Threads
                              PRIVATE ts_warnings)
target_compile_features(ts_http PUBLIC cxx_std_20)
