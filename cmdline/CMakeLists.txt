# ts::cmdline: every program's command line through CLI11 (parse.h: declare once, parse, help; errors
# as values), the typed option values they share (values.h) and the common report of a refused line
# (report.h). CLI11 is public: programs declare
# their options with it.
add_library(ts_cmdline STATIC
  src/parse.cpp
  src/report.cpp
  src/values.cpp
)
add_library(ts::cmdline ALIAS ts_cmdline)
target_include_directories(ts_cmdline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_cmdline PUBLIC ts::base CLI11::CLI11 PRIVATE ts_warnings)
target_compile_features(ts_cmdline PUBLIC cxx_std_20)
