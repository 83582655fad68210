# viewer_e2e_tests: a database made from the Memorial Tunnel sample, the real tunnelsight-server on
# 127.0.0.1:0 and the real tunnelsight-viewer rendering offscreen PNGs, read back and measured.
# Under ctest, run with DISPLAY set (Xvfb); one case removes DISPLAY on purpose (headless EGL).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
ts_add_test_binary(viewer_e2e_tests LABEL render
  SOURCES viewer_e2e_test.cpp
  LIBS ts::import ts::store ts_viewer_lib ts_test_support PkgConfig::STB)
target_compile_definitions(viewer_e2e_tests PRIVATE TS_SERVER_BIN="$<TARGET_FILE:tunnelsight-server>"
                                                    TS_VIEWER_BIN="$<TARGET_FILE:tunnelsight-viewer>")
add_dependencies(viewer_e2e_tests tunnelsight-server tunnelsight-viewer)
