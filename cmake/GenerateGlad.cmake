# Generates the GL loader with Debian's python3-glad at configure time, into the build tree.
# Nothing generated is committed; the API version and the extension list below are the only
# inputs, so the loader cannot drift from a hand-kept function list.
set(TEXBENCH_GL_EXTENSIONS
    GL_KHR_debug
    GL_ARB_tessellation_shader
    GL_ARB_get_program_binary
    GL_ARB_timer_query
    GL_ARB_pipeline_statistics_query
    GL_ARB_texture_filter_anisotropic
    GL_EXT_texture_filter_anisotropic)

function(texbench_generate_glad target)
  # Debian's glad lives in /usr/bin/python3's site-packages; a pyenv python on PATH lacks it.
  find_program(TEXBENCH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT TEXBENCH_SYSTEM_PYTHON)
    message(FATAL_ERROR "texbench: /usr/bin/python3 not found; run scripts/setup")
  endif()
  set(out "${CMAKE_BINARY_DIR}/generated/glad")
  list(JOIN TEXBENCH_GL_EXTENSIONS "," extensions)
  set(stamp_content "gl:core=4.5;${extensions}")
  set(stamp "${out}/.inputs")
  if(EXISTS "${stamp}")
    file(READ "${stamp}" previous)
  endif()
  if(NOT EXISTS "${out}/src/gl.c" OR NOT previous STREQUAL stamp_content)
    # --reproducible: use the XML specs bundled with the package, never the network.
    execute_process(
      COMMAND "${TEXBENCH_SYSTEM_PYTHON}" -m glad --quiet --reproducible
              --api gl:core=4.5 --extensions "${extensions}" --out-path "${out}" c
      RESULT_VARIABLE rc
      ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "texbench: glad failed to generate the GL loader (${err}); "
                          "install python3-glad with scripts/setup")
    endif()
    file(WRITE "${stamp}" "${stamp_content}")
  endif()
  add_library(${target} STATIC "${out}/src/gl.c")
  target_include_directories(${target} SYSTEM PUBLIC "${out}/include")
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
