# The core library holds everything but main(), so tests link the same code the binary runs.
file(GLOB_RECURSE TEXBENCH_SHADER_FILES CONFIGURE_DEPENDS
     RELATIVE "${PROJECT_SOURCE_DIR}/shaders" "${PROJECT_SOURCE_DIR}/shaders/*")
list(FILTER TEXBENCH_SHADER_FILES EXCLUDE REGEX "(^|/)\\.")
set(TEXBENCH_SHADER_FILES ${TEXBENCH_SHADER_FILES} PARENT_SCOPE)
texbench_embed_files(texbench_shaders "${PROJECT_SOURCE_DIR}/shaders" ${TEXBENCH_SHADER_FILES})

add_library(texbench_core STATIC
  analysis/claims.cpp
  analysis/fits.cpp
  core/child_process.cpp
  core/embedded_files.cpp
  core/errors.cpp
  core/memory_budget.cpp
  core/parse.cpp
  core/stop_signal.cpp
  core/turns.cpp
  gate/comparison.cpp
  gate/rule.cpp
  geometry/mapping.cpp
  geometry/mesh.cpp
  geometry/mesh_source.cpp
  geometry/obj_import.cpp
  geometry/obj_validate.cpp
  geometry/shapes.cpp
  geometry/tangents.cpp
  gl/backend.cpp
  gl/capabilities.cpp
  gl/context.cpp
  gl/debug_log.cpp
  gl/egl_context.cpp
  gl/gpu_mesh.cpp
  gl/handles.cpp
  gl/offscreen_target.cpp
  gl/osmesa_context.cpp
  gl/program.cpp
  gl/shader_assembly.cpp
  gl/shader_log.cpp
  gl/texture_upload.cpp
  report/claims_report.cpp
  report/compare_report.cpp
  report/csv.cpp
  report/csv_reader.cpp
  report/fits_report.cpp
  report/json_report.cpp
  report/machine.cpp
  report/run_merge.cpp
  report/run_reader.cpp
  report/run_writer.cpp
  report/stack.cpp
  report/matrix_report.cpp
  matrix/matrix.cpp
  matrix/findings.cpp
  core/atomic_file.cpp
  render/camera.cpp
  render/fidelity.cpp
  render/render_once.cpp
  render/scene.cpp
  render/step_count.cpp
  render/work_counts.cpp
  render/technique_program.cpp
  suite/config_spec.cpp
  suite/runner.cpp
  suite/summary.cpp
  suite/suites.cpp
  techniques/bump.cpp
  techniques/cone.cpp
  techniques/displacement.cpp
  techniques/emboss.cpp
  techniques/gouraud.cpp
  techniques/loop_defines.cpp
  techniques/normal.cpp
  techniques/null.cpp
  techniques/parallax.cpp
  techniques/phong.cpp
  techniques/pom.cpp
  techniques/procedural.cpp
  techniques/registry.cpp
  techniques/relief.cpp
  techniques/steep.cpp
  techniques/technique.cpp
  techniques/tess_displacement.cpp
  techniques/texture.cpp
  textures/cone_map.cpp
  textures/derived_maps.cpp
  textures/image_diff.cpp
  textures/image_io.cpp
  textures/noise.cpp
  textures/procedural.cpp
  textures/texture_source.cpp
  timing/distributions.cpp
  timing/frame_timer.cpp
  timing/statistics.cpp
  timing/timer_calibration.cpp
  timing/timer_trust.cpp
  $<TARGET_OBJECTS:texbench_shaders>)
target_include_directories(texbench_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The commit and build type as configured: recorded in every run's meta.json.
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE TEXBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TEXBENCH_GIT_COMMIT)
  set(TEXBENCH_GIT_COMMIT "unknown")
endif()
target_compile_definitions(texbench_core PUBLIC TEXBENCH_VERSION="${PROJECT_VERSION}")
# Only machine.cpp sees them, so a new commit rebuilds one file.
set_source_files_properties(report/machine.cpp PROPERTIES COMPILE_DEFINITIONS
  "TEXBENCH_GIT_COMMIT=\"${TEXBENCH_GIT_COMMIT}\";TEXBENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
# scripts/plot is found where the source tree was (texbench run --plots).
set_source_files_properties(cli/plot_step.cpp PROPERTIES COMPILE_DEFINITIONS
  "TEXBENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(texbench_core
  PUBLIC glad_gl glm::glm
  PRIVATE OpenGL::EGL PkgConfig::OSMESA PkgConfig::OpenImageIO tinyobjloader::tinyobjloader Threads::Threads
          nlohmann_json::nlohmann_json)
target_compile_options(texbench_core PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion)

add_executable(texbench
  cli/main.cpp
  cli/ab_command.cpp
  cli/claims_command.cpp
  cli/compare_command.cpp
  cli/context_options.cpp
  cli/info_command.cpp
  cli/launched_run.cpp
  cli/inspect_command.cpp
  cli/list_command.cpp
  cli/matrix_command.cpp
  cli/merge_command.cpp
  cli/plot_step.cpp
  cli/render_command.cpp
  cli/run_command.cpp
  cli/run_options.cpp
  cli/scene_options.cpp
  cli/shaders_command.cpp
  cli/stacks.cpp)
target_link_libraries(texbench PRIVATE texbench_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(texbench PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
