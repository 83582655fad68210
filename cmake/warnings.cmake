# ts_warnings: linked PRIVATE by every project target (never by generated code).
add_library(ts_warnings INTERFACE)
target_compile_options(ts_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                             -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                             -Wimplicit-fallthrough)
# GCC 12 at -O3 reports -Wrestrict inside <string> for `"literal" + std::string&&` (GCC bug 105329),
# a false positive in the standard library's own code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(ts_warnings INTERFACE -Wno-restrict)
endif()
# Clang checks the locking that base/include/ts/mutex.h's annotations (GUARDED_BY, REQUIRES, ...)
# describe; GCC has no such analysis and the macros are empty there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(ts_warnings INTERFACE -Wthread-safety)
endif()
if(TS_WARNINGS_AS_ERRORS)
  target_compile_options(ts_warnings INTERFACE -Werror)
endif()
if(TS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
