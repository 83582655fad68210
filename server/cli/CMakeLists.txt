# tunnelsight: the command-line tool, local mode (a database file: the server's service in this
# process) and remote mode (a server), both through the client library, printing the same answers.
add_library(ts_cli_lib STATIC
  src/arguments.cpp
  src/command_table.cpp
  src/catalog_output.cpp
  src/json_text.cpp
  src/json_values.cpp
  src/text_format.cpp
  src/local_commands.cpp
  src/questions.cpp
  src/read_commands.cpp
  src/analysis_commands.cpp
  src/analysis_output.cpp
  src/compare_plot.cpp
  src/client_source.cpp
  src/remote_writes.cpp
  src/science_output.cpp
  src/write_output.cpp
  src/live_csv.cpp
  src/file_follower.cpp
  src/live_link.cpp
  src/table_feed.cpp
  src/live_bundle.cpp
  src/live_feeders.cpp
  src/live_commands.cpp
  src/ingest_command.cpp
  src/replay_command.cpp
  src/status_command.cpp
  src/backup_commands.cpp
)
target_include_directories(ts_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# stb: the compare plot's font and PNG (compare_plot.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(ts_cli_lib PUBLIC ts::cmdline ts::import ts::bundle_source ts::store ts::core ts::client ts::service ts::proto ts::json
                                 PRIVATE fmt::fmt PkgConfig::STB ts_warnings)

add_executable(tunnelsight src/main.cpp)
target_link_libraries(tunnelsight PRIVATE ts_cli_lib ts_warnings)
install(TARGETS tunnelsight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
