# viewer_e2e_tests: a database made from the Memorial Tunnel sample, the real tunnelsight-server on
# 127.0.0.1:0 and the real tunnelsight-viewer rendering offscreen PNGs and MP4s (read back with stb
# and ffprobe), its clicks answered by the server. Under ctest, run with DISPLAY set (Xvfb); one
# case removes DISPLAY on purpose (headless EGL).
# viewer_live_test.cpp (in viewer_e2e_tests): a live experiment fed by the test on a server with a
# write token, followed by the scene client, the SceneStream and the viewer offscreen (issue 19).
# viewer_playback_tests: the viewer's SceneStream on that server's playback clock.
# viewer_logic_tests: tours, the walk and clicks, the wall's frustum, saved tours and viewpoints,
# the HUD's calibration, probe and dose text; no server, no GL.
# viewer_wall_tests: wall tiles of a shared session (a lead in the test) rendered by the real viewer
# and joined, against one full-size render.
# viewer_reconnect_tests: the SceneStream across a server killed and restarted on its port.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
ts_add_test_binary(viewer_e2e_tests LABEL render
  SOURCES viewer_e2e_test.cpp viewer_live_test.cpp
  LIBS ts::import ts::store ts_viewer_lib ts_test_support PkgConfig::STB)
target_compile_definitions(viewer_e2e_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                    TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
add_dependencies(viewer_e2e_tests tunnelsight-server tunnelsight-viewer)

ts_add_test_binary(viewer_playback_tests LABEL render
  SOURCES viewer_playback_test.cpp
  LIBS ts::import ts::store ts_viewer_lib ts_test_support)
target_compile_definitions(viewer_playback_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(viewer_playback_tests tunnelsight-server)

ts_add_test_binary(viewer_logic_tests LABEL render
  SOURCES viewer_logic_test.cpp viewer_wall_logic_test.cpp viewer_readout_test.cpp viewer_live_edge_test.cpp
  LIBS ts_viewer_logic ts_test_support)

ts_add_test_binary(viewer_wall_tests LABEL render
  SOURCES viewer_wall_test.cpp
  LIBS ts::import ts::store ts_client ts_test_support PkgConfig::STB)
target_compile_definitions(viewer_wall_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                     TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
add_dependencies(viewer_wall_tests tunnelsight-server tunnelsight-viewer)

ts_add_test_binary(viewer_reconnect_tests LABEL render
  SOURCES viewer_reconnect_test.cpp
  LIBS ts::import ts::store ts_viewer_lib ts_test_support)
target_compile_definitions(viewer_reconnect_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(viewer_reconnect_tests tunnelsight-server)

# viewer_sensor_tests: the sensor panel's data path against the real server: a picked sensor's
# series equals the samples the bundle stored.
ts_add_test_binary(viewer_sensor_tests LABEL render
  SOURCES viewer_sensor_test.cpp
  LIBS ts::import ts::store ts_viewer_sensors ts_test_support)
target_compile_definitions(viewer_sensor_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>")
add_dependencies(viewer_sensor_tests tunnelsight-server)

# viewer_uncertainty_tests: the uncertainty view (issue 14) through the real viewer on the real
# server: the CO section hatched far from the analysers and not at them, the click readout's
# sources and "± error".
ts_add_test_binary(viewer_uncertainty_tests LABEL render
  SOURCES viewer_uncertainty_test.cpp
  LIBS ts::import ts::store ts_test_support PkgConfig::STB)
target_compile_definitions(viewer_uncertainty_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                            TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
add_dependencies(viewer_uncertainty_tests tunnelsight-server tunnelsight-viewer)

# viewer_xt_tests: the analysis panels (issue 18) from hand-made server answers: the x–t panel's
# image, curves, marks and clicks, a point's history plot, their CSVs; no server, no GL.
ts_add_test_binary(viewer_xt_tests LABEL render
  SOURCES viewer_xt_test.cpp
  LIBS ts_viewer_analysis ts_test_support)

# viewer_compare_logic_tests: the split view's clock, camera, follower, halves, wall halves, the
# difference scale and throttle, --compare and --since-ignition (issue 18); no server, no GL.
ts_add_test_binary(viewer_compare_logic_tests LABEL render
  SOURCES viewer_compare_logic_test.cpp
  LIBS ts_viewer_logic ts_test_support)

# viewer_compare_tests: the split view end to end (issue 18): the sample stored twice with
# different ignitions, the real server, the real viewer offscreen with --compare; the sensor
# comparison's data path against the server.
ts_add_test_binary(viewer_compare_tests LABEL render
  SOURCES viewer_compare_test.cpp
  LIBS ts::import ts::store ts_viewer_sensors ts_test_support PkgConfig::STB)
target_compile_definitions(viewer_compare_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                        TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
add_dependencies(viewer_compare_tests tunnelsight-server tunnelsight-viewer)

# viewer_xt_e2e_tests: the analysis panels through the real viewer on the real server: --front-out's
# PNG and CSVs (the server's own front), the panel over the frame's bottom, --click --history-out.
ts_add_test_binary(viewer_xt_e2e_tests LABEL render
  SOURCES viewer_xt_e2e_test.cpp
  LIBS ts::import ts::store ts_client ts_viewer_logic ts_test_support PkgConfig::STB)
target_compile_definitions(viewer_xt_e2e_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                       TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
add_dependencies(viewer_xt_e2e_tests tunnelsight-server tunnelsight-viewer)
