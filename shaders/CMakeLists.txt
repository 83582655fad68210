# ts::shaders: the viewer's GLSL sources, embedded into the binary at build time so that it can
# move; the files stay real GLSL. Programs are declared (attributes, uniforms) in
# viewer/render/src/shader_spec.cpp, which also expands the stages' `#include "x.glsl"` lines
# (the pieces two stages or programs share).
ts_embed_files(TARGET ts_shaders NAMESPACE ts::shaders HEADER shaders.h FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/fire_box.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/flame.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/flame.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_section.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_section.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/particles.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/particles.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/composite.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/composite.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/markers.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/burning.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/gamma.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/lamps.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/noise.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel_light.glsl)
add_library(ts::shaders ALIAS ts_shaders)

# Every stage is compiled and linked against a real driver by the render tests (shader_test.cpp),
# after its #include lines are expanded; a reference compiler would not know them.
