# One GoogleTest binary per library, each case registered with ctest through gtest_discover_tests.
# Labels: unit, integration, render, stability, reliability.
set(TS_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TS_SAMPLES_DIR ${PROJECT_SOURCE_DIR}/samples)

# ts_add_test_binary(name LABEL label SOURCES ... LIBS ...)
function(ts_add_test_binary name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main ts_warnings)
  target_compile_definitions(${name} PRIVATE TS_TEST_DATA_DIR="${TS_TEST_DATA_DIR}"
                                             TS_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                             TS_SAMPLES_DIR="${TS_SAMPLES_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(unit/core)
add_subdirectory(unit/import)
add_subdirectory(unit/store)
add_subdirectory(unit/auth)
add_subdirectory(unit/proto)
add_subdirectory(unit/service)
add_subdirectory(unit/stream)
add_subdirectory(unit/cli)
add_subdirectory(integration)
add_subdirectory(integration/stream)
add_subdirectory(examples)
add_subdirectory(stability)
add_subdirectory(reliability)
if(TS_BUILD_VIEWER)
  add_subdirectory(unit/render)
  add_subdirectory(render)
endif()
