# tunnelsight-server: configuration, signals, thread pools; wiring only. The wiring lives in
# ts_server_lib so that the integration tests start exactly what main starts.
add_library(ts_server_lib STATIC
  src/config_file.cpp
  src/flags.cpp
  src/limits.cpp
  src/server.cpp
)
target_include_directories(ts_server_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ts_server_lib
  PUBLIC ts::base ts::cmdline ts::net ts::auth ts::stream ts::work
  PRIVATE ts::service ts::store ts::proto Boost::headers Threads::Threads tomlplusplus::tomlplusplus ts_warnings)
target_compile_definitions(ts_server_lib PRIVATE TS_VERSION="${PROJECT_VERSION}"
                                                  TS_BUILD_DIR="${CMAKE_BINARY_DIR}/"
                                                  TS_BUILT_WEB_ROOT="${PROJECT_SOURCE_DIR}/web/dist")
target_compile_features(ts_server_lib PUBLIC cxx_std_20)
if(TS_BUILD_HTTP)
  target_link_libraries(ts_server_lib PRIVATE ts::http)
  target_compile_definitions(ts_server_lib PRIVATE TS_BUILD_HTTP=1)
endif()

add_executable(tunnelsight-server main.cpp)
target_link_libraries(tunnelsight-server PRIVATE ts_server_lib ts::net ts::service ts::store ts_warnings)
install(TARGETS tunnelsight-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT server)
