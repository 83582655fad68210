# tunnelsight-viewer: window, input, playback and capture. Every number it shows comes from the
# server through ts::client; it never links core, import, store, net or service.
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Pure logic (command line, playback helpers, camera moves and clicks, the walk, tours, the HUD's
# text: calibration, probe and dose readouts, the cross-section asked for): no GL, no network,
# unit-tested on its own. ts_client only for its plain structs; ts::json for the tour and viewpoint
# files; ts::cmdline for the command line.
add_library(ts_viewer_logic STATIC options.cpp option_values.cpp playback.cpp camera_control.cpp walk.cpp json_fields.cpp
                                   tour.cpp tour_writer.cpp viewpoints.cpp wall_frustum.cpp session_camera.cpp
                                   calibration_text.cpp
                                   readout_text.cpp section_spec.cpp experiment_checks.cpp
                                   panel_layout.cpp scale_text.cpp
                                   xt_option.cpp xt_axes.cpp xt_plot.cpp history_plot.cpp xt_place.cpp
                                   compare_options.cpp compare_clock.cpp compare_camera.cpp compare_layout.cpp
                                   compare_follow.cpp compare_wall.cpp difference_scale.cpp difference_request.cpp
                                   live_edge.cpp)
target_include_directories(ts_viewer_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ts_viewer_logic PUBLIC ts::base ts::render ts_client glm::glm
                                      PRIVATE ts::json ts::cmdline fmt::fmt ts_warnings)

# The edge to the server: conversions, the scene stream, the query worker, and drawing the stream
# (no window): what the tests drive against a real server.
add_library(ts_viewer_lib STATIC convert.cpp scene_stream.cpp queries.cpp scene_drawer.cpp session.cpp
                                 capture.cpp png_writer.cpp
                                 compare_session.cpp compare_frames.cpp compare_plan.cpp)
target_link_libraries(ts_viewer_lib PUBLIC ts_viewer_logic ts::render ts_client Threads::Threads
                                    PRIVATE PkgConfig::STB fmt::fmt ts_warnings)

# The sensor picker: the series fetch (tested against a real server) and its ImGui panel.
add_library(ts_viewer_sensors STATIC sensor_panel.cpp compare_sensor.cpp)
target_include_directories(ts_viewer_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ts_viewer_sensors PUBLIC ts::base ts::render ts_viewer_lib ts_client glm::glm Threads::Threads
                                        PRIVATE PkgConfig::IMGUI fmt::fmt ts_warnings)

# The analysis panels (issue 18): the smoke front's x–t panel and a point's history, their queries
# on a background thread, the font their CPU-drawn pictures use; the window's ImGui panels and the
# offscreen output.
add_library(ts_viewer_analysis STATIC xt_font.cpp xt_save.cpp xt_panel.cpp history_panel.cpp xt_offscreen.cpp)
target_include_directories(ts_viewer_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ts_viewer_analysis PUBLIC ts_viewer_logic ts_viewer_lib ts::render ts_client Threads::Threads
                                         PRIVATE PkgConfig::IMGUI fmt::fmt ts_warnings)

add_executable(tunnelsight-viewer main.cpp gl_context.cpp offscreen.cpp hud.cpp live_hud.cpp effects_panel.cpp window_app.cpp
                                  window_input.cpp window_viewpoints.cpp imgui_window.cpp
                                  wall_app.cpp viewpoint_panel.cpp panel_place.cpp panels.cpp
                                  offscreen_panels.cpp
                                  compare_app.cpp compare_window.cpp compare_offscreen.cpp compare_hud.cpp
                                  difference_panel.cpp)
target_link_libraries(tunnelsight-viewer PRIVATE ts_viewer_lib ts_viewer_sensors ts_viewer_analysis ts::render glfw PkgConfig::IMGUI PkgConfig::STB
                                                 OpenGL::GL OpenGL::EGL fmt::fmt ts_warnings)
install(TARGETS tunnelsight-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT viewer)
