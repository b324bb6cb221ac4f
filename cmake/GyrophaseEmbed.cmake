# gyrophase_embed(<target> NAMESPACE <ns> FILES <file>...)
# Embeds text files (shaders, the default scene) into <target> at build time. For each file
# "dir/name.ext" the generated header "embedded/<ns>.h" declares
#   std::string_view <ns>::name_ext();   // the file's bytes
# and a lookup by file name: std::string_view <ns>::Find(std::string_view name) ("" if absent).
# Regenerated whenever a listed file changes.
set(GYROPHASE_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/GyrophaseEmbedRun.cmake")

function(gyrophase_embed target)
  cmake_parse_arguments(ARG "" "NAMESPACE" "FILES" ${ARGN})
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/embedded")
  set(header "${out_dir}/${ARG_NAMESPACE}.h")
  set(source "${out_dir}/${ARG_NAMESPACE}.cpp")
  add_custom_command(
    OUTPUT "${header}" "${source}"
    COMMAND ${CMAKE_COMMAND} -DNAMESPACE=${ARG_NAMESPACE} "-DFILES=${ARG_FILES}"
            -DHEADER=${header} -DSOURCE=${source} -P "${GYROPHASE_EMBED_SCRIPT}"
    DEPENDS ${ARG_FILES} "${GYROPHASE_EMBED_SCRIPT}"
    COMMENT "Embedding ${ARG_NAMESPACE}" VERBATIM)
  target_sources(${target} PRIVATE "${source}" "${header}")
  target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()
