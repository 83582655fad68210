# render_tests: the renderer against a real OpenGL context (a hidden GLFW window; run under Xvfb:
# without DISPLAY the drawing tests fail, saying so), plus the viewer's pure logic.
ts_add_test_binary(render_tests LABEL render
  SOURCES gl_test_context.cpp shader_test.cpp camera_test.cpp smoke_slices_test.cpp scene_render_test.cpp
          viewer_options_test.cpp playback_test.cpp convert_test.cpp
  LIBS ts::render ts_viewer_lib glfw)

# render_effects_tests: the rendering effects (smoke optics, colour maps, flames, lamps) with only
# ts::render: pure logic, plus pictures drawn with a real context like render_tests; the
# uncertainty hatching against its pure twin.
ts_add_test_binary(render_effects_tests LABEL render
  SOURCES gl_test_context.cpp colour_map_test.cpp smoke_optics_test.cpp flame_particles_test.cpp lighting_test.cpp
          effects_render_test.cpp markers_render_test.cpp quality_render_test.cpp
          tunnel_grading_test.cpp volume_layer_test.cpp hatching_render_test.cpp visibility_check_render_test.cpp
  LIBS ts::render glfw)


# viewer_layout_tests: the window's panel layout, the command line's ranges against an
# experiment and the HUD's model-scale text: pure logic, no GL, no server.
ts_add_test_binary(viewer_layout_tests LABEL unit
  SOURCES panel_layout_test.cpp experiment_checks_test.cpp scale_text_test.cpp
  LIBS ts_viewer_logic)
