# The libFuzzer targets (docs/fuzzing.md), built only with -DTS_BUILD_FUZZ=ON and clang
# (cmake/fuzz.cmake instruments every project library). deploy/run-fuzz builds them in build/fuzz
# and runs each from its seed corpus in corpus/<name>/. Not registered with ctest: a fuzz run is
# timed, not pass/fail per case, and the crashes it finds become GoogleTest regression tests.
# The generated protobuf code is protobuf's, not ours (and libprotobuf itself is not instrumented):
# it keeps the coverage that guides the fuzzer but not the sanitizers, which would triple its
# compile time, the longest of the build.
set_target_properties(ts_proto_messages PROPERTIES COMPILE_OPTIONS "-fsanitize=fuzzer-no-link")

add_library(ts_fuzz_support STATIC fuzz_support.cpp experiment_checks.cpp)
target_include_directories(ts_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ts_fuzz_support PUBLIC ts::core PRIVATE ts::import ts::store protobuf::libprotobuf ts_warnings)
target_compile_features(ts_fuzz_support PUBLIC cxx_std_20)

# ts_add_fuzz_target(name SOURCES ... LIBS ...): the executable fuzz_<name>.
function(ts_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} ts_fuzz_support ts_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE TS_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
  list(APPEND TS_FUZZ_TARGETS fuzz_${name})
  set(TS_FUZZ_TARGETS ${TS_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

ts_add_fuzz_target(framing SOURCES framing_fuzz.cpp quiet_protobuf.cpp LIBS ts::proto)
ts_add_fuzz_target(session SOURCES session_fuzz.cpp quiet_protobuf.cpp LIBS ts::net ts::auth ts::proto)
ts_add_fuzz_target(service SOURCES service_fuzz.cpp quiet_protobuf.cpp LIBS ts::service ts::store ts::import ts::proto)
ts_add_fuzz_target(scene SOURCES scene_fuzz.cpp quiet_protobuf.cpp LIBS ts_server_lib ts::auth ts::store ts::import ts::proto)
ts_add_fuzz_target(bundle SOURCES bundle_fuzz.cpp LIBS ts::import)
ts_add_fuzz_target(fds SOURCES fds_fuzz.cpp LIBS ts::import)
ts_add_fuzz_target(route SOURCES route_fuzz.cpp LIBS ts::import)

# `cmake --build build/fuzz --target ts_fuzz` builds every target and only what they need.
add_custom_target(ts_fuzz DEPENDS ${TS_FUZZ_TARGETS})
