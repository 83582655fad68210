ts_add_test_binary(proto_tests LABEL unit
  SOURCES framing_test.cpp envelope_test.cpp host_port_test.cpp analysis_csv_test.cpp scene_extension_test.cpp
  LIBS ts::proto ts::client)
