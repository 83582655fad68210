# TS_BUILD_FUZZ: the libFuzzer build (tests/fuzz, docs/fuzzing.md). Clang only. Every project
# library is compiled with coverage instrumentation for libFuzzer and with ASan+UBSan, so that a
# memory error or undefined behaviour anywhere under a fuzz target aborts it; UBSan findings are
# made fatal (-fno-sanitize-recover) so libFuzzer counts them as crashes. Warnings are errors here
# whatever TS_WARNINGS_AS_ERRORS says: clang warns of things gcc does not (-Wshadow of a lambda's
# captures), and the fuzz build is where clang sees our code. The normal build is untouched unless
# the option is on.
if(NOT TS_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TS_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "(deploy/run-fuzz does), not ${CMAKE_CXX_COMPILER_ID}.")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
target_compile_options(ts_warnings INTERFACE -Werror)
