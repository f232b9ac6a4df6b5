# The core library holds everything but main(), so tests link the same code the binary runs.
file(GLOB_RECURSE TEXBENCH_SHADER_FILES CONFIGURE_DEPENDS
     RELATIVE "${PROJECT_SOURCE_DIR}/shaders" "${PROJECT_SOURCE_DIR}/shaders/*")
list(FILTER TEXBENCH_SHADER_FILES EXCLUDE REGEX "(^|/)\\.")
set(TEXBENCH_SHADER_FILES ${TEXBENCH_SHADER_FILES} PARENT_SCOPE)
texbench_embed_files(texbench_shaders "${PROJECT_SOURCE_DIR}/shaders" embeddedShaderFiles ${TEXBENCH_SHADER_FILES})
# The history page's style and script (texbench history page writes them inline).
texbench_embed_files(texbench_history_page "${CMAKE_CURRENT_SOURCE_DIR}/history/page" embeddedHistoryPageFiles
                     history.css history.js)

# The techniques are data: every folder under shaders/techniques/ (its technique.toml and GLSL,
# embedded above) is a built-in, read at start through the loader a user's folder goes through
# (techniques/manifest.hpp). Adding a built-in is adding a folder.

add_library(texbench_core STATIC
  analysis/claims.cpp
  analysis/frontier.cpp
  analysis/frontier_claims.cpp
  analysis/frontier_sources.cpp
  compile/compile_claims.cpp
  compile/compile_files.cpp
  compile/compile_gate.cpp
  compile/compile_gate_report.cpp
  compile/compile_launch.cpp
  compile/compile_rows.cpp
  compile/compile_worker.cpp
  compile/compiler_notes.cpp
  compile/mobile_notes.cpp
  compile/pixel_estimate.cpp
  compile/stage_of_gl.cpp
  compile/step_costs.cpp
  compile/target_context.cpp
  compile/targets.cpp
  compile/vendor_cost.cpp
  compile/vulkan/spirv_bindings.cpp
  compile/vulkan/spirv_build.cpp
  compile/vulkan/spirv_reflect.cpp
  compile/vulkan/vk_device.cpp
  compile/vulkan/vk_pipeline.cpp
  compile/vulkan/vulkan_rows.cpp
  compile/vulkan/vulkan_target.cpp
  compile/vulkan/vulkan_worker.cpp
  suite/fits.cpp
  core/child_process.cpp
  core/cpu_placement.cpp
  core/embedded_files.cpp
  core/errors.cpp
  core/frame_size.cpp
  core/input_file.cpp
  core/allocator.cpp
  core/machine_load.cpp
  core/memory_budget.cpp
  core/parse.cpp
  core/pattern.cpp
  core/stop_signal.cpp
  core/turns.cpp
  gate/comparison.cpp
  gate/rule.cpp
  gate/sequential.cpp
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
  gl/draw_limits.cpp
  gl/egl_context.cpp
  gl/gpu_mesh.cpp
  gl/handles.cpp
  gl/offscreen_target.cpp
  gl/osmesa_context.cpp
  gl/program.cpp
  gl/query_wait.cpp
  gl/shader_assembly.cpp
  gl/shader_log.cpp
  gl/texture_upload.cpp
  analysis/claims_report.cpp
  analysis/frontier_report.cpp
  gate/compare_report.cpp
  report/csv.cpp
  report/csv_reader.cpp
  report/fits_report.cpp
  report/json_input.cpp
  report/json_report.cpp
  report/machine.cpp
  report/meta_check.cpp
  report/run_merge.cpp
  report/run_reader.cpp
  report/run_writer.cpp
  report/stack.cpp
  matrix/matrix_report.cpp
  matrix/matrix.cpp
  matrix/findings.cpp
  core/atomic_file.cpp
  history/change_points.cpp
  history/history_changes.cpp
  history/history_db.cpp
  history/history_git.cpp
  history/history_page.cpp
  history/history_record.cpp
  history/history_report.cpp
  render/camera.cpp
  render/fidelity.cpp
  render/patch_draws.cpp
  render/render_once.cpp
  render/scene.cpp
  render/step_count.cpp
  render/work_counts.cpp
  render/technique_program.cpp
  suite/config_spec.cpp
  runner/input_cache.cpp
  runner/launched_run.cpp
  runner/runner.cpp
  runner/schedule.cpp
  suite/relative_cost.cpp
  suite/summary.cpp
  suite/suites.cpp
  techniques/loop_defines.cpp
  techniques/manifest.cpp
  techniques/registry.cpp
  techniques/technique.cpp
  textures/cone_map.cpp
  textures/cone_map_cache.cpp
  textures/derived_maps.cpp
  textures/image_diff.cpp
  textures/image_io.cpp
  textures/image_module.cpp
  textures/noise.cpp
  textures/procedural.cpp
  textures/texture_source.cpp
  timing/distributions.cpp
  timing/frame_clock.cpp
  timing/statistics.cpp
  timing/timer_calibration.cpp
  timing/timer_trust.cpp
  $<TARGET_OBJECTS:texbench_shaders>
  $<TARGET_OBJECTS:texbench_history_page>)
