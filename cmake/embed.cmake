# ts_embed_files(TARGET target NAMESPACE ns FILES f1 f2 ...)
# Generates a .cpp holding each file's bytes and a header declaring
#   namespace <ns> { struct EmbeddedFile { std::string_view name; std::string_view data; };
#                    std::span<const EmbeddedFile> Files(); }
# where name is the file's base name. The files are re-embedded whenever they change.
set(TS_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_files.cmake)

function(ts_embed_files)
  cmake_parse_arguments(ARG "" "TARGET;NAMESPACE;HEADER" "FILES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/embedded)
  set(out_cpp ${out_dir}/${ARG_TARGET}_embedded.cpp)
  set(out_h ${out_dir}/${ARG_HEADER})
  add_custom_command(
    OUTPUT ${out_cpp} ${out_h}
    COMMAND ${CMAKE_COMMAND} -DOUT_CPP=${out_cpp} -DOUT_H=${out_h} -DNAMESPACE=${ARG_NAMESPACE}
            "-DFILES=${ARG_FILES}" -P ${TS_EMBED_SCRIPT}
    DEPENDS ${ARG_FILES} ${TS_EMBED_SCRIPT}
    COMMENT "Embedding ${ARG_TARGET} files"
    VERBATIM)
  add_library(${ARG_TARGET} STATIC ${out_cpp} ${out_h})
  target_include_directories(${ARG_TARGET} PUBLIC ${out_dir})
  target_compile_features(${ARG_TARGET} PUBLIC cxx_std_20)
endfunction()
