# ts::transport: the byte stream under the wire protocol, plain TCP or TLS (Boost.Asio SSL over
# OpenSSL), shared by the server's sessions (ts::net) and the client library (ts::client).
find_package(OpenSSL REQUIRED)
add_library(ts_transport src/tls_context.cpp)
add_library(ts::transport ALIAS ts_transport)
target_include_directories(ts_transport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_transport PUBLIC ts::base Boost::headers OpenSSL::SSL OpenSSL::Crypto Threads::Threads
                                   PRIVATE ts_warnings)
target_compile_features(ts_transport PUBLIC cxx_std_20)
