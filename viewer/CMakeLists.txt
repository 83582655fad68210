# tunnelsight-viewer: window, input, playback and capture. Every number it shows comes from the
# server through ts::client; it never links core, import, store, net or service.
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Pure logic (command line, playback clock): no GL, no network, unit-tested on its own.
add_library(ts_viewer_logic STATIC options.cpp playback.cpp)
target_include_directories(ts_viewer_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ts_viewer_logic PUBLIC ts::base glm::glm PRIVATE ts_warnings)

# The edge to the server: conversions and the background keyframe fetcher.
add_library(ts_viewer_lib STATIC convert.cpp keyframe_fetcher.cpp session.cpp)
target_link_libraries(ts_viewer_lib PUBLIC ts_viewer_logic ts::render ts_client Threads::Threads
                                    PRIVATE ts_warnings)

add_executable(tunnelsight-viewer main.cpp gl_context.cpp offscreen.cpp png_writer.cpp window_app.cpp)
target_link_libraries(tunnelsight-viewer PRIVATE ts_viewer_lib ts::render glfw PkgConfig::IMGUI PkgConfig::STB
                                                 OpenGL::GL OpenGL::EGL ts_warnings)
install(TARGETS tunnelsight-viewer RUNTIME DESTINATION bin)
