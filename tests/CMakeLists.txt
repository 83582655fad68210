# One GoogleTest binary per library, each case registered with ctest through gtest_discover_tests.
# Labels: unit, integration, render, stability, reliability.
set(TS_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TS_SAMPLES_DIR ${PROJECT_SOURCE_DIR}/samples)

# Build time (CI builds everything on 2 cores within its budget): test code is compiled at -O1 in
# optimised builds (the libraries under test keep the preset's -O2), and every test source starts
# from one of two precompiled headers, GoogleTest alone or GoogleTest with the protocol's messages
# and Boost.Asio for the binaries that talk to a server, compiled once and reused by every binary.
# (BOOST_ALL_NO_LIB, which Boost::headers defines, on every test source: a precompiled header is
# used only where the macros it was made with are defined the same.)
set(TS_TEST_DEFINITIONS TS_TEST_DATA_DIR="${TS_TEST_DATA_DIR}" TS_BINARY_DIR="${CMAKE_BINARY_DIR}"
                        TS_SAMPLES_DIR="${TS_SAMPLES_DIR}" BOOST_ALL_NO_LIB)
# (GCC 12 at -O1 reports std::string moves in test fixtures as out of bounds: a known false
# positive, silenced in test code only.)
set(TS_TEST_OPTIONS $<$<CONFIG:RelWithDebInfo,Release>:-O1> $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
add_library(ts_test_pch_light OBJECT support/pch_donor.cpp)
target_link_libraries(ts_test_pch_light PRIVATE GTest::gtest ts_warnings)
target_compile_definitions(ts_test_pch_light PRIVATE ${TS_TEST_DEFINITIONS})
target_compile_options(ts_test_pch_light PRIVATE ${TS_TEST_OPTIONS})
target_precompile_headers(ts_test_pch_light PRIVATE <gtest/gtest.h> <string> <vector> <filesystem> <map>)
add_library(ts_test_pch_wired OBJECT support/pch_donor.cpp)
target_link_libraries(ts_test_pch_wired PRIVATE GTest::gtest ts::proto Boost::headers ts_warnings)
target_compile_definitions(ts_test_pch_wired PRIVATE ${TS_TEST_DEFINITIONS})
target_compile_options(ts_test_pch_wired PRIVATE ${TS_TEST_OPTIONS})
target_precompile_headers(ts_test_pch_wired PRIVATE <gtest/gtest.h> <string> <vector> <filesystem> <map>
                          <tunnelsight.pb.h> <boost/asio.hpp>)

# ts_add_test_binary(name LABEL label SOURCES ... LIBS ...)
function(ts_add_test_binary name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main ts_warnings)
  target_compile_definitions(${name} PRIVATE ${TS_TEST_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${TS_TEST_OPTIONS})
  if(ARG_LIBS MATCHES "proto|net|service|stream|server|cli|client|viewer|render|work|http|metrics")
    target_precompile_headers(${name} REUSE_FROM ts_test_pch_wired)
  else()
    target_precompile_headers(${name} REUSE_FROM ts_test_pch_light)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(unit/json)
add_subdirectory(unit/cmdline)
add_subdirectory(unit/core)
add_subdirectory(unit/import)
add_subdirectory(unit/store)
add_subdirectory(unit/auth)
add_subdirectory(unit/proto)
add_subdirectory(unit/service)
add_subdirectory(unit/stream)
add_subdirectory(unit/work)
add_subdirectory(unit/metrics)
add_subdirectory(unit/cli)
add_subdirectory(integration)
add_subdirectory(integration/stream)
if(TS_BUILD_HTTP)
  add_subdirectory(integration/http)
endif()
add_subdirectory(integration/command_line)
add_subdirectory(examples)
add_subdirectory(stability)
add_subdirectory(reliability)
add_subdirectory(hostile)
add_subdirectory(browser)
if(TS_BUILD_VIEWER)
  add_subdirectory(unit/render)
  add_subdirectory(render)
endif()

# The Debian packages, unpacked into a clean folder and run from there (tests/package).
add_test(NAME package.InstalledProgramsRunFromTheUnitsCommandLine
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package.InstalledProgramsRunFromTheUnitsCommandLine PROPERTIES LABELS integration TIMEOUT 300)
