ts_add_test_binary(import_tests LABEL unit
  SOURCES bundle_read_test.cpp bundle_write_test.cpp bundle_source_test.cpp csv_file_test.cpp fds_test.cpp
          fds_namelist_test.cpp numbers_test.cpp route_test.cpp test_files.cpp
  LIBS ts::import ts::bundle_source ts_test_support)
# The namelist, number and CSV file tests drive private units of the library directly.
target_include_directories(import_tests PRIVATE ${PROJECT_SOURCE_DIR}/server/import/src)
