include(GoogleTest)

# Fuzz targets (tests/fuzz/): every parser of outside input. In a libFuzzer build (clang,
# TEXBENCH_FUZZ: scripts/fuzz) they are fuzzers and nothing else is built; in every other build
# they are replayed over their committed corpus and crashers as ordinary tests (label fuzz).
set(TEXBENCH_FUZZ_TARGETS obj suite run_dir image compile_run values manifest history nouveau_notes tiler_notes vulkan_stats
    frontier compile_json)
if(TEXBENCH_FUZZ)
  foreach(target IN LISTS TEXBENCH_FUZZ_TARGETS)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE texbench_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()
foreach(target IN LISTS TEXBENCH_FUZZ_TARGETS)
  add_executable(replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(replay_${target} PRIVATE texbench_core)
  add_test(NAME fuzz.replay_${target} COMMAND replay_${target} "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}")
  set_tests_properties(fuzz.replay_${target} PROPERTIES LABELS fuzz)
endforeach()

# unit: no GL at all. gl: headless GL on llvmpipe through both backends. cli: the binary end to
# end. shaders: Debian's glslangValidator on every GLSL file. Labels select them: ctest -L unit.
add_executable(texbench_unit_tests
  unit/test_backend.cpp
  unit/test_capabilities.cpp
  unit/test_patch_draws.cpp
  unit/test_file_set.cpp
  unit/test_change_points.cpp
  unit/test_child_process.cpp
  unit/test_compile.cpp
  unit/test_mobile_notes.cpp
  unit/test_spirv.cpp
  unit/test_distributions.cpp
  unit/test_embedded_files.cpp
  unit/test_errors.cpp
  unit/test_gate.cpp
  unit/test_handles.cpp
  unit/test_history_db.cpp
  unit/test_image_diff.cpp
  unit/test_inputs.cpp
  unit/test_machine_load.cpp
  unit/test_mapping.cpp
  unit/test_claims.cpp
  unit/test_frontier.cpp
  unit/test_fits.cpp
  unit/test_relative_cost.cpp
  unit/test_matrix.cpp
  unit/test_obj.cpp
  unit/test_reports.cpp
  unit/test_run_files.cpp
  unit/test_shader_log.cpp
  unit/test_shapes.cpp
  unit/test_stack.cpp
  unit/test_statistics.cpp
  unit/test_suites.cpp
  unit/test_tangents.cpp
  unit/test_manifest.cpp
  unit/test_techniques.cpp
  unit/test_textures.cpp
  unit/test_turns.cpp
  unit/test_sequential.cpp
  unit/test_timer_trust.cpp)
target_link_libraries(texbench_unit_tests PRIVATE texbench_core GTest::gtest_main SQLite::SQLite3)
target_include_directories(texbench_unit_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(texbench_unit_tests TEST_PREFIX "unit." PROPERTIES LABELS unit
                     DISCOVERY_TIMEOUT 120)  # a sanitizer build lists its tests slowly

add_executable(texbench_gl_tests
  gl/test_context.cpp
  gl/test_rendering.cpp
  gl/test_program.cpp
  gl/test_query_clock.cpp
  gl/test_golden.cpp
  gl/test_relief_shadow.cpp
  gl/test_step_count.cpp
  gl/test_technique_folders.cpp
  gl/test_techniques.cpp
  gl/test_timer_calibration.cpp
  gl/test_uploads.cpp
  gl/test_work_counts.cpp)
target_link_libraries(texbench_gl_tests PRIVATE texbench_core GTest::gtest_main)
target_include_directories(texbench_gl_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(texbench_gl_tests PRIVATE
  TEXBENCH_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/failures"
  TEXBENCH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/golden"
  TEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The CPU oracles march millions of samples; optimise them even in debug builds.
set_source_files_properties(gl/test_relief_shadow.cpp gl/test_step_count.cpp PROPERTIES COMPILE_OPTIONS "-O2")
gtest_discover_tests(texbench_gl_tests TEST_PREFIX "gl." PROPERTIES LABELS gl
                     DISCOVERY_TIMEOUT 120)  # a sanitizer build lists its tests slowly

add_executable(texbench_cli_tests
  cli/run_command.cpp
  cli/test_ab.cpp
  cli/test_claims.cpp
  cli/test_cli_errors.cpp
  cli/test_compare.cpp
  cli/test_compile.cpp
  cli/test_mobile.cpp
  cli/test_frontier.cpp
  cli/test_disk_full.cpp
  cli/test_hardening.cpp
  cli/test_hardening_third.cpp
  cli/test_hardening_fourth.cpp
  cli/test_history.cpp
  cli/test_image_module.cpp
  cli/test_info.cpp
  cli/test_interleave.cpp
  cli/test_render.cpp
  cli/test_run.cpp
  cli/test_matrix.cpp
  cli/test_query_clock.cpp
  cli/test_run_processes.cpp
  cli/test_scene_inputs.cpp
  cli/test_technique_folders.cpp)
target_link_libraries(texbench_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                      SQLite::SQLite3)  # the history tests' hand edits, made as the probe made them
target_include_directories(texbench_cli_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(texbench_cli_tests PRIVATE TEXBENCH_BINARY="$<TARGET_FILE:texbench>"
  TEXBENCH_RUN_FIXTURE="${CMAKE_CURRENT_SOURCE_DIR}/data/runs/fixture"
  TEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(texbench_cli_tests texbench)
# The compile tests run Intel's drivers on Mesa's drm-shim, which does not read its platform
# under AddressSanitizer (every target then answers as Skylake: docs/compile.md): the sanitizer
# build's compile tests drive the release build's texbench, which scripts/test builds first.
if(TEXBENCH_SANITIZE)
  target_compile_definitions(texbench_cli_tests PRIVATE
    TEXBENCH_COMPILE_BINARY="${PROJECT_SOURCE_DIR}/build/release/bench/texbench")
else()
  target_compile_definitions(texbench_cli_tests PRIVATE TEXBENCH_COMPILE_BINARY="$<TARGET_FILE:texbench>")
endif()
gtest_discover_tests(texbench_cli_tests TEST_PREFIX "cli." TEST_FILTER "-History.TwentyCommits*:Interleave.AMachineThatSlows*:Ab.DuetDraws*"
                     PROPERTIES LABELS cli DISCOVERY_TIMEOUT 120)  # a sanitizer build lists its tests slowly
# The history of eighty runs judges frame times across about 60 s: alone, since another test on
# the second core for part of it moved an A/A config's level 27% (a clean-clone CI run).
gtest_discover_tests(texbench_cli_tests TEST_PREFIX "cli." TEST_FILTER "History.TwentyCommits*"
                     PROPERTIES LABELS cli RUN_SERIAL TRUE DISCOVERY_TIMEOUT 120)
# A spinner slows the run's own CPU halfway and the test reads the step in the speed index:
# alone, so that no other test's load makes a step of its own.
gtest_discover_tests(texbench_cli_tests TEST_PREFIX "cli." TEST_FILTER "Interleave.AMachineThatSlows*"
                     PROPERTIES LABELS cli RUN_SERIAL TRUE DISCOVERY_TIMEOUT 120)
# ab --duet needs two CPUs that nothing else takes: alone.
gtest_discover_tests(texbench_cli_tests TEST_PREFIX "cli." TEST_FILTER "Ab.DuetDraws*"
                     PROPERTIES LABELS cli RUN_SERIAL TRUE DISCOVERY_TIMEOUT 120)

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# Files that stand alone (no #include, no harness defines) are validated as they are; the
# technique programs are validated as assembled, every technique x form x shadow.
foreach(shader IN LISTS TEXBENCH_SHADER_FILES)
  if(shader MATCHES "\\.(vert|tesc|tese|geom|frag|comp)$")
    file(READ "${PROJECT_SOURCE_DIR}/shaders/${shader}" text)
    string(FIND "${text}" "#include" has_include)
    if(has_include EQUAL -1)
      add_test(NAME "shaders.${shader}"
               COMMAND "${GLSLANG_VALIDATOR}" "${PROJECT_SOURCE_DIR}/shaders/${shader}")
      set_tests_properties("shaders.${shader}" PROPERTIES LABELS shaders)
    endif()
  endif()
endforeach()
add_test(NAME shaders.every_technique_program
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/shaders/validate_programs.sh" "$<TARGET_FILE:texbench>"
                 "${GLSLANG_VALIDATOR}" "${CMAKE_CURRENT_BINARY_DIR}/assembled_shaders")
set_tests_properties(shaders.every_technique_program PROPERTIES LABELS shaders)

# plots: scripts/plot under Debian's python3 (matplotlib) on a recorded run.
add_test(NAME plots.scripts_plot
         COMMAND /usr/bin/python3 -m unittest -v test_plot
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/plots")
# The two-run page asks the build under test's `texbench compare` for its verdicts.
set_tests_properties(plots.scripts_plot PROPERTIES LABELS plots
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;TEXBENCH=$<TARGET_FILE:texbench>")

# browser: the report pages in Debian's chromium, headless, driven by puppeteer-core
# (scripts/setup --tests installs both).
add_test(NAME browser.report_pages
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/browser/test_pages.py" "$<TARGET_FILE:texbench>")
set_tests_properties(browser.report_pages PROPERTIES LABELS browser TIMEOUT 600)

# scripts: the user-facing scripts end to end on the build under test.
add_test(NAME scripts.matrix
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_matrix.sh" "$<TARGET_FILE:texbench>")
set_tests_properties(scripts.matrix PROPERTIES LABELS scripts TIMEOUT 300)

# scripts/rerun-spread on hand-made runs (no texbench needed).
add_test(NAME scripts.rerun_spread COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_rerun_spread.sh")
set_tests_properties(scripts.rerun_spread PROPERTIES LABELS scripts TIMEOUT 60)

add_test(NAME scripts.gate
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_gate.sh" "$<TARGET_FILE:texbench>")
set_tests_properties(scripts.gate PROPERTIES LABELS scripts TIMEOUT 600 SKIP_RETURN_CODE 77)
# scripts/bisect-perf on a throwaway repository of six commits. Its runs are measurements (the
# bisection judges their ratios), so under the sanitizers it drives the release build, as the
# compile tests do (scripts/test builds it first).
if(TEXBENCH_SANITIZE)
  set(bisect_texbench "${PROJECT_SOURCE_DIR}/build/release/bench/texbench")
else()
  set(bisect_texbench "$<TARGET_FILE:texbench>")
endif()
add_test(NAME scripts.bisect_perf
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_bisect.sh" "${bisect_texbench}")
set_tests_properties(scripts.bisect_perf PROPERTIES LABELS scripts TIMEOUT 300 SKIP_RETURN_CODE 77)
# The record, changes and bisect loop beside one spinning core (issue 40): alone, so that the
# spinner is the one neighbour (RUN_SERIAL), by the release build as the bisection is.
add_test(NAME scripts.busy_runner
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_busy_runner.sh" "${bisect_texbench}")
set_tests_properties(scripts.busy_runner PROPERTIES LABELS scripts TIMEOUT 400 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The longest tests start first (COST: seconds under ASan here; ctest orders by it where it has no
# timings of its own, as on a fresh clone): scripts.gate, declared last, used to end alone, a core
# idle for its last minute and a half.
set_tests_properties(scripts.gate PROPERTIES COST 100)
set_tests_properties(scripts.matrix PROPERTIES COST 60)
set_tests_properties(plots.scripts_plot PROPERTIES COST 35)
set_tests_properties(browser.report_pages PROPERTIES COST 45)
set_tests_properties(scripts.bisect_perf PROPERTIES COST 40)

# No directory of bench/ includes one above it (docs/architecture.md, "Layers").
add_test(NAME scripts.check_layers COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/scripts/check-layers"
                                           "${PROJECT_SOURCE_DIR}/bench")
set_tests_properties(scripts.check_layers PROPERTIES LABELS scripts)


# The sanitizer build checks itself: each canary commits one fault on purpose and its test
# passes only on the sanitizer's report (a suppression or option that hid it would fail it).
if(TEXBENCH_SANITIZE)
  add_executable(sanitizer_canary sanitizers/canary.cpp)
  foreach(mode_report IN ITEMS "leak|LeakSanitizer: detected memory leaks"
                               "heap-overflow|AddressSanitizer: heap-buffer-overflow"
                               "float-cast|runtime error: 1e\\+300 is outside the range")
    string(REPLACE "|" ";" parts "${mode_report}")
    list(GET parts 0 mode)
    list(GET parts 1 report)
    add_test(NAME sanitizers.${mode} COMMAND sanitizer_canary ${mode})
    # abort_on_error=0 here alone: ctest fails a test a signal ended whatever it printed.
    set_tests_properties(sanitizers.${mode} PROPERTIES LABELS sanitizers PASS_REGULAR_EXPRESSION "${report}"
                         ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::abort_on_error=0")
  endforeach()
endif()
