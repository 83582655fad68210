# viewer_e2e_tests: a database made from the Memorial Tunnel sample, the real tunnelsight-server on
# 127.0.0.1:0 and the real tunnelsight-viewer rendering offscreen PNGs and MP4s (read back with stb
# and ffprobe), its clicks answered by the server. Under ctest, run with DISPLAY set (Xvfb); one
# case removes DISPLAY on purpose (headless EGL).
# viewer_playback_tests: the viewer's SceneStream on that server's playback clock.
# viewer_logic_tests: tours, the walk and clicks, no server, no GL.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
ts_add_test_binary(viewer_e2e_tests LABEL render
  SOURCES viewer_e2e_test.cpp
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
  SOURCES viewer_logic_test.cpp
  LIBS ts_viewer_logic)
