# tunnelsight: the command-line tool (local mode on a database file).
add_library(ts_cli_lib STATIC
  src/arguments.cpp
  src/json_writer.cpp
  src/local_commands.cpp
  src/science_commands.cpp
)
target_include_directories(ts_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ts_cli_lib PUBLIC ts::import ts::store ts::core PRIVATE ts_warnings)

add_executable(tunnelsight src/main.cpp)
target_link_libraries(tunnelsight PRIVATE ts_cli_lib ts_warnings)
install(TARGETS tunnelsight RUNTIME DESTINATION bin)
