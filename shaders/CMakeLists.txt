# ts::shaders: the viewer's GLSL sources, embedded into the binary at build time so that it can
# move; the files stay real GLSL. Programs are declared (attributes, uniforms) in
# viewer/render/src/shader_spec.cpp.
ts_embed_files(TARGET ts_shaders NAMESPACE ts::shaders HEADER shaders.h FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/fire_box.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke.frag)
add_library(ts::shaders ALIAS ts_shaders)
