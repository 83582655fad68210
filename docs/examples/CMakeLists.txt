# The Python client's generated module: protoc --python_out from the same tunnelsight.proto the C++
# code uses, into <build>/python, so docs/examples/tunnelsight_client.py always matches the wire.
set(TS_PYTHON_OUT ${CMAKE_BINARY_DIR}/python)
file(MAKE_DIRECTORY ${TS_PYTHON_OUT})
add_custom_command(
  OUTPUT ${TS_PYTHON_OUT}/tunnelsight_pb2.py
  COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR}/proto --python_out=${TS_PYTHON_OUT}
          ${PROJECT_SOURCE_DIR}/proto/tunnelsight.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/proto/tunnelsight.proto
  COMMENT "Generating the Python protocol module for docs/examples")
add_custom_target(ts_python_proto ALL DEPENDS ${TS_PYTHON_OUT}/tunnelsight_pb2.py)
set(TS_PYTHON_PROTO_DIR ${TS_PYTHON_OUT} CACHE INTERNAL "where tunnelsight_pb2.py is generated")
