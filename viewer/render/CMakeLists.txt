# ts::render: the OpenGL 3.3 renderer. Scene pieces (src/) see only the backend-neutral interface
# of include/ts/render/renderer.h; the OpenGL backend lives in gl/. Knows nothing of the wire.
add_library(ts_render STATIC
  src/camera.cpp
  src/colour_map.cpp
  src/cross_section.cpp
  src/fire_box.cpp
  src/hatching.cpp
  src/flame_particles.cpp
  src/lighting.cpp
  src/plot_canvas.cpp
  src/particle_draw.cpp
  src/render_options.cpp
  src/scene.cpp
  src/screen_bounds.cpp
  src/sensor_marks.cpp
  src/shader_spec.cpp
  src/smoke_optics.cpp
  src/smoke_slices.cpp
  src/surface_geometry.cpp
  src/tunnel_grading.cpp
  src/tunnel_mesh.cpp
  src/tunnel_scene.cpp
  src/visibility_markers.cpp
  src/volume_layer.cpp
  gl/gl_image_texture.cpp
  gl/gl_mesh.cpp
  gl/gl_present.cpp
  gl/gl_program.cpp
  gl/gl_renderer.cpp
  gl/gl_target.cpp)
add_library(ts::render ALIAS ts_render)
target_include_directories(ts_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/gl)
target_compile_features(ts_render PUBLIC cxx_std_20)
target_link_libraries(ts_render PUBLIC ts::base glm::glm PRIVATE OpenGL::GL ts::shaders fmt::fmt ts_warnings)

# tunnelsight-image-diff: mean and largest pixel difference of two renders of a frame (the fast
# path against --quality full, docs/bench/viewer-frame-rate.md).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(tunnelsight-image-diff tools/image_diff.cpp)
target_link_libraries(tunnelsight-image-diff PRIVATE PkgConfig::STB)
