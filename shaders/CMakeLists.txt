# ts::shaders: the viewer's GLSL sources, embedded into the binary at build time so that it can
# move; the files stay real GLSL. Programs are declared (attributes, uniforms) in
# viewer/render/src/shader_spec.cpp.
ts_embed_files(TARGET ts_shaders NAMESPACE ts::shaders HEADER shaders.h FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/tunnel.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/fire_box.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_section.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_section.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/particles.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/particles.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/composite.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/composite.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/markers.frag)
add_library(ts::shaders ALIAS ts_shaders)

# Where the reference compiler is installed, each file is also checked on its own (the render tests
# check them as linked programs against a real driver either way).
if(BUILD_TESTING)
  find_program(TS_GLSLANG_VALIDATOR glslangValidator)
  if(TS_GLSLANG_VALIDATOR)
    foreach(stage tunnel.vert tunnel.frag fire_box.frag smoke.vert smoke.frag cross_section.vert cross_section.frag
                  particles.vert particles.frag composite.vert composite.frag markers.frag)
      add_test(NAME glslang.${stage} COMMAND ${TS_GLSLANG_VALIDATOR} ${CMAKE_CURRENT_SOURCE_DIR}/${stage})
      set_tests_properties(glslang.${stage} PROPERTIES LABELS render)
    endforeach()
  endif()
endif()