target_include_directories(texbench_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(texbench_core PUBLIC TEXBENCH_VERSION="${PROJECT_VERSION}")
# The build type as configured, recorded in every run's meta.json; only machine.cpp sees it.
set_source_files_properties(report/machine.cpp PROPERTIES COMPILE_DEFINITIONS
  "TEXBENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
# The commit, taken at every build rather than at configure time (the script says why): the
# target always runs and rewrites build_commit.cpp only when the commit or its dirtiness changed.
set(build_commit_cpp "${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp")
add_custom_target(texbench_build_commit
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DOUT=${build_commit_cpp}"
          -P "${PROJECT_SOURCE_DIR}/cmake/build_commit_script.cmake"
  BYPRODUCTS "${build_commit_cpp}"
  VERBATIM)
target_sources(texbench_core PRIVATE "${build_commit_cpp}")
add_dependencies(texbench_core texbench_build_commit)
# Test only, never set by scripts/build: TECHNIQUE:N gives that technique's fragment shader N
# more dependent multiply-adds per pixel (the hook is in common/steep.frag, so pom or steep), a code
# change of known cost to measure the gate against (docs/gate.md, "What it catches"). Such a
# build says so in every meta.json (machine.cpp).
set(TEXBENCH_TEST_EXTRA_ALU "" CACHE STRING "Test only: pom:N or steep:N, N extra ALU steps per pixel")
if(TEXBENCH_TEST_EXTRA_ALU)
  if(NOT TEXBENCH_TEST_EXTRA_ALU MATCHES "^(pom|steep):[1-9][0-9]*$")
    message(FATAL_ERROR "TEXBENCH_TEST_EXTRA_ALU '${TEXBENCH_TEST_EXTRA_ALU}': use pom:N or steep:N with N above 0")
  endif()
  string(REPLACE ":" ";" extra_alu "${TEXBENCH_TEST_EXTRA_ALU}")
  list(GET extra_alu 0 extra_alu_technique)
  list(GET extra_alu 1 extra_alu_steps)
  set_property(SOURCE render/technique_program.cpp report/machine.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    "TEXBENCH_TEST_EXTRA_ALU_TECHNIQUE=\"${extra_alu_technique}\"" "TEXBENCH_TEST_EXTRA_ALU_STEPS=${extra_alu_steps}")
endif()
# scripts/plot is found where the source tree was (texbench run --plots).
set_source_files_properties(cli/plot_step.cpp PROPERTIES COMPILE_DEFINITIONS
  "TEXBENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(texbench_core
  PUBLIC glad_gl glm::glm
  PRIVATE Vulkan::Vulkan PkgConfig::SPIRV_CROSS_C ${TEXBENCH_GLSLANG_LIBRARIES}
          OpenGL::EGL PkgConfig::RE2 tinyobjloader::tinyobjloader Threads::Threads ${CMAKE_DL_LIBS}
          nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus SQLite::SQLite3)
# glslang's static libraries are built without RTTI, so UBSan's vptr check (which reads a
# polymorphic object's typeinfo) cannot link against its classes: off for the one file that
# holds them, built apart from the unity batches so the others keep it (the fuzz build too).
if(TEXBENCH_SANITIZE OR TEXBENCH_FUZZ)
  set_source_files_properties(compile/vulkan/spirv_build.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                              COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()
# -Wno-missing-field-initializers: plain data is built with designated initialisers that leave
# the fields they do not use at their defaults on purpose, which GCC 12 warns of anyway.
target_compile_options(texbench_core PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion -Wno-missing-field-initializers)

add_executable(texbench
  cli/main.cpp
  cli/ab_command.cpp
  cli/check_command.cpp
  cli/claims_command.cpp
  cli/compare_command.cpp
  cli/history_command.cpp
  cli/compile_command.cpp
  cli/frontier_command.cpp
  cli/context_options.cpp
  cli/info_command.cpp
  cli/inspect_command.cpp
  cli/list_command.cpp
  cli/matrix_command.cpp
  cli/merge_command.cpp
  cli/new_technique_command.cpp
  cli/parse_errors.cpp
  cli/plot_step.cpp
  cli/render_command.cpp
  cli/run_command.cpp
  cli/run_options.cpp
  cli/scene_options.cpp
  cli/shaders_command.cpp
  cli/stacks.cpp
  cli/technique_options.cpp)
target_link_libraries(texbench PRIVATE texbench_core CLI11::CLI11 nlohmann_json::nlohmann_json)

# OpenImageIO behind texbench's image module, loaded when an image file is first touched
# (textures/image_module.hpp): linked into texbench, its 260 libraries cost every start 0.41 s
# and 130 MB. Made beside the executable (where texbench looks first, and where scripts/gate and
# bisect-perf copy it with a cached build); the test executables find it where it was built.
add_library(texbench_image MODULE textures/oiio_codec.cpp)
target_include_directories(texbench_image PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texbench_image PRIVATE PkgConfig::OpenImageIO)
set_target_properties(texbench_image PROPERTIES PREFIX "lib" OUTPUT_NAME texbench_image
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
target_compile_options(texbench_image PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
target_compile_definitions(texbench_core PRIVATE
  TEXBENCH_IMAGE_MODULE_BUILT_AT="${CMAKE_CURRENT_BINARY_DIR}/libtexbench_image.so")
# Every executable that reads or writes images needs the module built: texbench and the tests.
add_dependencies(texbench_core texbench_image)
target_compile_options(texbench PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
# GCC 12 misreads `"literal" + std::string` (operator+ inserting at 0) as an overlapping memcpy
# of 2^63 bytes once inlined at -O2 (GCC bugs 105329 and 105651): a false positive at a
# dozen sites that would be the release build's only warnings, so it is off for GCC 12 alone.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(texbench_core PRIVATE -Wno-restrict)
  target_compile_options(texbench PRIVATE -Wno-restrict)
endif()
if(TEXBENCH_WERROR)
  target_compile_options(texbench_core PRIVATE -Werror)
  target_compile_options(texbench PRIVATE -Werror)
endif()
