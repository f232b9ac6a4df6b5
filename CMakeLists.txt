cmake_minimum_required(VERSION 3.25)
project(texbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TEXBENCH_BUILD_TESTS "Build the test suite" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer (with float-cast-overflow, which GCC's
# -fsanitize=undefined leaves out: a double too large for an int is undefined behaviour) on
# everything texbench builds; any finding aborts the process, so a test that triggers one fails.
# scripts/build asan; scripts/test runs every test this way (tests/sanitizers/ holds the
# suppressions of the system libraries' own leaks).
option(TEXBENCH_SANITIZE "Build with ASan and UBSan" OFF)
# Warnings as errors for texbench's own code: scripts/test builds the release build so (the build
# users run is the build CI checks), scripts/build never does (a newer compiler's new warning
# must not stop a user's build).
option(TEXBENCH_WERROR "Treat warnings in texbench's code as errors" OFF)
# libFuzzer builds of the fuzz targets (clang only; scripts/fuzz): the core instrumented for
# coverage, ASan and UBSan; tests/CMakeLists.txt then builds the fuzzers alone.
option(TEXBENCH_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(TEXBENCH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TEXBENCH_SANITIZE)
  # -O1: what ASan's authors advise, and the unit tests' simulations run twice as fast as at -O0.
  # -Wno-maybe-uninitialized: GCC 12's flow analysis of instrumented code at -O1 flags
  # std::function inside <regex> (a false positive; the debug and release builds keep the warning).
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # Every executable of this build links tests/sanitizers/no_dlclose.c's no-op dlclose, so the
  # GL drivers Mesa unloads stay mapped until LeakSanitizer names them (lsan.supp). Linked, not
  # preloaded: a preload would reach every child a test starts (/bin/sh, python3) as well.
  # --no-as-needed: nothing calls into it by name, yet it must stay among the libraries.
  add_library(texbench_no_dlclose SHARED tests/sanitizers/no_dlclose.c)
  target_compile_options(texbench_no_dlclose PRIVATE -fno-sanitize=all)
  target_link_options(texbench_no_dlclose PRIVATE -fno-sanitize=all)
  add_link_options(LINKER:--no-as-needed)
  link_libraries(texbench_no_dlclose)
endif()

# A unity build (scripts/build asan) includes each .cpp into a batch file, so GCC takes it for a
# header and warns of every test fixture in an anonymous namespace: not a fault in a .cpp.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Every dependency comes from Debian (scripts/setup installs them); nothing is vendored.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 even without OpenCV installed,
# which CMake rejects; its pkg-config file is correct, so OpenImageIO comes through pkg-config.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
# Users' patterns (--filter) match through RE2: linear time, no recursion (bench/core/pattern.hpp).
pkg_check_modules(RE2 REQUIRED IMPORTED_TARGET re2)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
# The history of frame times across commits is one SQLite file (bench/history/history_db.hpp).
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
# The Vulkan compile back end (texbench compile's AMD and ANV targets, and a GPU's own driver):
# Debian's Vulkan loader, SPIRV-Cross's C API for reflection, and glslang's static libraries for
# GLSL to SPIR-V (Debian 12's glslang-config.cmake names SPIRV-Tools targets it does not import,
# so the libraries are linked by name, in their link order).
find_package(Vulkan REQUIRED)
pkg_check_modules(SPIRV_CROSS_C REQUIRED IMPORTED_TARGET spirv-cross-c-shared)
find_library(TEXBENCH_GLSLANG glslang REQUIRED)
set(TEXBENCH_GLSLANG_LIBRARIES glslang SPIRV MachineIndependent OSDependent GenericCodeGen OGLCompiler
    glslang-default-resource-limits SPIRV-Tools-opt SPIRV-Tools)

include(GenerateGlad)
texbench_generate_glad(glad_gl)

include(EmbedFiles)

add_subdirectory(bench)

if(TEXBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
