# ts::proto: the wire protocol (tunnelsight.proto, package tunnelsight.v1), its generated code, the
# framing codec and the HOST:PORT parser. No sockets. ts::client: the blocking client library built on it.

# Generated code gets no project warnings: it is compiled in its own target without ts_warnings and
# its include directory is SYSTEM for everyone who includes it.
set(TS_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${TS_PROTO_OUT})
add_library(ts_proto_messages OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/tunnelsight.proto)
target_link_libraries(ts_proto_messages PUBLIC protobuf::libprotobuf)
target_include_directories(ts_proto_messages SYSTEM PUBLIC $<BUILD_INTERFACE:${TS_PROTO_OUT}>)
target_compile_features(ts_proto_messages PUBLIC cxx_std_20)
protobuf_generate(TARGET ts_proto_messages LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${TS_PROTO_OUT})
# Only the generated header, not its compiled code: what deploy/run-tidy needs before it parses.
add_custom_target(ts_proto_headers DEPENDS ${TS_PROTO_OUT}/tunnelsight.pb.h)

add_library(ts_proto
  src/framing.cpp
  src/envelope.cpp
  src/host_port.cpp
  src/playback_time.cpp
  src/vocabulary_wire.cpp
)
add_library(ts::proto ALIAS ts_proto)
target_include_directories(ts_proto PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_proto PUBLIC ts_proto_messages ts::base protobuf::libprotobuf PRIVATE ts_warnings)
target_compile_features(ts_proto PUBLIC cxx_std_20)

add_subdirectory(transport)

add_library(ts_client
  src/client.cpp
  src/analysis_csv.cpp
  src/client_convert.cpp
  src/scene_client.cpp
  src/wire_connection.cpp
)
add_library(ts::client ALIAS ts_client)
target_include_directories(ts_client PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_client PUBLIC ts::base PRIVATE ts_proto ts::transport Boost::headers Threads::Threads fmt::fmt ts_warnings)
target_compile_features(ts_client PUBLIC cxx_std_20)
