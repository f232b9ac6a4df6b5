# Embeds text files (the GLSL under shaders/, the history page's script) into a generated C++
# source, so the binary finds them wherever it is run from: `function` (declared in
# core/embedded_files.hpp) returns the table. Regenerated whenever any embedded file changes.
function(texbench_embed_files target base_dir function)
  set(files ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/embedded_${target}.cpp")
  set(abs_files)
  foreach(f IN LISTS files)
    list(APPEND abs_files "${base_dir}/${f}")
  endforeach()
  add_custom_command(
    OUTPUT "${out}"
    COMMAND "${CMAKE_COMMAND}" -DOUT=${out} -DBASE=${base_dir} "-DFILES=${files}" -DFUNCTION=${function}
            -P "${PROJECT_SOURCE_DIR}/cmake/embed_files_script.cmake"
    DEPENDS ${abs_files} "${PROJECT_SOURCE_DIR}/cmake/embed_files_script.cmake"
    COMMENT "Embedding ${target} files"
    VERBATIM)
  add_library(${target} OBJECT "${out}")
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/bench")
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
